#!/bin/sh
# imufreq analyze: axes from the data (TAP). A simulated log whose accelerometer and gyro
# columns are turned as a board mounted another way would log them: the analysis finds
# the rotation from the boost's specific force, says so, and gives alpha and beta within
# 0.5 deg RMS of the simulator's truth; a log whose axes are right keeps its report.
. "$IMUFREQ_SRC/tests/tap.sh"
R="$IMUFREQ_SRC/samples/paper-rocket.json"
"$IMUFREQ" simulate "$R" -o "$T/log.csv" --truth "$T/truth.csv" --quiet --rate 200 \
	--seed 4 --impulse 3,0.2,50,y,0 --impulse 9,0.2,40,z,0 --impulse 18,0.2,12,y,0
ok $? "simulate a log"
# turn NAME ROWS: the log as a board with body = ROWS * sensor logs it (sensor = ROWS^T body)
turn() {
	python3 - "$T/log.csv" "$T/$1.csv" "$2" <<'PY'
import csv, sys
src, dst, spec = sys.argv[1], sys.argv[2], sys.argv[3]
r = [[float(x) for x in row.split(",")] for row in spec.split(";")]
rows = list(csv.reader(l for l in open(src) if not l.startswith("#")))
h = rows[0]
acc = [h.index(c) for c in ("ax_mps2", "ay_mps2", "az_mps2")]
gyr = [h.index(c) for c in ("gx_dps", "gy_dps", "gz_dps")]
with open(dst, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(h)
    for row in rows[1:]:
        for idx in (acc, gyr):
            b = [float(row[i]) for i in idx]
            s = [sum(r[i][j] * b[i] for i in range(3)) for j in range(3)]
            for k, i in enumerate(idx):
                row[i] = repr(s[k])
        w.writerow(row)
PY
}
c2=0.9993908270190958 s2=0.03489949670250097 c30=0.8660254037844387
turn cats "0,-1,0;1,0,0;0,0,1"
turn upside "-1,0,0;0,-1,0;0,0,1"
turn tilt2 "$c2,0,-$s2;0,1,0;$s2,0,$c2"
turn tilt30 "$c30,0,-0.5;0,1,0;0.5,0,$c30"
"$IMUFREQ" analyze "$T/log.csv" -q -o "$T/plain.json" --angles "$T/plain.a.csv"
ok $? "analyze the log as simulated"
python3 - "$T/plain.json" <<'PY'
import json, sys
sys.exit("axes" in json.load(open(sys.argv[1]))["settings"])
PY
ok $? "axes that are right: no settings.axes (the report is today's)"
"$IMUFREQ" analyze "$T/log.csv" --mount roll=30 -q -o "$T/roll.json" &&
	"$IMUFREQ" analyze "$T/log.csv" --mount x=-30 -q -o "$T/xm30.json" &&
	cmp -s "$T/roll.json" "$T/xm30.json"
ok $? "--mount roll=30 (the board turned 30 deg from the fins) is x=-30"
for c in cats upside tilt2 tilt30; do
	"$IMUFREQ" analyze "$T/$c.csv" -o "$T/$c.json" --angles "$T/$c.a.csv" >"$T/$c.out" 2>&1
	ok $? "analyze $c"
done
grep -q "axes from the data: x=-y,y=+x,z=+z, tilt 0\.[0-3] deg" "$T/cats.out"
ok $? "cats: the summary names the permutation"
grep -q "axes from the data: x=-x,y=-y,z=+z" "$T/upside.out"
ok $? "upside-down: the summary names -x as the nose"
grep -Eq "axes from the data: x=\+x,y=\+y,z=\+z, tilt (1\.[7-9]|2\.[0-3]) deg" "$T/tilt2.out"
ok $? "2 deg tilt: measured and said"
grep -Eq "axes from the data: --mount y=(29\.[7-9]|30\.[0-3]) " "$T/tilt30.out"
ok $? "30 deg tilt about y: the --mount that gives it"
"$IMUFREQ" analyze "$T/tilt30.csv" --mount y=30 -q -o "$T/given.json"
ok $? "analyze tilt30 with --mount y=30"
python3 - "$T/given.json" <<'PY'
import json, sys
sys.exit("axes" in json.load(open(sys.argv[1]))["settings"] and 1 or 0)
PY
ok $? "the option the summary named leaves nothing for the data to turn"
python3 - "$T" "$IMUFREQ_SRC/tests" <<'PY'
import json, sys
d = sys.argv[1]
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, sys.argv[2])
import truth_angles
def rms(name):
    return truth_angles.rms(d + "/" + name + ".a.csv", d + "/" + name + ".json", d + "/truth.csv")
fails = 0
for name in ("plain", "cats", "upside", "tilt2", "tilt30"):
    ra, rb, n = rms(name)
    good = ra < 0.5 and rb < 0.5 and n > 100
    print("# %s: %s alpha RMS %.3f deg, beta %.3f deg over %d samples" %
          ("ok" if good else "NOT OK", name, ra, rb, n))
    fails += not good
    if name != "plain":
        ax = json.load(open(d + "/" + name + ".json"))["settings"]["axes"]
        if ax["source"] != "data":
            print("# NOT OK: %s settings.axes.source %s" % (name, ax["source"]))
            fails += 1
# A permutation is applied exactly, as --axes would: the report is the plain one's.
plain = json.load(open(d + "/plain.json"))
for name in ("cats", "upside"):
    r = json.load(open(d + "/" + name + ".json"))
    del r["settings"]["axes"]
    same = all(r[k] == plain[k] for k in plain if k != "input")
    print("# %s: %s report as the log's own axes give" % ("ok" if same else "NOT OK", name))
    fails += not same
sys.exit(1 if fails else 0)
PY
ok $? "alpha and beta within 0.5 deg RMS of the truth (lines above)"
done_testing
