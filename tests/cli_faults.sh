#!/bin/sh
# The faults a user's machine has (issue 8), end to end through the CLI (TAP):
# outputs to a full disk, an unwritable directory, a missing directory, a file size limit
# hit mid-write, SIGINT/SIGTERM mid-run; inputs that are a directory, a FIFO, /dev/zero,
# or a file that changes while it is read. Every failure must be exit status 1 with an
# "imufreq: error:" message, no file left behind and an existing output untouched.
. "$IMUFREQ_SRC/tests/tap.sh"
D="$IMUFREQ_SRC/tests/data"
R="$IMUFREQ_SRC/samples/paper-rocket.json"
CSV="$D/imufreq_own.csv"
# Sanitizer builds reserve terabytes of address space and cannot run under ulimit -v.
VMEM=2000000
(ulimit -v $VMEM; exec "$IMUFREQ" --version) >/dev/null 2>&1 || VMEM=unlimited
# Under valgrind (IMUFREQ_VALGRIND=1) a run is 20-50 times slower and starts in seconds:
# the waits before a signal or a change of an input are SLOW times longer (a signal sent
# before imufreq's own handler is installed would test valgrind, and a background job's
# SIGINT is ignored until then), and the signalled simulate runs at a tenth of the rate.
SLOW=1 SIM_RATE=10000
[ "${IMUFREQ_VALGRIND:-0}" = 1 ] && SLOW=20 SIM_RATE=1000

# fails NAME OUTPUT_PATH COMMAND...: exit 1, a message, OUTPUT_PATH absent and no
# temporary ".name.XXXXXX" left next to it.
fails() {
	name=$1 out=$2
	shift 2
	"$@" >"$T/stdout" 2>"$T/stderr"
	st=$?
	expect_status 1 $st "$name: exit 1"
	grep -q '^imufreq: error: ' "$T/stderr"; ok $? "$name: says why ($(grep '^imufreq: error' "$T/stderr" | head -1 | cut -c1-100))"
	dir=$(dirname "$out")
	left=$(ls -a "$dir" 2>/dev/null | grep -c "^\.$(basename "$out")\.")
	[ ! -e "$out" ] && [ "$left" -eq 0 ]; ok $? "$name: no file and no temporary left"
}

# --- outputs -------------------------------------------------------------------------
FLIGHT="$IMUFREQ_SRC/samples/paper-flight.csv"
for c in "convert --to csv $CSV" "theory $R --dt 0.05 -o" "aero $R -m 0:1:0.5 -o" \
	"simulate $R --rate 100 --duration 2 -o" "analyze $FLIGHT -q -o" \
	"analyze $FLIGHT -q --csv" "analyze $FLIGHT -q --angles" \
	"simulate $R --rate 100 --duration 2 -o $T/sim-o.csv --truth" \
	"compare $FLIGHT --rocket $R -q -o"; do
	cmd=${c%% *}
	# shellcheck disable=SC2086
	$IMUFREQ $c /dev/full >"$T/stdout" 2>"$T/stderr"
	expect_status 1 $? "$cmd: output to /dev/full: exit 1"
	grep -q 'No space left on device\|cannot write' "$T/stderr"; ok $? "$cmd: /dev/full: says the disk is full"
	# shellcheck disable=SC2086
	fails "$cmd: output in a missing directory" "$T/no/such/dir/out.csv" $IMUFREQ $c "$T/no/such/dir/out.csv"
done
$IMUFREQ inspect "$CSV" >/dev/full 2>"$T/stderr"
expect_status 1 $? "inspect: standard output on /dev/full: exit 1"
grep -q 'cannot write to standard output' "$T/stderr"; ok $? "inspect: says standard output failed"
$IMUFREQ convert --to csv "$CSV" - >/dev/full 2>"$T/stderr"
expect_status 1 $? "convert to - on /dev/full: exit 1"

# /proc refuses new files even to root.
fails "convert: output in /proc" /proc/imufreq-out.csv $IMUFREQ convert "$CSV" /proc/imufreq-out.csv
$IMUFREQ convert --to csv "$CSV" "$T" >/dev/null 2>"$T/stderr"
expect_status 1 $? "convert: output is a directory: exit 1"
grep -q 'is a directory' "$T/stderr"; ok $? "  ... says it is a directory"

