#!/bin/sh
# imufreq analyze: the automatic STFT window (imufreq(1) --window) against the rule's
# closed forms on logs whose line is known: a steady tone of f Hz in the pitch gyro must
# get (min_cycles + 1) / f (the resolution bound, min_cycles 2); the same tone over a
# span too short for it the span bound (a quarter of the span); a chirp fast enough
# that 1 / sqrt(df/dt) lies below 3 / f the chirp bound; --window as given, never
# changed. TAP.
. "$IMUFREQ_SRC/tests/tap.sh"
# mklog FILE F0 FDOT: 200 Hz, pad 3 s, a 60 m/s^2 boost of 3 s, then coast; from lift-off
# + 1 s the pitch gyro holds 0.05 rad/s at f(t) = F0 + FDOT (t - 4) Hz and a little noise.
mklog() {
	python3 - "$1" "$2" "$3" <<'PY'
import math, random, sys
random.seed(5)
f0, fd = float(sys.argv[2]), float(sys.argv[3])
with open(sys.argv[1], "w") as f:
    f.write("time_s,ax_mps2,ay_mps2,az_mps2,gx_dps,gy_dps,gz_dps\n")
    g = 9.80665
    for i in range(0, 30 * 200):
        t = i / 200.0
        tau = t - 3.0
        ax = g if tau < 0 else (60.0 if tau < 3 else -3.0)
        gy = 0.0
        if t >= 4.0:
            u = t - 4.0
            gy = 0.05 * math.sin(2 * math.pi * (f0 * u + 0.5 * fd * u * u)) * 180 / math.pi
        gy += random.gauss(0, 0.05)
        f.write("%.4f,%.9g,0,0,0,%.9g,0\n" % (t, ax, gy))
PY
}
mklog "$T/tone.csv" 1.5 0
"$IMUFREQ" analyze "$T/tone.csv" --signal gy --end 28 -q -o "$T/tone.json"
ok $? "analyze a 1.5 Hz tone"
json "$T/tone.json" "1.5 Hz tone: the resolution bound, 3 periods = 2 s (within 3 %)" \
	'r["stft"]["window_choice"]["binding"] == "resolution" and abs(r["settings"]["window_s"] / 2.0 - 1) < 0.03 and r["settings"]["window_auto"] is True'
json "$T/tone.json" "the coarse pass saw the line in most frames at 1.5 Hz" \
	'r["stft"]["window_choice"]["line_frames"] >= 0.8 * r["stft"]["window_choice"]["coarse_frames"] and abs(r["stft"]["window_choice"]["f_line_hz"] / 1.5 - 1) < 0.02'
json "$T/tone.json" "the track holds the tone (median within 1 %)" \
	'abs(sorted(x for x in r["track"][0]["freq_hz"] if x is not None)[len([x for x in r["track"][0]["freq_hz"] if x is not None]) // 2] / 1.5 - 1) < 0.01'
mklog "$T/fast.csv" 6 0
"$IMUFREQ" analyze "$T/fast.csv" --signal gy --end 28 -q -o "$T/fast.json"
json "$T/fast.json" "6 Hz tone: 0.5 s (shorter than the old 1 s default)" \
	'r["stft"]["window_choice"]["binding"] == "resolution" and abs(r["settings"]["window_s"] / 0.5 - 1) < 0.03'
# Span 4 to 10 s log time (lift-off at 3 s: 7 s analysed): a 0.8 Hz tone wants 3.75 s,
# a quarter of the span is 1.75 s.
mklog "$T/slow.csv" 0.8 0
"$IMUFREQ" analyze "$T/slow.csv" --signal gy --end 10 -q -o "$T/slow.json"
json "$T/slow.json" "0.8 Hz tone over 7 s: the span bound, a quarter of the span" \
	'r["stft"]["window_choice"]["binding"] == "span" and abs(r["settings"]["window_s"] - r["stft"]["window_choice"]["t_span_s"]) < 0.01 and r["settings"]["window_s"] < 3.75 / 2'
# 0.3 Hz rising at 0.3 Hz/s from 4 s, to 12 s: coarse frames see about 0.6 to 2.1 Hz
# (median ~1.35: 3 periods ~2.2 s), and 1 / sqrt(0.3) = 1.83 s caps it (above the
# 2-period 1.5 s under which the median line would be lost).
mklog "$T/chirp.csv" 0.3 0.3
"$IMUFREQ" analyze "$T/chirp.csv" --signal gy --end 12 -q -o "$T/chirp.json"
json "$T/chirp.json" "chirp: df/dt measured within 20 % of 0.3 Hz/s" \
	'abs(r["stft"]["window_choice"]["chirp_hz_per_s"] / 0.3 - 1) < 0.2'
json "$T/chirp.json" "chirp: the window is the chirp bound 1 / sqrt(df/dt), under 3 / f_line" \
	'r["stft"]["window_choice"]["binding"] == "chirp" and abs(r["settings"]["window_s"] - r["stft"]["window_choice"]["chirp_hz_per_s"] ** -0.5) < 0.01 and r["settings"]["window_s"] < r["stft"]["window_choice"]["t_resolve_s"]'
"$IMUFREQ" analyze "$T/slow.csv" --signal gy --end 28 --window 1.7 -q -o "$T/given.json"
json "$T/given.json" "--window 1.7: used as given, reported as given" \
	'r["settings"]["window_s"] == 1.7 and r["settings"]["window_auto"] is False and r["stft"]["window_choice"]["binding"] == "given" and r["stft"]["window_choice"]["f_line_hz"] is None'

# The drift below the band's edge. The paper rocket with two impulses (6 s and 12 s) and
# nothing after: near apogee the pitch-over rate grows as the speed falls, a drift well
# below 0.5 Hz. Searched only from the band's 0.5 Hz edge, it went unseen: the coarse
# pass took its leakage at the edge for the median line (0.73 Hz, a 2.75 s window) and
# the track followed its first sidelobe, a steady 1.0 Hz from 30 s to apogee, while the
# truth's mode fell from 0.92 to 0.35 Hz.
"$IMUFREQ" simulate "$IMUFREQ_SRC/samples/paper-rocket.json" -o "$T/drift.csv" \
	--truth "$T/drift-truth.csv" --truth-every 10 --quiet --sensor tactical \
	--impulse 6,0.2,50,y,0 --impulse 12,0.2,30,z,0
"$IMUFREQ" analyze "$T/drift.csv" -q -o "$T/drift.json"
ok $? "analyze the flight with a drift near apogee"
JSON_DEFS="
import bisect, csv, math
rows = [l for l in open('$T/drift-truth.csv') if not l.startswith('#')]
tr = list(csv.DictReader(rows))
tt = [float(x['time_s']) for x in tr]
def f_true(t):
    return float(tr[min(bisect.bisect_left(tt, t), len(tt) - 1)]['omega_rad_s']) / (2 * math.pi)
off = [(t, f) for m in r['track'] for t, f in zip(m['t_s'], m['freq_hz'])
       if f is not None and t > 25 and abs(abs(f) / f_true(t) - 1) > 0.2]"
json "$T/drift.json" "no line more than 20 % off the truth tracked after 25 s (the drift's sidelobe)" \
	'not off'
done_testing
