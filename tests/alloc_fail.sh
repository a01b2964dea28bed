#!/bin/sh
# Allocation-failure injection (TAP): run imufreq commands on small inputs with the n-th
# malloc/calloc/realloc failing, for every n up to the number of allocations the run
# makes (check in tests/alloc_fail_lib.sh). Each run must end cleanly: exit 0 with the
# right output (an allocation whose failure libc absorbs, such as a stdio buffer), or
# exit 1 with an "imufreq: error:" message and no output file; never a crash, an abort or
# another status. tests/alloc_fail_outputs.sh does the same for every other output format
# of every command.
# Under `meson test --setup=valgrind` (IMUFREQ_VALGRIND=1) every run is also checked by
# valgrind for memory errors and leaks (tests/tap.sh; slow: minutes).
# usage: alloc_fail.sh path/to/libfailmalloc.so
. "$IMUFREQ_SRC/tests/tap.sh"
LIB=$1
. "$IMUFREQ_SRC/tests/alloc_fail_lib.sh"

python3 "$IMUFREQ_SRC/tests/imfb_gen.py" "$T/in.imfb" 40 100 --types
"$IMUFREQ" convert "$T/in.imfb" "$T/want.csv" || exit 1
python3 - "$T/tiny.bin" <<'PY'
import struct, sys
with open(sys.argv[1], "wb") as f:
    f.write(b"TINY")
    for i in range(30):
        f.write(struct.pack("<Hhfii", 7 * i, i - 15, 1.5 - i / 100, 404000 + i, -250 + i))
PY
"$IMUFREQ" convert --layout "$IMUFREQ_SRC/tests/data/tiny.layout.json" "$T/tiny.bin" "$T/want-tiny.csv" 2>/dev/null || exit 1

check "convert imfb -> csv" "$T/want.csv" "$T/out.csv" \
	"$IMUFREQ" convert "$T/in.imfb" "$T/out.csv"
"$IMUFREQ" convert "$T/in.imfb" "$T/want.imfb"
# The reference is the clean csv -> imfb run: it carries the CSV reader's metadata
# (csv.separator, time.column, logger...), which an imfb -> imfb copy does not have.
"$IMUFREQ" convert "$T/want.csv" "$T/want2.imfb"
grep -q 'logger' "$T/want2.imfb"; ok $? "csv -> imfb reference keeps the 'logger' entry"
check "convert csv -> imfb" "$T/want2.imfb" "$T/out2.imfb" \
	"$IMUFREQ" convert "$T/want.csv" "$T/out2.imfb"
check "convert imfb -> imfb" "$T/want.imfb" "$T/out.imfb" \
	"$IMUFREQ" convert "$T/in.imfb" "$T/out.imfb"
check "convert --layout" "$T/want-tiny.csv" "$T/out-tiny.csv" \
	"$IMUFREQ" convert --layout "$IMUFREQ_SRC/tests/data/tiny.layout.json" "$T/tiny.bin" "$T/out-tiny.csv"
if "$IMUFREQ" inspect --help >/dev/null 2>&1; then
	"$IMUFREQ" inspect "$T/in.imfb" >"$T/want-inspect.txt" 2>/dev/null
	check "inspect imfb" "$T/want-inspect.txt" "$T/stdout" \
		"$IMUFREQ" inspect "$T/in.imfb"
fi

# The analysis and the theory: GSL's routines allocate inside (a failure there used to
# crash analyze), and a report must not silently lose a warning.
head -n 2102 "$IMUFREQ_SRC/samples/paper-flight.csv" >"$T/flight.csv"
"$IMUFREQ" analyze "$T/flight.csv" -q -o "$T/want-analyze.json" 2>/dev/null
grep -q '"warnings"' "$T/want-analyze.json"; ok $? "analyze reference report"
RUNS=80 check "analyze" "$T/want-analyze.json" "$T/analyze.json" \
	"$IMUFREQ" analyze "$T/flight.csv" -q -o "$T/analyze.json"
printf 'time_s,alt_m,v_mps\n0,0,0\n1,100,150\n2,300,200\n3,450,180\n' >"$T/traj.csv"
"$IMUFREQ" theory "$IMUFREQ_SRC/samples/paper-rocket.json" -t "$T/traj.csv" -o "$T/want-theory.csv" \
	>/dev/null 2>&1
RUNS=80 check "theory (rocket file, trajectory)" "$T/want-theory.csv" "$T/theory.csv" \
	"$IMUFREQ" theory "$IMUFREQ_SRC/samples/paper-rocket.json" -t "$T/traj.csv" -o "$T/theory.csv"
done_testing
