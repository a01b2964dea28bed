#!/bin/sh
# The public API as issue 14 defines it: imufreq.h includes every public header and
# compiles alone (C11, no private include path); the shared library exports imufreq_
# symbols only (-fvisibility=hidden + IMUFREQ_API); no public header names cJSON.
. "$IMUFREQ_SRC/tests/tap.sh"
inc="$IMUFREQ_SRC/include"
missing=
for h in "$inc"/imufreq/*.h; do
	b=$(basename "$h")
	[ "$b" = imufreq.h ] && continue
	grep -q "#include \"imufreq/$b\"" "$inc/imufreq/imufreq.h" || missing="$missing $b"
done
[ -z "$missing" ]
ok $? "imufreq.h includes every public header${missing:+ (missing:$missing)}"
CC=${CC:-cc}
printf '#include "imufreq/imufreq.h"\nint main(void) { return 0; }\n' >"$T/api.c"
pc=$(pkg-config --cflags fftw3 gsl 2>/dev/null)
$CC -std=c11 -D_POSIX_C_SOURCE=200809L -Wall -Werror -I"$inc" $pc -c "$T/api.c" -o "$T/api.o" 2>"$T/cc.err"
ok $? "imufreq.h compiles alone with only include/ on the path"
bad=$(grep -l 'cJSON' "$inc"/imufreq/*.h | xargs -r -n1 basename | tr '\n' ' ')
[ -z "$bad" ]
ok $? "no public header names cJSON${bad:+ ($bad)}"
if command -v nm >/dev/null 2>&1 && [ -n "${IMUFREQ_LIB:-}" ]; then
	bad=$(nm -D --defined-only "$IMUFREQ_LIB" | awk '{print $3}' | grep -v '^imufreq_' | head -5 | tr '\n' ' ')
	[ -z "$bad" ]
	ok $? "libimufreq exports imufreq_ symbols only${bad:+ (also: $bad)}"
else
	n=$((n + 1)); echo "ok $n - exports # SKIP nm or the library path is missing"
fi
done_testing
