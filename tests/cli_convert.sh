#!/bin/sh
# End-to-end checks of `imufreq convert` (TAP): round trips, layouts, every failure mode.
. "$IMUFREQ_SRC/tests/tap.sh"
GEN="$IMUFREQ_SRC/tests/imfb_gen.py"

python3 "$GEN" "$T/g.imfb" 5000 1000 --types
"$IMUFREQ" convert "$T/g.imfb" "$T/a.imfb" 2>"$T/err"; ok $? "imfb (i16/f32/u32 channels, Python writer) -> imfb"
"$IMUFREQ" convert "$T/a.imfb" "$T/b.imfb"; ok $? "imfb -> imfb again"
cmp -s "$T/a.imfb" "$T/b.imfb"; ok $? "converting imufreq's own imfb is byte-identical"
"$IMUFREQ" convert "$T/a.imfb" "$T/a.csv"; ok $? "imfb -> csv"
"$IMUFREQ" convert --to csv "$T/a.imfb" - >"$T/stdout.csv"; ok $? "imfb -> csv on stdout"
cmp -s "$T/a.csv" "$T/stdout.csv"; ok $? "stdout and file output are the same"
# Check the CSV against the generator's formulas, independently of imufreq's reader.
python3 - "$T/a.csv" <<'PY'; ok $? "CSV values equal the generated ones (deg/s, scale+offset, f32, u32)"
import csv, math, sys
rows = list(csv.reader(open(sys.argv[1])))
assert rows[0] == ["time_s", "ax_mps2", "ay_mps2", "az_mps2", "gx_dps", "gy_dps", "gz_dps",
                   "pressure_pa", "temp_k", "state"], rows[0]
assert len(rows) == 5001
for i, r in enumerate(rows[1:]):
    assert float(r[0]) == i / 1000.0
    assert float(r[1]) == 9.80665 * math.sin(0.01 * i)
    assert abs(float(r[4]) - math.degrees(0.2385 * math.cos(0.003 * i))) < 1e-12
    assert float(r[7]) == ((i * 37) % 20000 - 10000) * 4.0 + 80000.0
    assert abs(float(r[8]) - (288.25 + (i % 10) * 0.5)) < 1e-4
    assert float(r[9]) == i // 100
PY

# CSV -> imfb -> CSV -> imfb: every sample bit for bit, NaN positions included.
python3 - "$T/in.csv" <<'PY'
import math, random, sys
random.seed(2385)
cols = ["time_s", "ax_mps2", "ay_mps2", "az_mps2", "gx_dps", "gy_dps", "gz_dps", "pressure_pa",
        "accel_high_mps2", "baro_alt_m", "temp_k", "mx_t", "my_t", "mz_t", "vn_mps", "ve_mps",
        "vd_mps", "state"]
