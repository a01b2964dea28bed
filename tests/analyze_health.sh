#!/bin/sh
# Sensor health (issue 15 item 3): analyze and compare refuse a log with a dead, stuck,
# constant or always-saturated channel, naming it and what it showed (TAP).
. "$IMUFREQ_SRC/tests/tap.sh"
PR=$IMUFREQ_SRC/samples/paper-rocket.json

# Simulated logs: ideal sensors, and a MEMS model with noise.
"$IMUFREQ" simulate "$PR" --rate 200 --seed 3 -o "$T/ideal.csv" >/dev/null 2>&1
ok $? "simulate an ideal log"
"$IMUFREQ" simulate "$PR" --rate 500 --sensor mems-16g --seed 1 -o "$T/mems.csv" >/dev/null 2>&1
ok $? "simulate a MEMS log"

# kill IN OUT COLUMN MODE: rewrite one column (imufreq's own CSV, columns by name).
# MODE: const:V (every sample V), stuck:V (V plus a 0.06 deg/s quantised wobble, as a
# stuck AltOS gyro shows), dead (every accelerometer axis a few hundredths of m/s^2).
kill() {
	python3 - "$@" <<'PY'
import csv, random, sys
src, dst, col, mode = sys.argv[1:5]
rows = list(csv.reader(open(src)))
head, data = rows[0], rows[1:]
random.seed(15)
cols = [head.index(c) for c in col.split(",")]
for r in data:
    for j in cols:
        if mode.startswith("const:"):
            r[j] = mode[6:]
        elif mode.startswith("stuck:"):
            r[j] = "%.2f" % (float(mode[6:]) + 0.06 * random.choice((-1, 0, 0, 1)))
        else:
            r[j] = "%.2f" % abs(random.gauss(0, 0.03))
csv.writer(open(dst, "w", newline="")).writerows(rows)
PY
}

for f in ideal mems; do
	"$IMUFREQ" analyze "$T/$f.csv" -o "$T/$f.json" >/dev/null 2>"$T/err"
	ok $? "the $f simulated log is analysed ($(head -c 100 "$T/err"))"
done

refused() { # log pattern description [command]
	rm -f "$T/out.json"
	if [ "${4:-analyze}" = compare ]; then
		"$IMUFREQ" compare "$T/$1" --rocket "$PR" -o "$T/out.json" >/dev/null 2>"$T/err"
	else
		"$IMUFREQ" analyze "$T/$1" -o "$T/out.json" >/dev/null 2>"$T/err"
	fi
	expect_status 1 $? "${4:-analyze} $1: $3: exit 1"
	grep -q "$2" "$T/err"; ok $? "  ... names it ($(cut -c1-160 "$T/err"))"
	[ ! -e "$T/out.json" ]; ok $? "  ... and writes no report"
}

kill "$T/ideal.csv" "$T/gx64.csv" gx_dps const:64.0
refused gx64.csv "gx (column \"gx_dps\"): constant 64 deg/s for the whole log" "gx overwritten by 64 deg/s"
refused gx64.csv "gx (column \"gx_dps\"): constant 64 deg/s for the whole log" "gx overwritten by 64 deg/s" compare
kill "$T/mems.csv" "$T/gz-const.csv" gz_dps const:1.5
refused gz-const.csv "gz (column \"gz_dps\"): constant 1.5 deg/s for the whole log" "a noisy log, gz at 1.5 deg/s"
grep -q "gx \|gy \|ax " "$T/err"; [ $? -ne 0 ]; ok $? "  ... and only gz"
kill "$T/mems.csv" "$T/gy-stuck.csv" gy_dps stuck:64.15
refused gy-stuck.csv "gy (column \"gy_dps\"): constant 64.[12] deg/s (spread [0-9.]* deg/s) for the whole log.*stuck" \
	"gy stuck at 64 deg/s with a quantised wobble"
kill "$T/mems.csv" "$T/acc-dead.csv" ax_mps2,ay_mps2,az_mps2 dead
refused acc-dead.csv "az (column \"az_mps2\"): |a| at most 0.[0-9]* m/s^2 .* for the whole log" \
	"accelerometers reading a few hundredths of m/s^2"
kill "$T/ideal.csv" "$T/p-const.csv" pressure_pa const:101325
refused p-const.csv "pressure (column \"pressure_pa\"): constant 101325 Pa for the whole log" "a constant pressure"
grep -q "leave the barometer out with --no-baro" "$T/err"; ok $? "  ... and says how to leave it out"
"$IMUFREQ" analyze "$T/p-const.csv" --no-baro -o "$T/nobaro.json" >/dev/null 2>&1
ok $? "  ... with --no-baro it is analysed"
kill "$T/ideal.csv" "$T/gyro-zero.csv" gx_dps,gy_dps,gz_dps const:0
refused gyro-zero.csv "gx, gy, gz: exactly 0 deg/s for the whole log" "three gyros at 0"
# An axis at exactly 0 alone is what an ideal simulation of a planar flight writes.
kill "$T/mems.csv" "$T/gx-zero.csv" gx_dps const:0
"$IMUFREQ" analyze "$T/gx-zero.csv" -o "$T/gx-zero.json" >/dev/null 2>&1
ok $? "one gyro axis at exactly 0 is not refused"

# Prometheus (TeleMega, ../shared): accelerometer about 0, gyros stuck at 64.
if [ -d "$IMUFREQ_SHARED/flights/prometheus_wert_2022" ]; then
	P=$IMUFREQ_SHARED/flights/prometheus_wert_2022/2022-06-24-serial-6583-flight-0003-TeleMega.csv
	"$IMUFREQ" analyze "$P" -o "$T/prom.json" >/dev/null 2>"$T/err"
	expect_status 1 $? "analyze Prometheus: exit 1 (was a full analysis of a dead IMU)"
	grep -q 'gx (column "gyro_roll"): constant 64.1 deg/s (spread 0.089 deg/s) for the whole log' "$T/err"
	ok $? "  ... gx stuck at 64 deg/s named"
	grep -q 'az (column "accel_z"): |a| at most 0.26 m/s^2' "$T/err"; ok $? "  ... the dead accelerometer named"
	"$IMUFREQ" inspect "$P" >/dev/null 2>&1; ok $? "  ... inspect still reads it"
else
	ok 0 "# SKIP ../shared is absent: no Prometheus check"
fi
done_testing
