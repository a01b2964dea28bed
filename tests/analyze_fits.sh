#!/bin/sh
# imufreq analyze: the damped fits after the simulator's impulses against its truth
# (omega_n and zeta of the flight state at the fitted span's centre), TAP. The paper
# rocket on a 16 g MEMS IMU with nine 0.2 s impulses (bench/accuracy.py's first
# scenario): the impulses at 6 s and 13 s are detected at their onset, so a fit that
# starts 0.05 s after the detection lies inside the pulse (zeta was 37 % low and 140 %
# high there), and at 13 s omega_n falls 30 % across the 2 s window (transonic).
. "$IMUFREQ_SRC/tests/tap.sh"
R="$IMUFREQ_SRC/samples/paper-rocket.json"
set --
for i in 1.5,20 3,50 6,50 9,40 13,25 18,12 24,5 31,2 38,1; do
	set -- "$@" --impulse "${i%,*},0.2,${i#*,},y,0"
done
"$IMUFREQ" simulate "$R" -o "$T/log.csv" --truth "$T/truth.csv" --quiet --rate 200 \
	--sensor mems-16g --seed 1 --imu-position 0.36 "$@"
ok $? "simulate the MEMS flight with impulses"
"$IMUFREQ" analyze "$T/log.csv" -q -o "$T/r.json" --imu-position 0.36 --rocket "$R"
ok $? "analyze it"
python3 - "$T/r.json" "$T/truth.csv" >"$T/why" 2>&1 <<'PY'
import bisect, csv, json, math, sys
r = json.load(open(sys.argv[1]))
rows = [l for l in open(sys.argv[2]) if not l.startswith("#")]
tr = list(csv.DictReader(rows))
tt = [float(x["time_s"]) for x in tr]
def truth(key, t):
    i = bisect.bisect_left(tt, t)
    a, b = float(tr[i - 1][key]), float(tr[i][key])
    return a + (b - a) * (t - tt[i - 1]) / (tt[i] - tt[i - 1])
fits = [f for f in r["damped_fits"] if f["after"] == "impulse"]
bad, got = [], 0
for f in fits:
    if f["omega_n_rad_s"] is None:
        continue
    got += 1
    tc = 0.5 * (f["t0_s"] + f["t1_s"])
    ew = f["omega_n_rad_s"] / truth("omega_n_rad_s", tc) - 1
    ez = f["zeta"] / truth("zeta", tc) - 1
    print("# impulse %.2f s: span %.2f-%.2f, omega_n %+.1f %%, zeta %+.1f %%, drift %s"
          % (f["disturbance_t_s"], f["t0_s"], f["t1_s"], 100 * ew, 100 * ez,
             f.get("omega_n_drift_per_s")))
    if abs(ew) > 0.05 or abs(ez) > 0.2:
        bad.append(f["disturbance_t_s"])
    # the span starts after the 0.2 s pulse (t0 at or after its end, less 0.03 s)
    pulse = [t for t in (1.5, 3, 6, 9, 13, 18, 24, 31, 38) if t <= f["disturbance_t_s"] + 0.01]
    if pulse and f["t0_s"] < pulse[-1] + 0.2 - 0.03:
        bad.append("start %.3f" % f["t0_s"])
print("# %d of %d impulse fits reported" % (got, len(fits)))
assert len(fits) >= 6 and got >= 5 and not bad, bad
PY
ok $? "impulse fits within 5 % (omega_n) and 20 % (zeta) of the truth, after the pulse, at least 5 of 6 reported"
cat "$T/why"

# Rail exit. With --rocket the rocket file's 6 m rail: where the estimated distance from
# the pad reaches it, against the simulator's rail exit (the last button leaving).
t_rail=$(sed -n 's/^# event rail_exit //p' "$T/truth.csv")
JSON_DEFS="t_rail = $t_rail
rx = [d for d in r['disturbances'] if d['kind'] == 'rail_exit']"
json "$T/r.json" "rail exit from the rocket file's rail length within 0.02 s of the truth ($t_rail s)" \
	'r["settings"]["rail_length_m"] == 6 and r["settings"]["rail_length_source"] == "rocket file" and len(rx) == 1 and abs(rx[0]["t_s"] - t_rail) < 0.02'
# Without one, from the rates: the simulated rail exit has no tip-off, and the first rate
# excursion, the impulse at 1.5 s, comes when the rocket is 200 m up (30 m from the pad
# at 0.54 s, 207 m/s^2): no rail exit, the impulse is an impulse.
"$IMUFREQ" analyze "$T/log.csv" -q -o "$T/r2.json"
ok $? "analyze it without a rail length"
json "$T/r2.json" "without a rail length, no rail exit put at the impulse 1.5 s into the flight" \
	'r["settings"]["rail_length_m"] is None and all(d["t_s"] < 0.6 for d in rx) and any(d["kind"] == "impulse" and abs(d["t_s"] - 1.5) < 0.25 for d in r["disturbances"])'

# Impulses through the CG (the simulator's default point): a lateral force with no
# moment of its own turns the rocket only through the angle of attack it builds over the
# 0.2 s pulse, so the angular acceleration ramps and stayed under its threshold (none of
# the three was found, and the third became a rail exit at 18.2 s); the lateral specific
# force steps with the force. The rail exit (0.239 s in the truth) is the lateral
# specific force's step at release, none at an impulse.
"$IMUFREQ" simulate "$R" -o "$T/cg.csv" --quiet --sensor mems-16g --rate 500 --seed 7 \
	--impulse 6,0.2,150,y --impulse 12,0.2,100,z --impulse 18,0.2,60,y
"$IMUFREQ" analyze "$T/cg.csv" -q -o "$T/cg.json"
ok $? "analyze a flight with impulses through the CG"
json "$T/cg.json" "each impulse through the CG found within 0.25 s of its onset, from the lateral specific force" \
	'all(any(d["kind"] == "impulse" and d["t0_s"] - 0.05 <= t <= d["t1_s"] + 0.05 and d["t0_s"] - t < 0.25 and "lateral" in d["method"] for d in r["disturbances"]) for t in (6, 12, 18)) and all(abs(d["t_s"] - 0.239) < 0.1 for d in r["disturbances"] if d["kind"] == "rail_exit")'
done_testing