# A directory without write permission: root ignores permissions, so the check runs as
# nobody (setpriv) when available.
mkdir "$T/ro"
printf 'old output\n' >"$T/ro/out.csv"
chmod 555 "$T/ro"
chmod 755 "$T"
cp "$CSV" "$T/in.csv"
chmod 644 "$T/in.csv"
if [ "$(id -u)" != 0 ]; then
	fails "convert: unwritable directory" "$T/ro/new.csv" $IMUFREQ convert "$T/in.csv" "$T/ro/new.csv"
	fails "convert: unwritable directory, existing output" "$T/ro/none" $IMUFREQ convert "$T/in.csv" "$T/ro/out.csv"
elif command -v setpriv >/dev/null && setpriv --reuid=65534 --regid=65534 --clear-groups "$IMUFREQ" --version >/dev/null 2>&1; then
	AS_NOBODY="setpriv --reuid=65534 --regid=65534 --clear-groups"
	# shellcheck disable=SC2086
	fails "convert as nobody: unwritable directory" "$T/ro/new.csv" $AS_NOBODY $IMUFREQ convert "$T/in.csv" "$T/ro/new.csv"
	grep -q 'Permission denied' "$T/stderr"; ok $? "says permission denied"
	# shellcheck disable=SC2086
	$AS_NOBODY $IMUFREQ convert "$T/in.csv" "$T/ro/out.csv" 2>"$T/stderr"
	expect_status 1 $? "convert as nobody over an existing file in it: exit 1"
	[ "$(cat "$T/ro/out.csv")" = "old output" ]; ok $? "the existing output is untouched"
else
	ok 0 "# SKIP unwritable directory: running as root without setpriv (root bypasses permissions)"
fi
chmod 755 "$T/ro"

# A write that fails half-way (file size limit, as a full disk does mid-file): the
# existing output stays as it was and no temporary is left.
python3 "$IMUFREQ_SRC/tests/imfb_gen.py" "$T/big.imfb" 20000 >/dev/null
printf 'old output\n' >"$T/out.csv"
# imufreq itself ignores SIGXFSZ (issue 19): the shell here leaves its default, which
# would kill the process and leave the temporary behind.
(
	ulimit -f 64
	exec "$IMUFREQ" convert "$T/big.imfb" "$T/out.csv"
) >/dev/null 2>"$T/stderr"
expect_status 1 $? "convert hitting the file size limit mid-write: exit 1"
grep -q '^imufreq: error: .*File too large' "$T/stderr"; ok $? "says the file is too large ($(head -1 "$T/stderr" | cut -c1-80))"
[ "$(cat "$T/out.csv")" = "old output" ]; ok $? "the existing output is untouched"
[ "$(ls -a "$T" | grep -c '^\.out\.csv\.')" -eq 0 ]; ok $? "no temporary left"

# --- signals -------------------------------------------------------------------------
# A long simulate (it writes its output for seconds after computing the flight):
# SIGTERM, SIGINT, SIGQUIT, SIGPIPE, SIGUSR1 and SIGUSR2 mid-run leave no output and no
# temporary. The temporary must exist before the signal, or the test would prove nothing.
ulimit -c 0 # SIGQUIT's default action dumps core
for sig in TERM INT QUIT PIPE USR1 USR2; do
	rm -f "$T/sim.csv"
	"$IMUFREQ" simulate "$R" --rate $SIM_RATE -o "$T/sim.csv" >/dev/null 2>&1 &
	pid=$!
	i=0
	while [ $i -lt $((100 * SLOW)) ] && [ "$(ls -a "$T" | grep -c '^\.sim\.csv\.')" -eq 0 ]; do
		sleep 0.1
		i=$((i + 1))
	done
	[ $i -lt $((100 * SLOW)) ]; ok $? "simulate: temporary output exists while it runs (SIG$sig case)"
	kill -s "$sig" $pid
	wait $pid
	st=$?
	[ $st -gt 128 ]; ok $? "simulate killed by SIG$sig (status $st)"
	[ ! -e "$T/sim.csv" ] && [ "$(ls -a "$T" | grep -c '^\.sim\.csv\.')" -eq 0 ]
	ok $? "SIG$sig: no output and no temporary left"
