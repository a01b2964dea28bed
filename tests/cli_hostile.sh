#!/bin/sh
# Hand-made hostile inputs (issue 19), TAP: each case is one promise of README's "What
# imufreq does with bad input" that a careless or hostile input once broke. Inputs are
# generated in $T.
. "$IMUFREQ_SRC/tests/tap.sh"
S="$IMUFREQ_SRC/samples"

run() { # expected-status pattern description command...
	want=$1 pat=$2 what=$3
	shift 3
	"$@" >"$T/stdout" 2>"$T/stderr"
	expect_status "$want" $? "$what: exit $want"
	[ -z "$pat" ] && return
	grep -q -- "$pat" "$T/stderr"; ok $? "  ... $(head -1 "$T/stderr" | cut -c1-120)"
}

# -- item 7: the CSV column limit is 10000 fields, as documented (it was 8192).
python3 - "$T" <<'PY'
import sys
d = sys.argv[1]
for n in (8193, 10000, 10001):
    with open("%s/c%d.csv" % (d, n), "w") as f:
        f.write(",".join(["time_s", "ax_g"] + ["c%d" % i for i in range(n - 2)]) + "\n")
        for t in range(20):
            f.write("%g," % (t * 0.01) + ",".join(["1"] * (n - 1)) + "\n")
PY
run 0 '' "CSV log of 8193 columns" "$IMUFREQ" inspect "$T/c8193.csv"
run 0 '' "CSV log of 10000 columns" "$IMUFREQ" inspect "$T/c10000.csv"
run 1 'c10001.csv:1: more than 10000 fields$' "CSV log of 10001 columns" "$IMUFREQ" inspect "$T/c10001.csv"

# -- item 11: UTF-16/UTF-32 and CR-only text are named as such.
printf 'time_s,ax_g\r0,1\r0.01,1\r' >"$T/cr.csv"
run 1 'cr.csv:1: lines end with CR alone' "CSV with CR-only line ends" "$IMUFREQ" inspect "$T/cr.csv"
printf '# logger\rtime_s,ax_g\r0,1\r' >"$T/cr2.csv"
run 1 'cr2.csv:1: lines end with CR alone' "CSV with CR-only line ends after a comment" \
	"$IMUFREQ" inspect "$T/cr2.csv"
# UTF-16 LE with BOM, UTF-16 BE without, UTF-32 LE with BOM (bytes written by hand).
printf '\377\376t\000i\000m\000e\000_\000s\000\n\000' >"$T/u16le.csv"
run 1 'u16le.csv: text encoded in UTF-16 (little-endian byte order mark)' "UTF-16LE CSV" \
	"$IMUFREQ" inspect "$T/u16le.csv"
printf '\000t\000i\000m\000e\000_\000s\000\n' >"$T/u16be.csv"
run 1 'u16be.csv: text encoded in UTF-16 big-endian' "UTF-16BE CSV without BOM" \
	"$IMUFREQ" inspect "$T/u16be.csv"
printf '\377\376\000\000t\000\000\000' >"$T/u32.csv"
run 1 'u32.csv: text encoded in UTF-32' "UTF-32 CSV" "$IMUFREQ" inspect "$T/u32.csv"
run 1 '^imufreq: error: -: text encoded in UTF-16' "UTF-16 on standard input" \
	sh -c 'exec "$0" inspect - <"$1"' "$IMUFREQ" "$T/u16le.csv"

# -- item 11: a subnormal number is a number (strtod's ERANGE on underflow); an overflow is not.
run 0 '' "--burnout 4.2e-320 (subnormal) accepted" \
	"$IMUFREQ" analyze "$S/paper-flight.csv" --burnout 4.2e-320 -o "$T/a.json"
run 2 "'1e999' is not a number" "--burnout 1e999 refused" \
	"$IMUFREQ" analyze "$S/paper-flight.csv" --burnout 1e999 -o "$T/a.json"

done_testing