with open(sys.argv[1], "w") as f:
    f.write(",".join(cols) + "\n")
    for i in range(3000):
        row = [repr(0.00125 * i + 3.7)]
        for c in cols[1:]:
            r = random.random()
            if r < 0.03:
                row.append("")                       # missing: NaN
            elif c == "state":
                row.append(str(i // 500))
            elif r < 0.5:
                row.append(repr(random.uniform(-400, 400)))   # 17 digits
            else:
                row.append("%.6f" % random.uniform(-2000, 2000))  # logger-style
        f.write(",".join(row) + "\n")
PY
"$IMUFREQ" convert "$T/in.csv" "$T/rt1.imfb" 2>"$T/err"; ok $? "imufreq CSV (all 17 channels) -> imfb"
sed 's/^/# /' "$T/err" | head -5
"$IMUFREQ" convert "$T/rt1.imfb" "$T/rt.csv"; ok $? "imfb -> CSV"
"$IMUFREQ" convert "$T/rt.csv" "$T/rt2.imfb" 2>/dev/null; ok $? "CSV -> imfb again"
cmp -s "$T/rt1.imfb" "$T/rt2.imfb"; ok $? "the two imfb files are byte-identical (every sample bit for bit)"
"$IMUFREQ" convert "$T/rt2.imfb" "$T/rt2.csv"; cmp -s "$T/rt.csv" "$T/rt2.csv"; ok $? "and the two CSV files too"
python3 - "$T/in.csv" "$T/rt.csv" <<'PY'; ok $? "CSV values equal the original ones bit for bit, deg/s gyro numbers included (issue 14), NaN where they were"
import csv, struct, sys
a = list(csv.reader(open(sys.argv[1])))
b = list(csv.reader(open(sys.argv[2])))
assert a[0] == b[0], (a[0], b[0])
assert len(a) == len(b) == 3001
bits = lambda v: struct.pack("<d", float(v))
bad = 0
for ra, rb in zip(a[1:], b[1:]):
    for j, (x, y) in enumerate(zip(ra, rb)):
        if x == "":
            assert y == "", (x, y)
        elif bits(x) != bits(y):
            bad += 1
            print("#", a[0][j], x, y)
assert bad == 0, "%d values changed" % bad
PY
# Some of the random deg/s numbers share their rad/s sample with another deg/s number:
# only the numbers kept from the source make the round trip exact for them.
python3 - "$T/in.csv" <<'PY'; ok $? "the random gyro values include deg/s numbers another one rounds to the same rad/s"
import csv, math, struct, sys
k = math.pi / 180
n = 0
for r in list(csv.reader(open(sys.argv[1])))[1:]:
    for x in r[4:7]:
        if x:
            d = float(x)
            up = struct.unpack("<d", struct.pack("<q", struct.unpack("<q", struct.pack("<d", d))[0] + 1))[0]
            dn = struct.unpack("<d", struct.pack("<q", struct.unpack("<q", struct.pack("<d", d))[0] - 1))[0]
            n += (up * k == d * k) or (dn * k == d * k)
print("# %d gyro values have a deg/s neighbour with the same rad/s sample" % n)
assert n > 0
PY
"$IMUFREQ" convert --to imfb "$T/in.csv" - | "$IMUFREQ" convert --format imfb - "$T/pipe.csv" 2>/dev/null
cmp -s "$T/rt.csv" "$T/pipe.csv"; ok $? "through a pipe: imfb on stdout, read from stdin"

# Truncated and damaged input.
head -c 30000 "$T/a.imfb" >"$T/cut.imfb"
"$IMUFREQ" convert "$T/cut.imfb" "$T/cut.csv" 2>"$T/err"; expect_status 1 $? "imfb cut inside block 0 (no whole block) fails"
grep -q "cut.imfb: byte [0-9]*: file cut inside block 0 .*no whole block" "$T/err"; ok $? "naming the file and the byte offset"
[ ! -e "$T/cut.csv" ]; ok $? "and writes no output"
python3 "$GEN" "$T/two.imfb" 20000 1000   # two blocks (16384 rows of 7 f64 channels, then 3616)
head -c 1000000 "$T/two.imfb" >"$T/cut1.imfb"
"$IMUFREQ" convert "$T/cut1.imfb" "$T/cut1.csv" 2>"$T/err"; ok $? "imfb cut inside block 1 converts block 0 (exit 0)"
grep -q "warning: .*cut inside block 1" "$T/err"; ok $? "and warns where it was cut"
python3 -c "
import sys; b = bytearray(open(sys.argv[1], 'rb').read()); b[len(b) // 2] ^= 1
open(sys.argv[2], 'wb').write(b)" "$T/a.imfb" "$T/bad.imfb"
"$IMUFREQ" convert "$T/bad.imfb" "$T/bad.csv" 2>"$T/err"; expect_status 1 $? "damaged imfb fails"
grep -q "block 0 (rows 0-4999): checksum mismatch" "$T/err"; ok $? "naming the damaged block"
[ ! -e "$T/bad.csv" ]; ok $? "and writes no output"

# A foreign binary log through a layout: 4-byte header, 16-byte records.
python3 - "$T/tiny.bin" <<'PY'
import struct, sys
with open(sys.argv[1], "wb") as f:
    f.write(b"TINY")
    for i in range(300):
        f.write(struct.pack("<Hhfii", (65500 + 7 * i) & 0xFFFF, i - 150, 1.5 - i / 100,
                            404000 + i, -250 + i))
    f.write(b"\x01\x02\x03")
PY
"$IMUFREQ" convert --layout "$IMUFREQ_SRC/tests/data/tiny.layout.json" "$T/tiny.bin" "$T/tiny.csv" 2>"$T/err"
ok $? "layout-decoded log converts"
grep -q "the last record is cut (3 of 16" "$T/err"; ok $? "cut last record reported"
python3 - "$T/tiny.csv" <<'PY'; ok $? "layout values: wrapped u16 ms, i16*0.1 deg/s, f32 g, u32/4 Pa, cm"
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
assert rows[0] == ["time_s", "ax_mps2", "gx_dps", "pressure_pa", "baro_alt_m"], rows[0]
assert len(rows) == 301
for i, r in enumerate(rows[1:]):
    assert abs(float(r[0]) - (65500 + 7 * i) / 1000) < 1e-9, (i, r[0])
    assert abs(float(r[2]) - (i - 150) * 0.1) < 1e-9
    assert float(r[3]) == (404000 + i) * 0.25
    assert abs(float(r[4]) - (-250 + i) / 100) < 1e-12
PY
"$IMUFREQ" convert --layout "$IMUFREQ_SRC/tests/data/tiny.layout.json" "$T/tiny.bin" "$T/tiny.imfb" &&
	"$IMUFREQ" convert "$T/tiny.imfb" "$T/tiny2.csv" 2>/dev/null && cmp -s "$T/tiny.csv" "$T/tiny2.csv"
ok $? "layout -> imfb -> csv equals layout -> csv"
printf '{"byte_order":"little","framing":"fixed","record_size":4,"records":[{"fields":[{"offset":0,"type":"int17","channel":"ax","unit":"g"}]}]}' >"$T/bad.json"
"$IMUFREQ" convert --layout "$T/bad.json" "$T/tiny.bin" "$T/x.csv" 2>"$T/err"; expect_status 1 $? "bad layout fails"
grep -q 'bad.json: records\[0\].fields\[0\].type: "int17" is not a type' "$T/err"; ok $? "naming the JSON path"

# Usage errors (exit 2) and failures (exit 1).
"$IMUFREQ" convert "$T/a.imfb" 2>/dev/null; expect_status 2 $? "one file name is a usage error"
"$IMUFREQ" convert --to xml "$T/a.imfb" - 2>/dev/null; expect_status 2 $? "--to xml is a usage error"
"$IMUFREQ" convert "$T/a.imfb" "$T/out.dat" 2>"$T/err"; expect_status 2 $? "unknown extension needs --to"
grep -q "use --to" "$T/err"; ok $? "and says so"
"$IMUFREQ" convert --to imfb "$T/a.imfb" "$T/out.dat"; ok $? "--to imfb with any name"
"$IMUFREQ" convert --frob "$T/a.imfb" - 2>/dev/null; expect_status 2 $? "unknown option"
"$IMUFREQ" convert "$T/nonexistent.imfb" "$T/x.csv" 2>"$T/err"; expect_status 1 $? "missing input fails"
grep -q "cannot open" "$T/err"; ok $? "with the reason"
"$IMUFREQ" convert --to csv "$T/a.imfb" /dev/full 2>/dev/null; expect_status 1 $? "output to /dev/full fails"
"$IMUFREQ" convert --to csv "$T/a.imfb" - >/dev/full 2>/dev/null; expect_status 1 $? "stdout to /dev/full fails"
"$IMUFREQ" convert "$T/a.imfb" "$T/no/such/dir/x.csv" 2>/dev/null; expect_status 1 $? "output directory missing fails"
echo keep >"$T/keep.csv"
"$IMUFREQ" convert "$T/bad.imfb" "$T/keep.csv" 2>/dev/null; expect_status 1 $? "failed conversion"
[ "$(cat "$T/keep.csv")" = keep ]; ok $? "leaves an existing output untouched"
"$IMUFREQ" convert "$T" "$T/x.csv" 2>"$T/err"; expect_status 1 $? "a directory as input fails"
if [ "$(id -u)" -ne 0 ]; then
	mkdir "$T/ro" && chmod 555 "$T/ro"
	"$IMUFREQ" convert "$T/a.imfb" "$T/ro/x.csv" 2>/dev/null; expect_status 1 $? "a directory without write permission fails"
	chmod 755 "$T/ro"
fi
# SIGTERM in the middle of a long conversion: no partial output, no temporary file.
python3 "$GEN" "$T/big.imfb" 600000 1000
mkdir "$T/sig"
"$IMUFREQ" convert "$T/big.imfb" "$T/sig/big.csv" &
pid=$!
# Under valgrind the process needs seconds to start (and convert minutes to write): the
# signal comes later, after imufreq's own handler is installed.
if [ "${IMUFREQ_VALGRIND:-0}" = 1 ]; then sleep 10; else sleep 0.5; fi
kill -TERM $pid 2>/dev/null
wait $pid
st=$?
[ $st -eq 143 ] || echo "# convert exited $st before the signal (machine fast or loaded)"
[ -z "$(ls -A "$T/sig")" ]; ok $? "SIGTERM mid-write leaves nothing in the output directory"
[ -z "$(ls -A "$T" | grep '^\.')" ]; ok $? "no temporary file left behind"
"$IMUFREQ" convert - "$T/stdin.csv" <"$T/a.imfb"; ok $? "input from stdin"
cmp -s "$T/a.csv" "$T/stdin.csv"; ok $? "same as from the file"

mkfifo "$T/fifo" && { cat "$T/a.imfb" >"$T/fifo" & }
"$IMUFREQ" convert "$T/fifo" "$T/fifo.csv"; ok $? "input from a FIFO"
wait
cmp -s "$T/a.csv" "$T/fifo.csv"; ok $? "same as from the file"
"$IMUFREQ" convert --layout "$IMUFREQ_SRC/tests/data/tiny.layout.json" /dev/null "$T/empty.csv" 2>"$T/err"
ok $? "an empty layout-described log converts (header only)"
[ "$(cat "$T/empty.csv")" = "time_s,ax_mps2,gx_dps,pressure_pa,baro_alt_m" ]; ok $? "to a header-only CSV"
grep -q "ends inside its 4-byte header" "$T/err"; ok $? "with a warning"

# The shared log input options (imufreq(1), LOG INPUT OPTIONS): a log whose columns
# imufreq does not recognise converts with --map, --unit and --axes. Expected values are
# computed here from the input, not by imufreq.
python3 - "$T/odd.csv" <<'PY'
import sys
with open(sys.argv[1], "w") as f:
    f.write("tick,A1,A2,A3,G1,G2,G3\n")
    for i in range(200):
        f.write("%d,%r,%r,%r,%r,%r,%r\n" % (i * 5, 0.25 + i / 1000, -1.5 + i / 400, 0.75,
                                           12.5 + i / 8, -3.25, 0.5 - i / 50))
PY
"$IMUFREQ" convert "$T/odd.csv" "$T/odd-out.csv" 2>"$T/err"
expect_status 1 $? "columns imufreq does not recognise: convert fails without --map"
"$IMUFREQ" convert --map time=tick,ax=A1,ay=A2,az=A3,gx=G1,gy=G2,gz=G3 --unit time=ms,accel=g \
	--axes x=-y,y=+x,z=+z "$T/odd.csv" "$T/odd-out.csv" 2>"$T/err"
ok $? "convert --map --unit --axes"
python3 - "$T/odd.csv" "$T/odd-out.csv" <<'PY'; ok $? "output: time in s, accel in m/s^2 (g0 = 9.80665), axes permuted and signed"
import csv, sys
src = list(csv.reader(open(sys.argv[1])))[1:]
out = list(csv.reader(open(sys.argv[2])))
assert out[0][:7] == ["time_s", "ax_mps2", "ay_mps2", "az_mps2", "gx_dps", "gy_dps", "gz_dps"], out[0]
assert len(out) == len(src) + 1
g0 = 9.80665
for s, o in zip(src, out[1:]):
    s = [float(v) for v in s]
    o = [float(v) for v in o]
    want = [s[0] / 1000, -s[2] * g0, s[1] * g0, s[3] * g0, -s[5], s[4], s[6]]
    for w, v in zip(want, o):
        assert abs(w - v) <= 1e-12 * max(1, abs(w)), (s, o)
PY
"$IMUFREQ" convert --axes x=+y,y=+x,z=+z "$T/a.imfb" "$T/mirror.csv" 2>"$T/err"
expect_status 2 $? "convert --axes with a mirror image is a usage error"
[ ! -e "$T/mirror.csv" ]; ok $? "and writes nothing"
"$IMUFREQ" convert --help | grep -q -- '--map CH=COLUMN'; ok $? "convert --help lists the log input options"

# The PSAS Launch 12 stream (skipped without ../shared).
L12="$IMUFREQ_SHARED/flights/psas_l12_2015/telemetry.log"
if [ -f "$L12" ]; then
	"$IMUFREQ" convert --layout "$IMUFREQ_SRC/samples/psas-l12.layout.json" "$L12" "$T/l12.imfb"
	ok $? "PSAS telemetry.log -> imfb"
	"$IMUFREQ" convert "$T/l12.imfb" - | awk 'END { exit !(NR == 40610) }'; ok $? "40,609 samples"
fi
done_testing
