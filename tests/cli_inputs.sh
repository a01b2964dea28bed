#!/bin/sh
# Inputs (issue 15 item 7): compressed logs, decimal commas, files that are not logs (TAP).
. "$IMUFREQ_SRC/tests/tap.sh"
PF=$IMUFREQ_SRC/samples/paper-flight.csv
PR=$IMUFREQ_SRC/samples/paper-rocket.json

# The reports of two runs are equal but for the input's name, size and hash.
same_report() { # A.json B.json description
	python3 - "$1" "$2" <<'PY' >"$T/why" 2>&1
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
for r in (a, b):
    for k in ("name", "size_bytes", "sha256", "sha256_error"):
        r.get("input", {}).pop(k, None)
    r.get("inputs", {}).pop("log", None)
    r.pop("timing", None)
if a != b:
    for k in sorted(set(a) | set(b)):
        if a.get(k) != b.get(k):
            print("differs:", k)
    sys.exit(1)
PY
	s=$?
	ok $s "$3"
	[ $s -eq 0 ] || sed 's/^/# /' "$T/why"
}

"$IMUFREQ" analyze "$PF" -o "$T/plain.json" >"$T/plain.out" 2>&1
ok $? "analyze the plain sample"

# Compressed copies, made here with python3's gzip and lzma modules and the zstd tool.
python3 - "$PF" "$T" <<'PY'
import gzip, lzma, sys
data = open(sys.argv[1], "rb").read()
open(sys.argv[2] + "/pf.csv.gz", "wb").write(gzip.compress(data))
open(sys.argv[2] + "/pf.xz", "wb").write(lzma.compress(data))
# Named .csv: the magic bytes decide, not the name.
open(sys.argv[2] + "/pf-gzip.csv", "wb").write(gzip.compress(data))
# Two gzip members one after the other, as `cat a.gz b.gz` makes.
half = data.index(b"\n", len(data) // 2) + 1
open(sys.argv[2] + "/pf-members.gz", "wb").write(gzip.compress(data[:half]) +
                                                 gzip.compress(data[half:]))
PY
kinds="pf.csv.gz pf.xz pf-gzip.csv pf-members.gz"
if command -v zstd >/dev/null 2>&1; then
	zstd -q "$PF" -o "$T/pf.zst" && kinds="$kinds pf.zst"
else
	ok 0 "# SKIP zstd not installed: no zstd copy"
fi
for k in $kinds; do
	"$IMUFREQ" analyze "$T/$k" -o "$T/$k.json" >"$T/$k.out" 2>&1
	ok $? "analyze $k"
	same_report "$T/plain.json" "$T/$k.json" "  ... the same report as the plain file"
done
"$IMUFREQ" inspect --json "$T/pf.xz" >"$T/insp.json" 2>&1
json "$T/insp.json" "inspect names the compression and reads every row" \
	'r["meta"]["compression"] == "xz" and r["rows"] == 8515'
"$IMUFREQ" inspect - <"$T/pf.csv.gz" >"$T/out" 2>&1
grep -q '^rows: *8515' "$T/out"; ok $? "a gzip log on standard input"
"$IMUFREQ" convert "$T/pf.csv.gz" "$T/conv.csv" >/dev/null 2>&1 &&
	"$IMUFREQ" convert "$PF" "$T/conv-plain.csv" >/dev/null 2>&1 &&
	cmp -s "$T/conv.csv" "$T/conv-plain.csv"
ok $? "convert of the gzip log writes the plain log's CSV"
"$IMUFREQ" convert "$PF" "$T/pf.imfb" >/dev/null 2>&1
python3 -c "import gzip,sys; d=open(sys.argv[1],'rb').read(); open(sys.argv[1]+'.gz','wb').write(gzip.compress(d))" "$T/pf.imfb"
"$IMUFREQ" inspect --json "$T/pf.imfb.gz" >"$T/imfb.json" 2>&1
json "$T/imfb.json" "a gzip imfb file is read as imfb" 'r["format"] == "imfb" and r["rows"] == 8515'
"$IMUFREQ" compare "$T/pf.csv.gz" --rocket "$PR" -o "$T/cmp-gz.json" >/dev/null 2>&1
ok $? "compare reads a gzip log"
"$IMUFREQ" compare "$PF" --rocket "$PR" -o "$T/cmp.json" >/dev/null 2>&1
same_report "$T/cmp.json" "$T/cmp-gz.json" "  ... the same report as the plain file"

# A binary log read through a layout (tests/data/tiny.layout.json), xz-compressed.
python3 - "$T/tiny.bin" <<'PY'
import lzma, struct, sys
with open(sys.argv[1], "wb") as f:
    f.write(b"TINY")
    for i in range(300):
        f.write(struct.pack("<Hhfii", (65500 + 7 * i) & 0xFFFF, i - 150, 1.5 - i / 100,
                            404000 + i, -250 + i))
open(sys.argv[1] + ".xz", "wb").write(lzma.compress(open(sys.argv[1], "rb").read()))
PY
L=$IMUFREQ_SRC/tests/data/tiny.layout.json
"$IMUFREQ" convert --layout "$L" "$T/tiny.bin" "$T/tiny.csv" >/dev/null 2>&1 &&
	"$IMUFREQ" convert --layout "$L" "$T/tiny.bin.xz" "$T/tiny-xz.csv" >/dev/null 2>&1 &&
	cmp -s "$T/tiny.csv" "$T/tiny-xz.csv"
ok $? "an xz binary log through --layout converts as the plain one"

# Cut short, and a decompression bomb: gzip members of 64 MiB of rows each, 1088 MiB in all.
head -c 100000 "$T/pf.csv.gz" >"$T/cut.gz"
"$IMUFREQ" inspect "$T/cut.gz" >/dev/null 2>"$T/err"
expect_status 1 $? "a cut gzip log: exit 1"
grep -q 'the gzip data end early (the file is cut short)' "$T/err"; ok $? "  ... says it is cut"
python3 - "$T/bomb.csv.gz" <<'PY'
import gzip, sys
rows = b"time_s,ax_mps2,ay_mps2,az_mps2\n" + b"0.001,9.81,0.01,0.02\n" * (64 * 2**20 // 21)
member = gzip.compress(rows, 6)
open(sys.argv[1], "wb").write(member * 17)
PY
"$IMUFREQ" inspect "$T/bomb.csv.gz" >/dev/null 2>"$T/err"
expect_status 1 $? "a decompression bomb: exit 1"
grep -q 'decompress to more than 1024 MiB (a decompression bomb?)' "$T/err"
ok $? "  ... refused as a bomb ($(cut -c1-100 "$T/err"))"
rm -f "$T/bomb.csv.gz"

# Decimal commas with ';' between fields: the sample rewritten that way reads the same.
python3 - "$PF" "$T/comma.csv" <<'PY'
import sys
out = []
for line in open(sys.argv[1]):
    line = line.rstrip("\n")
    if line.startswith("#") or not line[:1].isdigit() and line[:1] != "-":
        out.append(line.replace(",", ";"))
    else:
        out.append(";".join(f.replace(".", ",") for f in line.split(",")))
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
grep -q '^-3;9,73' "$T/comma.csv"; ok $? "the decimal-comma copy has decimal commas"
"$IMUFREQ" analyze "$T/comma.csv" -o "$T/comma.json" >/dev/null 2>&1
ok $? "analyze a decimal-comma log"
same_report "$T/plain.json" "$T/comma.json" "  ... the same report as the plain file"
printf 'time (s);ax;ay;az\n0;0,5;9,5;"1,25"\n0,01;0,625;9,75;-1,5\n' >"$T/dc.csv"
"$IMUFREQ" convert "$T/dc.csv" "$T/dc-out.csv" >/dev/null 2>&1
python3 - "$T/dc-out.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
want = [[0, 0.5, 9.5, 1.25], [0.01, 0.625, 9.75, -1.5]]
got = [[float(x) for x in r[:4]] for r in rows[1:]]
sys.exit(0 if got == want else 1)
PY
ok $? "decimal commas, quoted too, give the numbers written"
for bad in '0;1.234,5;2;3' '0;1,5;2.5;3' '0;1,234,567;2;3'; do
	printf 't;ax;ay;az\n%s\n' "$bad" >"$T/amb.csv"
	"$IMUFREQ" inspect "$T/amb.csv" >/dev/null 2>"$T/err"
	expect_status 1 $? "ambiguous decimal mark ($bad): exit 1"
	grep -q 'amb.csv:2: .*cannot tell the decimal mark' "$T/err"; ok $? "  ... not guessed"
done
printf 't;ax;ay;az\n0;1,5;2;3\n1;1.5;2;3\n' >"$T/mixed.csv"
"$IMUFREQ" inspect "$T/mixed.csv" >/dev/null 2>"$T/err"
grep -q 'mixed.csv:3: "1.5": a decimal point where the rows above have decimal commas' "$T/err"
ok $? "a decimal point after rows of decimal commas is refused"
printf 't;ax;ay;az\n0;1.5;2;3\n' >"$T/semi.csv"
"$IMUFREQ" inspect --json "$T/semi.csv" >"$T/semi.json" 2>&1
json "$T/semi.json" "';' with decimal points is read as before" '"decimal_mark" not in r["meta"]'

# Files that are not logs are named, for every command that reads a log.
python3 - "$T" <<'PY'
import json, os, random, struct, sys, zipfile, zlib
d = sys.argv[1]
def chunk(t, b):
    return struct.pack(">I", len(b)) + t + b + struct.pack(">I", zlib.crc32(t + b))
open(d + "/plot.png", "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 0, 0, 0, 0)) + chunk(b"IDAT", zlib.compress(b"\0\0")) + chunk(b"IEND", b""))
open(d + "/photo.jpg", "wb").write(b"\xff\xd8\xff\xe0\x00\x10JFIF\x00" + bytes(100))
open(d + "/doc.pdf", "wb").write(b"%PDF-1.4\n%\xe2\xe3\xcf\xd3\n1 0 obj\n<<>>\nendobj\n")
json.dump({"name": "x", "stages": []}, open(d + "/rocket.json", "w"))
with zipfile.ZipFile(d + "/design.ork", "w") as z:
    z.writestr("rocket.ork", '<?xml version="1.0"?><openrocket/>')
with zipfile.ZipFile(d + "/logs.zip", "w") as z:
    z.writestr("flight.csv", "time,ax\n0,1\n")
open(d + "/design.xml", "w").write('<?xml version="1.0"?>\n<openrocket/>\n')
random.seed(15)
open(d + "/random.bin", "wb").write(bytes(random.randrange(256) for _ in range(8192)))
open(d + "/page.csv", "w").write("<!DOCTYPE html>\n<html><body>flight.csv</body></html>\n")
open(d + "/utf16.csv", "wb").write("time,ax\n0,1\n".encode("utf-16"))
PY
check_named() { # file pattern description
	for c in inspect analyze convert compare; do
		case $c in
		convert) "$IMUFREQ" convert "$T/$1" "$T/conv-out.csv" >/dev/null 2>"$T/err" ;;
		compare) "$IMUFREQ" compare "$T/$1" --rocket "$PR" -o "$T/cmp-out.json" >/dev/null 2>"$T/err" ;;
		*) "$IMUFREQ" $c "$T/$1" >/dev/null 2>"$T/err" ;;
		esac
		st=$?
		grep -q "$2" "$T/err" && [ $st -eq 1 ]
		ok $? "$c $1: $3 ($(cut -c1-80 "$T/err"))"
	done
}
check_named plot.png "plot.png: a PNG image, not a log" "named a PNG image"
check_named photo.jpg "a JPEG image, not a log" "named a JPEG image"
check_named doc.pdf "a PDF document, not a log" "named a PDF document"
check_named rocket.json "rocket.json: JSON, not a log: a rocket description goes to --rocket" \
	"named JSON"
check_named design.ork "an OpenRocket design (.ork, a zip archive), not a log" "named an .ork"
check_named logs.zip "a zip archive, not a log: unzip it" "named a zip archive"
check_named design.xml "XML, not a log" "named XML"
check_named random.bin "binary data, not a CSV log: give its layout with --layout" \
	"random bytes named binary"
check_named page.csv "page.csv: an HTML page, not a log" "named an HTML page"
check_named utf16.csv "text encoded in UTF-16" "named UTF-16 text"
gzip -c "$T/plot.png" >"$T/plot.png.gz" 2>/dev/null ||
	python3 -c "import gzip,sys; open(sys.argv[2],'wb').write(gzip.compress(open(sys.argv[1],'rb').read()))" "$T/plot.png" "$T/plot.png.gz"
"$IMUFREQ" inspect "$T/plot.png.gz" >/dev/null 2>"$T/err"
grep -q 'gzip data holding a PNG image, not a log' "$T/err"; ok $? "a gzip PNG is named"
done_testing