done

# SIGINT/SIGTERM while analyze runs (here: while it waits for the rest of its log from a
# FIFO that a writer holds open): the process dies of the signal and an existing report
# is untouched, with no temporary left.
if mkfifo "$T/slow" 2>/dev/null; then
	for sig in INT TERM; do
		printf 'old report\n' >"$T/an.json"
		sh -c 'exec >"$1"; cat "$2"; exec sleep 30' sh "$T/slow" "$FLIGHT" >/dev/null 2>&1 &
		wpid=$!
		"$IMUFREQ" analyze "$T/slow" -q -o "$T/an.json" >/dev/null 2>&1 &
		apid=$!
		sleep $SLOW
		kill -0 $apid 2>/dev/null; ok $? "analyze still running when SIG$sig is sent"
		kill -s "$sig" $apid
		wait $apid
		st=$?
		kill "$wpid" 2>/dev/null
		wait "$wpid" 2>/dev/null
		[ $st -gt 128 ]; ok $? "analyze killed by SIG$sig (status $st)"
		[ "$(cat "$T/an.json")" = "old report" ] && [ "$(ls -a "$T" | grep -c '^\.an\.json\.')" -eq 0 ]
		ok $? "SIG$sig: the existing report is untouched and no temporary is left"
	done
	rm -f "$T/slow"
else
	ok 0 "# SKIP mkfifo not available"
fi

# --- inputs --------------------------------------------------------------------------
fails "inspect: input is a directory" "$T/none" $IMUFREQ inspect "$T"
fails "theory: rocket file is a directory" "$T/none" $IMUFREQ theory "$T"
fails "theory: trajectory is a directory" "$T/none" $IMUFREQ theory "$R" -t "$T"
fails "simulate: sensor file is a directory" "$T/sim.csv" $IMUFREQ simulate "$R" --sensor "$T" -o "$T/sim.csv"
fails "convert: layout is a directory" "$T/o.csv" $IMUFREQ convert --layout "$T" "$CSV" "$T/o.csv"

# /dev/zero: each reader stops at its size or line limit with an error (bounded time and
# memory: the CSV line limit is 64 MiB, the trajectory 128 MiB, rocket and .eng 16 MiB,
# foreign binary data 256 MiB). The rocket file names /dev/zero as its thrust curve.
python3 - "$R" "$T/zero-motor.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
m = r["motor"]
r["motor"] = {"thrust_curve": "/dev/zero", "propellant_mass_kg": m["propellant_mass_kg"],
              "nozzle_x_m": m["nozzle_x_m"]}
json.dump(r, open(sys.argv[2], "w"))
PY
grep -q '"/dev/zero"' "$T/zero-motor.json"; ok $? "a rocket file whose thrust curve is /dev/zero"
for c in "inspect /dev/zero" "inspect --format imfb /dev/zero" "theory /dev/zero" \
	"theory $R -t /dev/zero" "simulate $R --sensor /dev/zero -o $T/sim.csv" \
	"inspect --layout /dev/zero $CSV" "inspect --layout $D/tiny.layout.json /dev/zero" \
	"theory $T/zero-motor.json"; do
	# shellcheck disable=SC2086
	(ulimit -v $VMEM; exec $IMUFREQ $c) >/dev/null 2>"$T/stderr"
	expect_status 1 $? "$(echo "$c" | sed "s|$IMUFREQ_SRC/||g;s|$T/||g"): exit 1"
	grep -q 'larger than\|longer than\|binary data\|bad magic\|not valid JSON\|syntax error\|not a trajectory' "$T/stderr"
	ok $? "  ... says which limit or format ($(head -1 "$T/stderr" | cut -c1-90))"
done

