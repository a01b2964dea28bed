#!/bin/sh
# The figures of analyze, compare and aero, read back from the SVG's <desc> (every text of
# the figure, one "kind: text" line each) and its drawing: events marked and labelled,
# modes named in the legend, the resonance interval shaded with the verdict written, units
# on every axis, "no track" on an empty panel, PDF output, and --spectrogram (TAP).
. "$IMUFREQ_SRC/tests/tap.sh"
S=$IMUFREQ_SRC/samples
"$IMUFREQ" aero "$S/paper-rocket.json" --mach 0:1:1 --plot "$T/probe.svg" >/dev/null 2>&1 ||
	skip_all "built without cairo"
desc() { sed -n '/^<desc>/,/^<\/desc>/p' "$1"; }
has() { # FILE LINE description: the figure's <desc> holds exactly LINE
	desc "$1" | grep -qxF -- "$2"; ok $? "$3"
}
# Every axis label ends in a unit in parentheses.
units() { # FILE description
	bad=$(desc "$1" | grep -E '^(x axis|y axis|colour bar): ' | grep -vE '\([^()]+\)$')
	[ -z "$bad" ]; ok $? "$2${bad:+ (no unit: $bad)}"
}

# analyze on the sample flight: events and mode names.
"$IMUFREQ" analyze "$S/paper-flight.csv" -q --plot "$T/a.svg" --spectrogram "$T/a.csv"
ok $? "analyze --plot .svg --spectrogram .csv"
has "$T/a.svg" "event: liftoff" "analyze: lift-off marked and labelled"
has "$T/a.svg" "event: burnout" "analyze: burnout marked and labelled"
has "$T/a.svg" "event: impulse" "analyze: the impulses marked and labelled"
has "$T/a.svg" "event: apogee" "analyze: apogee labelled (at the edge of the axis)"
has "$T/a.svg" "legend: short-period mode (no roll), f > 0" "analyze: the +f ridge named"
desc "$T/a.svg" | grep -q "tracked ridge"; [ $? -ne 0 ]; ok $? "no anonymous 'tracked ridge'"
has "$T/a.svg" "note: no roll resonance: |p| never within 10 % of the pitch frequency" \
	"analyze: the resonance verdict written"
units "$T/a.svg" "analyze: every axis has a unit"

# The spectrogram CSV: header, three numbers a row, both signs of frequency (complex rates).
python3 - "$T/a.csv" >"$T/why" 2>&1 <<'PY'
import sys, csv, math
rows = list(csv.reader(open(sys.argv[1])))
assert rows[0] == ["time_s", "freq_hz", "power_db"], rows[0]
v = [[float(x) for x in r] for r in rows[1:]]
assert len(v) > 1000 and all(len(r) == 3 and all(map(math.isfinite, r)) for r in v)
t = [r[0] for r in v]
assert t == sorted(t), "frames in time order"
assert min(r[1] for r in v) < 0 < max(r[1] for r in v), "two-sided"
assert 0 < t[0] < 2 and 30 < t[-1] < 45, (t[0], t[-1])  # since lift-off, the paper flight
PY
ok $? "--spectrogram: time_s,freq_hz,power_db, time-ordered, two-sided"
[ $? -eq 0 ] || sed 's/^/# /' "$T/why"

# compare on the spinning sample: the shaded resonance interval and its verdict.
"$IMUFREQ" compare "$S/paper-flight-spin.csv" --rocket "$S/paper-rocket.json" \
	--trajectory "$S/paper-flight-spin-truth.csv" -q --plot "$T/c.svg"
ok $? "compare --plot .svg"
desc "$T/c.svg" | grep -qE '^shaded: 3[45]\.[0-9]+ to 39\.[0-9]+ resonance$'
ok $? "compare: the resonance interval (34.3-39.3 s) shaded and labelled"
[ "$(desc "$T/c.svg" | grep -c '^shaded: ')" -ge 4 ]; ok $? "compare: shaded on every time panel"
grep -q 'fill-opacity:0.22' "$T/c.svg"; ok $? "compare: the shading is drawn (translucent fill)"
desc "$T/c.svg" | grep -qE '^note: roll rate vs p_crit .*dwelt near resonance for 4\.9[0-9] s'
ok $? "compare: the verdict written on the figure"
has "$T/c.svg" "legend: theory nutation omega_1/2pi" "compare: theory's modes named (positive spin)"
has "$T/c.svg" "legend: precession (turns against the spin)" "compare: the measured ridge named"
has "$T/c.svg" "legend: roll rate p/2pi (signed)" "compare: signed roll rate on the signed axis"
units "$T/c.svg" "compare: every axis has a unit"

# A flight with nothing above the noise: the frequency panel says so.
python3 - "$T/flat.csv" <<'PY'
import random, sys
random.seed(1)
f = open(sys.argv[1], "w")
f.write("time_s,ax_mps2,ay_mps2,az_mps2,gx_dps,gy_dps,gz_dps\n")
for i in range(12 * 400):
    t = i / 400.0
    ax = 9.80665 if t < 3 else (60.0 if t < 6 else -3.0)
    n = [random.gauss(0, 0.01) for _ in range(3)]
    f.write("%.4f,%.6f,0,0,%.5f,%.5f,%.5f\n" % (t, ax, n[0], n[1], n[2]))
PY
"$IMUFREQ" analyze "$T/flat.csv" -q --plot "$T/flat.svg" 2>/dev/null
has "$T/flat.svg" "note: no track" "an empty panel says 'no track'"

# PDF beside PNG and SVG, by the extension.
"$IMUFREQ" analyze "$S/paper-flight.csv" -q --plot "$T/a.pdf" &&
	[ "$(head -c 5 "$T/a.pdf")" = "%PDF-" ]; ok $? "analyze --plot .pdf writes a PDF"
"$IMUFREQ" aero "$S/paper-rocket.json" --plot "$T/aero.pdf" >/dev/null &&
	[ "$(head -c 5 "$T/aero.pdf")" = "%PDF-" ]; ok $? "aero --plot .pdf writes a PDF"
"$IMUFREQ" analyze "$S/paper-flight.csv" -q --plot "$T/a.jpg" 2>"$T/err"
expect_status 2 $? "--plot .jpg is a usage error"
grep -q ".png, .svg or .pdf" "$T/err"; ok $? "the message names the three formats"

# aero: the damping axes have units.
"$IMUFREQ" aero "$S/paper-rocket.json" --plot "$T/aero.svg" >/dev/null
units "$T/aero.svg" "aero: every axis has a unit"

# A rocket spinning negative (Jackpot 4): nutation is theory's omega_2, below zero.
F=$IMUFREQ_SHARED/flights/ncsu_jackpot4_nsl2026/jackpot_launch_4.csv
if [ -f "$F" ]; then
	"$IMUFREQ" compare "$F" --mount z=135 --rocket "$IMUFREQ_SRC/tests/data/jackpot4-rocket.json" \
		--window 3 -q --plot "$T/j.svg" 2>/dev/null
	has "$T/j.svg" "legend: theory nutation omega_2/2pi" "negative spin: theory's nutation is omega_2"
	has "$T/j.svg" "legend: nutation (turns with the spin)" "negative spin: the nutation ridge named"
	has "$T/j.svg" "event: rail_exit" "Jackpot 4: rail exit marked"
else
	for k in 1 2 3; do ok 0 "# SKIP ../shared is absent"; done
fi
done_testing
