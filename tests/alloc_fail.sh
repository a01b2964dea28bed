#!/bin/sh
# Allocation-failure injection (TAP): run imufreq commands on small inputs with the n-th
# malloc/calloc/realloc failing, for every n up to the number of allocations the run
# makes. Each run must end cleanly: exit 0 with the right output (an allocation whose
# failure libc absorbs, such as a stdio buffer), or exit 1 with an "imufreq: error:"
# message and no output file; never a crash, an abort or another status.
# Under `meson test --setup=valgrind` (IMUFREQ_VALGRIND=1) every run is also checked by
# valgrind for memory errors and leaks (tests/tap.sh; slow: minutes).
# usage: alloc_fail.sh path/to/libfailmalloc.so
. "$IMUFREQ_SRC/tests/tap.sh"
LIB=$1
# valgrind must leave our malloc in place (nouserintercepts); failmalloc acts only in
# the program named imufreq, not in the wrapper's shell or valgrind's launcher.
IMUFREQ_VG_OPTS=--soname-synonyms=somalloc=nouserintercepts
export IMUFREQ_VG_OPTS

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

# check NAME WANT OUT COMMAND...: $TODO marks a known failure; $RUNS > 0 tries about that
# many failure points spread evenly over the run (every k-th allocation; an analysis makes
# thousands, each run takes a fraction of a second), IMUFREQ_ALLOC_FULL=1 tries every one.
check() {
	name=$1 want=$2 out=$3
	shift 3
	rm -f "$T/count"
	LD_PRELOAD=$LIB IMUFREQ_MALLOC_COUNT=$T/count "$@" >/dev/null 2>&1
	total=$(cat "$T/count" 2>/dev/null || echo 0)
	[ "$total" -gt 0 ]; ok $? "$name: $total allocations counted"
	bad=0
	i=1
	step=1
	if [ "${RUNS:-0}" -gt 0 ] && [ "${IMUFREQ_ALLOC_FULL:-0}" != 1 ]; then
		step=$(((total + RUNS - 1) / RUNS))
	fi
	tried=0
	while [ "$i" -le "$total" ]; do
		tried=$((tried + 1))
		rm -f "$out"
		LD_PRELOAD="$LIB" IMUFREQ_FAIL_AT=$i "$@" >"$T/stdout" 2>"$T/stderr"
		st=$?
		if [ $st -eq 0 ]; then
			cmp -s "$out" "$want" || { bad=$((bad + 1)); echo "# n=$i: exit 0 but wrong output"; }
		elif [ $st -eq 1 ]; then
			grep -q '^imufreq: error: ' "$T/stderr" ||
				{ bad=$((bad + 1)); echo "# n=$i: exit 1 without a message"; }
			[ "$out" != "$T/stdout" ] && [ -e "$out" ] &&
				{ bad=$((bad + 1)); echo "# n=$i: exit 1 left $out"; }
		else
			bad=$((bad + 1))
			echo "# n=$i: exit $st: $(head -c 300 "$T/stderr")"
		fi
		[ $bad -gt 5 ] && break
		i=$((i + step))
	done
	what="each of $total allocation failures ends cleanly"
	[ "$step" -gt 1 ] && what="$tried of $total allocation failures (every ${step}th) end cleanly"
	if [ -n "${TODO:-}" ] && [ $bad -ne 0 ]; then
		# A known failure of another module: reported (TAP TODO), not counted as failed.
		n=$((n + 1))
		echo "not ok $n - $name: $what # TODO $TODO"
	else
		[ $bad -eq 0 ]; ok $? "$name: $what"
	fi
	TODO= RUNS=
}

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