# A FIFO: read as a stream, like a pipe. Each writer opens the FIFO with its standard
# output already on /dev/null, and is killed after the read: if imufreq failed before
# opening the FIFO, a blocked writer would otherwise hold the test's output open forever.
fifo_writer() { # source-file
	sh -c 'exec >"$1"; exec cat "$2"' sh "$T/fifo" "$1" >/dev/null 2>&1 &
	wpid=$!
}
fifo_done() { kill "$wpid" 2>/dev/null; wait "$wpid" 2>/dev/null; }
if mkfifo "$T/fifo" 2>/dev/null; then
	fifo_writer "$CSV"
	"$IMUFREQ" inspect "$T/fifo" >"$T/out" 2>&1
	expect_status 0 $? "inspect reads a log from a FIFO"
	grep -q "^rows: *4$" "$T/out"; ok $? "  ... all its rows"
	fifo_done
	# analyze reads its log from a FIFO to the end and writes the report: the report's
	# sha256 of the input must not open the FIFO again (it waited for a writer forever).
	head -n 2102 "$FLIGHT" >"$T/short.csv"
	fifo_writer "$T/short.csv"
	"$IMUFREQ" analyze "$T/fifo" -q -o "$T/fifo.json" >"$T/out" 2>&1 &
	apid=$!
	i=0
	while [ $i -lt $((60 * SLOW)) ] && kill -0 $apid 2>/dev/null; do
		sleep 1
		i=$((i + 1))
	done
	kill -0 $apid 2>/dev/null && { kill $apid; echo "# analyze of a FIFO still running after $i s: killed"; }
	wait $apid
	expect_status 0 $? "analyze reads a log from a FIFO and ends"
	json "$T/fifo.json" "  ... its report has no sha256 of the FIFO, and says why" \
		'r["input"]["sha256"] is None and "not a regular file" in r["input"]["sha256_reason"] and r["input"]["rows"] == 2101'
	fifo_done
	fifo_writer "$R"
	"$IMUFREQ" theory "$T/fifo" --dt 0.1 >"$T/out" 2>&1
	expect_status 0 $? "theory reads the rocket file from a FIFO"
	fifo_done
	# An endless FIFO (zeros) ends at the line limit.
	fifo_writer /dev/zero
	(ulimit -v $VMEM; exec "$IMUFREQ" inspect "$T/fifo") >/dev/null 2>"$T/stderr"
	expect_status 1 $? "inspect on an endless FIFO of zeros: exit 1"
	grep -q 'longer than\|binary data' "$T/stderr"; ok $? "  ... at the line limit, or named binary"
	fifo_done
else
	ok 0 "# SKIP mkfifo not available"
fi

# A file that changes while it is read: a big CSV log shrunk to 300 bytes, and one grown,
# by another process during the read. Whatever the timing, the read ends with 0 or 1
# and a message, never a crash.
python3 - "$T/grow.csv" <<'PY'
import sys
with open(sys.argv[1], "w") as f:
    f.write("time_s,ax_mps2,ay_mps2,az_mps2,gx_dps,gy_dps,gz_dps\n")
    for i in range(400000):
        f.write("%.4f,9.81,0.1,-0.2,1.5,-2.5,%d\n" % (i * 0.001, i % 360))
PY
cp "$T/grow.csv" "$T/shrink.csv"
"$IMUFREQ" inspect "$T/shrink.csv" >/dev/null 2>"$T/stderr" &
pid=$!
sleep $((SLOW * 3 / 10)).$((SLOW * 3 % 10))
truncate -s 300 "$T/shrink.csv"
wait $pid
st=$?
[ $st -le 1 ]; ok $? "inspect of a file truncated while read: exit $st, no crash"
"$IMUFREQ" inspect "$T/grow.csv" >/dev/null 2>"$T/stderr" &
pid=$!
sleep $((SLOW * 3 / 10)).$((SLOW * 3 % 10))
head -c 2000000 "$T/grow.csv" | tail -n +2 >>"$T/grow.csv"
wait $pid
st=$?
[ $st -le 1 ]; ok $? "inspect of a file growing while read: exit $st, no crash"

done_testing
