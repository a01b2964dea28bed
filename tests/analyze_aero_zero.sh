#!/bin/sh
# imufreq analyze: the aerodynamic-zero calibration against the simulator's truth (TAP).
# A sensor with known lateral accelerometer biases (which tilt the pad attitude) and no
# other error: the fit must find the biases it was given and bring alpha and beta close
# to the simulator's truth, which the uncorrected pad calibration does not.
. "$IMUFREQ_SRC/tests/tap.sh"
R="$IMUFREQ_SRC/samples/paper-rocket.json"
cat >"$T/sensor.json" <<'JS'
{"preset": "ideal", "accel": {"bias_mps2": [0, -0.12, 0.15]}}
JS
"$IMUFREQ" simulate "$R" -o "$T/log.csv" --truth "$T/truth.csv" --quiet --rate 200 \
	--sensor "$T/sensor.json" --seed 4 --impulse 3,0.2,50,y,0 --impulse 9,0.2,40,z,0 \
	--impulse 18,0.2,12,y,0 --impulse 26,0.2,4,z,0
ok $? "simulate a log with lateral accelerometer biases"
"$IMUFREQ" analyze "$T/log.csv" -q -o "$T/on.json" --angles "$T/on.csv" --rocket "$R"
ok $? "analyze with the rocket's gain"
"$IMUFREQ" analyze "$T/log.csv" -q -o "$T/reg.json" --angles "$T/reg.csv"
ok $? "analyze with the regressed gain"
"$IMUFREQ" analyze "$T/log.csv" -q -o "$T/off.json" --angles "$T/off.csv" --no-aero-zero
ok $? "analyze with --no-aero-zero"
python3 - "$T" "$IMUFREQ_SRC/tests" <<'PY'
import json, sys
d = sys.argv[1]
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, sys.argv[2])
import truth_angles
def rms(name):
    return truth_angles.rms(d + "/" + name + ".csv", d + "/" + name + ".json", d + "/truth.csv")[:2]
fails = 0
def check(cond, msg):
    global fails
    print("# " + ("ok" if cond else "NOT OK") + ": " + msg)
    fails += not cond
on = json.load(open(d + "/on.json"))["estimator"]["aero_zero"]
reg = json.load(open(d + "/reg.json"))["estimator"]["aero_zero"]
off = json.load(open(d + "/off.json"))["estimator"]["aero_zero"]
check(on["applied"] and on["gain"] == "rocket", "rocket gain used: %s" % on["gain"])
check(reg["applied"] and reg["gain"] == "regressed", "regressed gain used: %s" % reg.get("gain"))
check(not off["applied"] and off["gain"] is None and off["gain_reason"] == "off",
      "--no-aero-zero: not applied, null gain with the reason")
b = on["accel_bias_mps2"]
check(abs(b[1] + 0.12) < 0.02 and abs(b[2] - 0.15) < 0.02,
      "lateral biases found within 0.02 m/s^2 of -0.12, 0.15: %.4f %.4f" % (b[1], b[2]))
r_on, r_reg, r_off = rms("on"), rms("reg"), rms("off")
check(r_off[0] > 0.3, "uncorrected alpha RMS is large (%.3f deg)" % r_off[0])
check(max(r_on) < 0.1, "rocket gain: alpha, beta RMS %.3f %.3f deg < 0.1" % r_on)
check(max(r_reg) < 0.15, "regressed gain: alpha, beta RMS %.3f %.3f deg < 0.15" % r_reg)
sys.exit(1 if fails else 0)
PY
ok $? "aero-zero results against the truth (lines above)"
done_testing
