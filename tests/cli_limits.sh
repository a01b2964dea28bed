#!/bin/sh
# Limits on what input can make imufreq allocate (issue 8), TAP: a 100 MB line without a
# newline, a million columns, JSON nested 100,000 deep, an imfb header claiming 2^40
# samples. Each must be a clear error (or, for imfb, a warning and what is really there)
# within bounded memory: every run is under `ulimit -v` 1.5 GB, so an unbounded
# allocation shows up as a failed run, not as a slow machine. Inputs are generated in $T.
. "$IMUFREQ_SRC/tests/tap.sh"
R="$IMUFREQ_SRC/samples/paper-rocket.json"
VMEM=1500000
# Sanitizer builds reserve terabytes of address space and cannot run under ulimit -v:
# there the runs are unlimited (the errors are still checked, the memory bound is not).
if ! (ulimit -v $VMEM; exec "$IMUFREQ" --version) >/dev/null 2>&1; then
	echo "# ulimit -v unusable with this build (sanitizers?): memory bound not enforced"
	VMEM=unlimited
fi

limited() { # expected-status pattern description command...
	want=$1 pat=$2 what=$3
	shift 3
	(ulimit -v $VMEM; exec "$@") >"$T/stdout" 2>"$T/stderr"
	expect_status "$want" $? "$what: exit $want"
	grep -q "$pat" "$T/stderr" "$T/stdout"; ok $? "  ... $(grep -h "$pat" "$T/stderr" "$T/stdout" | head -1 | cut -c1-100)"
}

# 100 MB without a newline, through standard input (never stored).
head -c 100000000 /dev/zero | tr '\0' 7 | (ulimit -v $VMEM; exec "$IMUFREQ" inspect -) \
	>/dev/null 2>"$T/stderr"
expect_status 1 $? "CSV log: a 100 MB line: exit 1"
grep -q 'line longer than 64 MiB' "$T/stderr"; ok $? "  ... $(head -1 "$T/stderr")"
{ printf 'time_s,alt_m,v_mps\n'; head -c 100000000 /dev/zero | tr '\0' 7; } >"$T/long.csv"
limited 1 'fields, the header has 3' "trajectory: a 100 MB line" "$IMUFREQ" theory "$R" -t "$T/long.csv"
# The same 100 MB line in a regular file (the reader sizes its buffer from the file).
head -c 100000000 /dev/zero | tr '\0' 7 >"$T/long.csv"
limited 1 'line longer than 64 MiB' "CSV log file: a 100 MB line" "$IMUFREQ" inspect "$T/long.csv"
rm -f "$T/long.csv"

# Regular files over a reader's size limit fail from their size, before being read
# (sparse files: no disk used). The message gives the size.
truncate -s 300000000 "$T/big.bin" && truncate -s 20000000 "$T/big.json" &&
	truncate -s 200000000 "$T/big-traj.csv"; ok $? "sparse files of 300 MB, 20 MB, 200 MB"
limited 1 'larger than the limit of 268435456 bytes (300000000 bytes)' \
	"foreign binary log of 300 MB" "$IMUFREQ" inspect --layout "$IMUFREQ_SRC/tests/data/tiny.layout.json" "$T/big.bin"
limited 1 'larger than the limit of 16777216 bytes (20000000 bytes)' "rocket file of 20 MB" \
	"$IMUFREQ" theory "$T/big.json"
limited 1 'larger than the limit of 134217728 bytes (200000000 bytes)' "trajectory of 200 MB" \
	"$IMUFREQ" theory "$R" -t "$T/big-traj.csv"
rm -f "$T/big.bin" "$T/big.json" "$T/big-traj.csv"

# A million columns.
python3 - "$T" <<'PY'
import sys
d = sys.argv[1]
n = 1000000
with open(d + "/cols.csv", "w") as f:
    f.write("time_s," + ",".join("c%d" % i for i in range(n)) + "\n")
    f.write("0," + ",".join("1" for i in range(n)) + "\n")
with open(d + "/tcols.csv", "w") as f:
    f.write("time_s,alt_m,v_mps" + ",x" * n + "\n0,0,0" + ",1" * n + "\n")
with open(d + "/deep.json", "w") as f:
    f.write("[" * 100000 + "]" * 100000 + "\n")
with open(d + "/deep-key.json", "w") as f:
    f.write('{"reference": ' + '{"a": ' * 100000 + "1" + "}" * 100001 + "\n")
PY
limited 1 'more than 10000 fields' "CSV log: a million columns" "$IMUFREQ" inspect "$T/cols.csv"
limited 1 'more than 512 columns' "trajectory: a million columns" "$IMUFREQ" theory "$R" -t "$T/tcols.csv"

# JSON nested 100,000 deep: cJSON stops at depth 1000.
limited 1 'nested deeper than 1000' "rocket file nested 100,000 deep" "$IMUFREQ" theory "$T/deep.json"
limited 1 'nested deeper than 1000' "rocket file, objects nested 100,000 deep" "$IMUFREQ" aero "$T/deep-key.json"
limited 1 'nested deeper than 1000' "sensor file nested 100,000 deep" \
	"$IMUFREQ" simulate "$R" --sensor "$T/deep.json" -o "$T/x.csv"
limited 1 'nested deeper than 1000' "layout file nested 100,000 deep" \
	"$IMUFREQ" inspect --layout "$T/deep.json" "$T/cols.csv"

# imfb: a header claiming 2^40 rows and 2^20 rows per block, and a first block claiming
# 2^20 rows with 100 present. The reader allocates from the bytes present, not from the
# counts: it reads what is there and says what was claimed and what was cut.
python3 "$IMUFREQ_SRC/tests/imfb_gen.py" "$T/small.imfb" 100 >/dev/null
python3 - "$T" <<'PY'
import struct, sys, zlib
d = sys.argv[1]
b = open(d + "/small.imfb", "rb").read()
blen = struct.unpack_from("<I", b, 12)[0]
body = bytearray(b[16:16 + blen])
nch = struct.unpack_from("<I", body, 0)[0]
struct.pack_into("<IIQ", body, 0, nch, 1 << 20, 1 << 40)
head = b[:16] + bytes(body)
rest = bytearray(b[16 + blen + 4:])
with open(d + "/claims.imfb", "wb") as f:
    f.write(head + struct.pack("<I", zlib.crc32(head)) + bytes(rest))
struct.pack_into("<I", rest, 8, 1 << 20)   # first block: 2^20 rows
with open(d + "/block.imfb", "wb") as f:
    f.write(head + struct.pack("<I", zlib.crc32(head)) + bytes(rest))
PY
limited 0 'header announces 1099511627776 rows, file has 100' "imfb header claiming 2^40 rows" \
	"$IMUFREQ" inspect "$T/claims.imfb"
limited 1 'file cut inside block 0' "imfb block claiming 2^20 rows, 100 present" \
	"$IMUFREQ" inspect "$T/block.imfb"

done_testing
