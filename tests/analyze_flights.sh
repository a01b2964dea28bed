#!/bin/sh
# imufreq analyze on the real flight logs of ../shared/flights (PROVENANCE.md): the
# analysis completes, finds lift-off, burnout and apogee where the provenance (or the
# logger's own record) puts them, and reports a track. Skipped without ../shared.
. "$IMUFREQ_SRC/tests/tap.sh"
# meson's TAP protocol counts exit status 77 as an error: skip with a plan of 0, status 0.
if [ ! -d "$IMUFREQ_SHARED/flights" ]; then echo "1..0 # SKIP ../shared is absent"; exit 0; fi
F="$IMUFREQ_SHARED/flights"
"$IMUFREQ" analyze --help >/dev/null 2>&1 || { echo "1..0 # SKIP analyze is not built"; exit 0; }

# check REPORT "description" PYTHON-EXPRESSION (r = the report, ev(name) = event time,
# tl = lift-off time); exit status of the expression's truth.
JSON_DEFS='
def ev(k): return r["events"][k]["t_s"]
tl = ev("liftoff")
def good(m): return sum(1 for x in m["freq_hz"] if x is not None)'
check() { json "$@"; }
# json_get FILE PYTHON-EXPRESSION: its value (r = the JSON document).
json_get() { python3 -c 'import json, sys; r = json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"; }

# Hedy (CATS Vega, 100 Hz, longitudinal axis -Y): ts 0 ~ lift-off; the onboard filter
# (flightInfo.csv) has its maximum height at 33.3 s and the velocity maximum (burnout) at
# 8.05 s; the minimum pressure (baro.csv) is at 33.9 s.
h="$F/hedy_tust_2025/imu.csv"
"$IMUFREQ" analyze "$h" --axes x=-y,y=+x,z=+z -q -o "$T/hedy.json" 2>"$T/err"
ok $? "hedy: analysis completes"
check "$T/hedy.json" "hedy: lift-off within 0.3 s of ts 0" 'abs(tl) < 0.3'
check "$T/hedy.json" "hedy: burnout within 0.3 s of the velocity maximum (8.05 s)" 'abs(ev("burnout") - 8.05) < 0.3'
# imu.csv has no barometer: the apogee is the unaided inertial one.
check "$T/hedy.json" "hedy: unaided inertial apogee within 2 s of the filter's (33.3 s)" 'abs(r["estimator"]["apogee_from_velocity_t_s"] - 33.3) < 2.0'
check "$T/hedy.json" "hedy: the events' apogee is the estimator's, said so" 'ev("apogee") == r["estimator"]["apogee_from_velocity_t_s"] and r["events"]["apogee"]["method"].startswith("estimator")'
"$IMUFREQ" inspect --json "$h" --axes x=-y,y=+x,z=+z >"$T/hedy-inspect.json" 2>"$T/err"
still=$(json_get "$T/hedy-inspect.json" 'r["events"]["pad"]["found"]')
check "$T/hedy.json" "hedy: the pad as still as inspect finds it ($still)" "r['pad']['still'] == $still"
# The fit after the impulse at 0.45 s locked onto a vibration (-23.4 Hz at about 90 m/s:
# 3.8 m flown per cycle) and was reported as a result.
check "$T/hedy.json" "hedy: the 23.4 Hz vibration fit flagged implausible, not reported" 'any("implausible" in (d.get("freq_hz_reason") or "") for d in r["damped_fits"]) and all(d["freq_hz"] is None or abs(d["freq_hz"]) < 20 for d in r["damped_fits"])'
check "$T/hedy.json" "hedy: a track with frames above the noise" 'all(good(m) > 50 for m in r["track"])'

# Intrepid III (EasyMega, AltosUI CSV): time since boost; burnout about 5.7 s, apogee at
# 39.8 s (PROVENANCE.md); peak speed 581 m/s.
i="$F/issuiuc_intrepid3_irec2023/irec_2023_easymega.csv"
"$IMUFREQ" analyze "$i" -q -o "$T/intrepid.json" 2>"$T/err"
ok $? "intrepid: analysis completes"
check "$T/intrepid.json" "intrepid: lift-off within 0.3 s of boost (0 s)" 'abs(tl) < 0.3'
check "$T/intrepid.json" "intrepid: burnout within 0.4 s of 5.7 s" 'abs(ev("burnout") - 5.7) < 0.4'
check "$T/intrepid.json" "intrepid: apogee within 0.6 s of 39.8 s" 'abs(ev("apogee") - 39.8) < 0.6'
# The shock 0.5 s before the barometric apogee (39.72 s) was deploy1 "after apogee".
"$IMUFREQ" inspect --json "$i" >"$T/intrepid-inspect.json" 2>"$T/err"
still=$(json_get "$T/intrepid-inspect.json" 'r["events"]["pad"]["found"]')
check "$T/intrepid.json" "intrepid: the pad as still as inspect finds it ($still)" "r['pad']['still'] == $still"
check "$T/intrepid.json" "intrepid: deployments only after apogee" 'all(ev(k) is None or ev(k) >= ev("apogee") for k in ("deploy1", "deploy2"))'
# The peak angles are taken where they mean something: lift-off to apogee minus 25 % of
# the climb. Near apogee (airspeed ~50 m/s, drifted velocity) the total angle exceeded
# 90 deg and alpha read 177 deg; before the cut the rocket flies nose first.
check "$T/intrepid.json" "intrepid: peak span ends 25 % of the climb before apogee" 'abs(r["estimator"]["peak_span_t1_s"] - (ev("apogee") - 0.25 * (ev("apogee") - tl))) < 0.05'
check "$T/intrepid.json" "intrepid: peak angles inside the span and below 45 deg" 'all(r["estimator"][k] <= r["estimator"]["peak_span_t1_s"] for k in ("t_peak_alpha_s", "t_peak_beta_s", "t_peak_total_aoa_s")) and r["estimator"]["peak_total_aoa_deg"] < 45 and abs(r["estimator"]["peak_alpha_deg"]) < 45'
check "$T/intrepid.json" "intrepid: peak speed within 5 % of 581 m/s" 'abs(r["estimator"]["max_airspeed_mps"] / 581 - 1) < 0.05'
check "$T/intrepid.json" "intrepid: spinning rocket analysed as the complex non-rolling rate; the mode turning with the spin (negative: p < 0) tracked as nutation" 'r["signal"]["name"] == "rates" and r["signal"]["frame"] == "non-rolling" and len(r["track"]) == 2 and r["track"][1]["label"].count("nutation") > 100'
# The complex angle sees the slow mode too on this log (the rate's slow line is weak).
"$IMUFREQ" analyze "$i" --signal complex -q -o "$T/intrepid-xi.json" 2>"$T/err"
check "$T/intrepid-xi.json" "intrepid: with --signal complex both modes tracked and labelled (nutation -, precession +)" 'len(r["track"]) == 2 and all(good(m) > 100 for m in r["track"]) and r["track"][1]["label"].count("nutation") > 100 and r["track"][0]["label"].count("precession") > 100'

# Jackpot (FIRM, board axes 45 deg to the rocket): motor burn 3337.4 to 3340.0 s (the
# logger's states M and C), the FIRM filter's maximum height at 3354.9 s (apogee 1403.9 m
# in metadata.json), coast state until 3359.3 s.
j="$F/ncsu_jackpot4_nsl2026/jackpot_launch_4.csv"
"$IMUFREQ" analyze "$j" --mount z=135 -q -o "$T/jackpot.json" 2>"$T/err"
ok $? "jackpot: analysis completes"
check "$T/jackpot.json" "jackpot: lift-off within 0.4 s before the M state (3337.4 s)" '-0.4 < tl - 3337.4 < 0.05'
check "$T/jackpot.json" "jackpot: burnout within 0.2 s of the C state (3340.0 s)" 'abs(ev("burnout") - 3340.05) < 0.2'
check "$T/jackpot.json" "jackpot: apogee within 1 s of the filter's maximum height" 'abs(ev("apogee") - 3354.9) < 1.0'
check "$T/jackpot.json" "jackpot: apogee height within 3 % of 1403.9 m" 'abs(r["estimator"]["apogee_alt_m"] / 1403.9 - 1) < 0.03'
# In the last 4 s before apogee the strongest lines lie at -0.45 and +0.6 Hz, below the
# 2.12 s window's resolution floor (0.94 Hz); the weaker lines at -1.5 and +2 Hz there,
# 21-25 dB under them, are taken as their leakage and not tracked (14 and 21 frames
# fewer than when the search began at the band's 0.5 Hz edge and never saw the lines
# below it): more than 40 frames a mode.
"$IMUFREQ" inspect --json "$j" --mount z=135 >"$T/jackpot-inspect.json" 2>"$T/err"
still=$(json_get "$T/jackpot-inspect.json" 'r["events"]["pad"]["found"]')
check "$T/jackpot.json" "jackpot: the pad as still as inspect finds it ($still)" "r['pad']['still'] == $still"
check "$T/jackpot.json" "jackpot: deployments only after apogee" 'all(ev(k) is None or ev(k) >= ev("apogee") for k in ("deploy1", "deploy2"))'
check "$T/jackpot.json" "jackpot: a track" 'all(good(m) > 40 for m in r["track"])'
# PSAS Launch 12 (ADIS16405 at about 807 Hz through samples/psas-l12.layout.json):
# lift-off about 4.5 s after the first sample, CTI N2501 burn of about 6 s, pitch/yaw
# spectra about 1.7 Hz early in coast drifting to 0.6 Hz (flights/psas_l12_2015/README.md).
p="$F/psas_l12_2015/telemetry.log"
"$IMUFREQ" analyze --layout "$IMUFREQ_SRC/samples/psas-l12.layout.json" "$p" --gap-factor 80 -q -o "$T/psas.json" 2>"$T/err"
ok $? "psas: analysis completes"
check "$T/psas.json" "psas: lift-off 4 to 5 s after the first sample" '4.0 < tl - r["input"]["t_first_s"] < 5.0'
check "$T/psas.json" "psas: burnout 5 to 7 s after lift-off" '5.0 < ev("burnout") - tl < 7.0'
# No barometer in the telemetry used: the apogee is the estimator's (34.0 s after
# lift-off), not null.
check "$T/psas.json" "psas: the apogee reported, from the estimator" 'ev("apogee") == r["estimator"]["apogee_from_velocity_t_s"] and 30 < ev("apogee") - tl < 38'
check "$T/psas.json" "psas: a track between 0.5 and 2.5 Hz" 'good(r["track"][0]) > 50 and 0.5 < sorted(x for x in r["track"][0]["freq_hz"] if x is not None)[good(r["track"][0]) // 2] < 2.5'
done_testing
