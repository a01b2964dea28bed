#!/bin/sh
# Allocation-failure injection for the CSV reader and inspect (TAP): with the n-th
# allocation failing, for every n, `imufreq inspect --json` must either print exactly the
# normal output (exit 0) or fail with "imufreq: error: " (exit 1); never crash, and
# never print an object with parts missing.
# usage: alloc_fail_inspect.sh path/to/libfailmalloc.so
. "$IMUFREQ_SRC/tests/tap.sh"
LIB=$1
# Under --setup=valgrind: valgrind must leave failmalloc's malloc in place (tests/alloc_fail.sh).
IMUFREQ_VG_OPTS=--soname-synonyms=somalloc=nouserintercepts
export IMUFREQ_VG_OPTS
for f in tabs_ms.tsv; do
	in="$IMUFREQ_SRC/tests/data/$f"
	"$IMUFREQ" inspect --json "$in" >"$T/want" 2>/dev/null || exit 1
	rm -f "$T/count"
	LD_PRELOAD=$LIB IMUFREQ_MALLOC_COUNT=$T/count "$IMUFREQ" inspect --json "$in" >/dev/null 2>&1
	total=$(cat "$T/count" 2>/dev/null || echo 0)
	[ "$total" -gt 0 ]; ok $? "$f: $total allocations counted"
	bad=0
	i=1
	while [ "$i" -le "$total" ]; do
		LD_PRELOAD=$LIB IMUFREQ_FAIL_AT=$i "$IMUFREQ" inspect --json "$in" >"$T/out" 2>"$T/err"
		st=$?
		if [ $st -eq 0 ]; then
			cmp -s "$T/out" "$T/want" || { bad=$((bad + 1)); echo "# n=$i: exit 0, other output"; }
		elif [ $st -ne 1 ] || ! grep -q '^imufreq: error: ' "$T/err"; then
			bad=$((bad + 1)); echo "# n=$i: exit $st: $(head -c 200 "$T/err")"
		fi
		[ $bad -gt 5 ] && break
		i=$((i + 1))
	done
	[ $bad -eq 0 ]; ok $? "$f: each of $total allocation failures ends cleanly"
done
done_testing
