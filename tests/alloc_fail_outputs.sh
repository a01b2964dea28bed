#!/bin/sh
# Allocation-failure injection for every output format of every command (TAP; issue 19
# item 3): JSON, CSV, imfb, the truth CSV and the figures (SVG, where cairo is built), with
# the check of tests/alloc_fail_lib.sh. A JSON writer that ignores a failed allocation
# gives exit 0 with a different file (theory used to drop one array entry); out of memory
# while reading a rocket file must say so, not "JSON syntax error".
# tests/alloc_fail.sh covers convert, inspect's text, and analyze's and theory's main output.
# usage: alloc_fail_outputs.sh path/to/libfailmalloc.so
. "$IMUFREQ_SRC/tests/tap.sh"
LIB=$1
. "$IMUFREQ_SRC/tests/alloc_fail_lib.sh"
S=$IMUFREQ_SRC/samples
R=$S/paper-rocket.json

# ref NAME COMMAND...: the clean run's output as the reference $T/want-NAME (the command
# writes "@OUT@", replaced by that path); fails the test when the clean run fails.
ref() {
	name=$1
	shift
	set -- $(printf '%s\n' "$@" | sed "s|@OUT@|$T/want-$name|g")
	"$@" >/dev/null 2>&1
	ok $? "$name: reference run"
}
# run_check NAME COMMAND...: check with the output at "@OUT@" ($T/out-NAME).
run_check() {
	name=$1
	shift
	set -- $(printf '%s\n' "$@" | sed "s|@OUT@|$T/out-$name|g")
	check "$name" "$T/want-$name" "$T/out-$name" "$@"
}
both() { # NAME COMMAND...: ref and run_check, with the same environment (RUNS, TAIL, TODO)
	r=${RUNS:-} t=${TAIL:-} d=${TODO:-}
	ref "$@"
	RUNS=$r TAIL=$t TODO=$d run_check "$@"
}

printf 'time_s,alt_m,v_mps\n0,0,0\n1,100,150\n2,300,200\n3,450,180\n' >"$T/traj.csv"

# --- a rocket file read with every allocation failing in turn (a small one, without
# geometry): out of memory must be said, not "JSON syntax error near ..."
both theory.rocket.csv "$IMUFREQ" theory "$IMUFREQ_SRC/tests/data/jackpot4-rocket.json" \
	-t "$T/traj.csv" -o @OUT@

# --- theory: the JSON report (every allocation of its building), the saved trajectory
RUNS=20 TAIL=300 both theory.json "$IMUFREQ" theory "$R" -t "$T/traj.csv" -o @OUT@
RUNS=40 TAIL=20 both theory.save.csv "$IMUFREQ" theory "$R" --dt 0.5 --save-trajectory @OUT@

# --- aero: CSV, JSON, figure
RUNS=40 TAIL=20 both aero.csv "$IMUFREQ" aero "$R" --mach 0:2:1 -o @OUT@
RUNS=40 TAIL=120 both aero.json "$IMUFREQ" aero "$R" --mach 0:2:1 -o @OUT@
if "$IMUFREQ" aero "$R" --mach 0:1:1 --plot "$T/p.svg" >/dev/null 2>&1; then
	# fontconfig 2.14 crashes when a strdup of its own fails (FcValueSave, called by
	# cairo_scaled_font_create), and cairo draws with another font when a font allocation
	# fails, without an error status: neither can be handled by imufreq.
	FONT_TODO="fontconfig crashes on its own failed strdup; cairo falls back silently"
	RUNS=30 TODO=$FONT_TODO both aero.svg "$IMUFREQ" aero "$R" --mach 0:2:1 --plot @OUT@
else
	n=$((n + 1)); echo "ok $n - aero figure # SKIP built without cairo"
fi

# --- inspect: the JSON object of an imfb log (the CSV reader's in alloc_fail_inspect.sh)
python3 "$IMUFREQ_SRC/tests/imfb_gen.py" "$T/in.imfb" 40 100 --types
"$IMUFREQ" inspect --json "$T/in.imfb" >"$T/want-inspect.json" 2>/dev/null
ok $? "inspect.json: reference run"
check inspect.json "$T/want-inspect.json" "$T/stdout" "$IMUFREQ" inspect --json "$T/in.imfb"

# --- simulate: CSV log, imfb log, truth CSV
sim="$IMUFREQ simulate $R --rate 20 --duration 2 --quiet"
RUNS=30 TAIL=120 both simulate.csv $sim -o @OUT@
RUNS=30 TAIL=60 both simulate.imfb $sim -o @OUT@
RUNS=30 TAIL=120 both simulate.truth.csv $sim -o "$T/sim-log.csv" --truth @OUT@

# --- analyze and compare: the outputs besides analyze's JSON (in alloc_fail.sh)
head -n 2102 "$S/paper-flight.csv" >"$T/flight.csv"
an="$IMUFREQ analyze $T/flight.csv -q"
RUNS=12 TAIL=10 both analyze.track.csv $an --csv @OUT@
RUNS=12 TAIL=10 both analyze.angles.csv $an --angles @OUT@
if "$IMUFREQ" aero "$R" --mach 0:1:1 --plot "$T/p.svg" >/dev/null 2>&1; then
	RUNS=8 TODO=$FONT_TODO both analyze.svg $an --plot @OUT@
fi
cmp="$IMUFREQ compare $T/flight.csv --rocket $R --trajectory $S/paper-flight-truth.csv"
RUNS=12 TAIL=40 both compare.json $cmp -o @OUT@
RUNS=12 TAIL=10 both compare.csv $cmp --csv @OUT@
done_testing
