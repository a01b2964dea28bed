#!/bin/sh
# freeze-reports.sh IMUFREQ OUTDIR: run every command of imufreq on every sample, every
# test rocket and every flight of ../shared/flights (when present), and keep what each run
# wrote (reports, CSVs, logs, stdout, stderr, exit status) in OUTDIR, one file per output.
#
# A restructuring that must not change behaviour is checked by running this before and
# after and comparing the two folders:
#   scripts/freeze-reports.sh build-before/src/imufreq /tmp/before
#   scripts/freeze-reports.sh build/src/imufreq /tmp/after
#   diff -r /tmp/before /tmp/after && echo "reports bit-identical"
# Plots are kept as SVG (text, deterministic); PNG rasterisation is cairo's, not ours.
set -u
[ $# -eq 2 ] || { echo "usage: $0 IMUFREQ OUTDIR" >&2; exit 2; }
IMF=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
OUT=$2
SRC=$(cd "$(dirname "$0")/.." && pwd)
SHARED=$(cd "${IMUFREQ_SHARED:-$SRC/../shared}" 2>/dev/null && pwd || echo /nonexistent)
S=$SRC/samples
D=$SRC/tests/data
F=$SHARED/flights
rm -rf "$OUT"
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
# Inputs are named by their path relative to the source tree (so that the reports'
# "input.name" is the same for any checkout), and runs are made from the source tree.
cd "$SRC"
rel() { # path under SRC or SHARED -> a stable relative name
	case $1 in
	"$SRC"/*) echo "${1#"$SRC"/}" ;;
	*) echo "$1" ;;
	esac
}
n=0
# run NAME ARGS...: the command's stdout, stderr and status in OUT/NAME.{out,err,rc};
# the strings @OUT@ in ARGS become OUT/NAME. (outputs are OUT/NAME.<suffix>).
run() {
	name=$1
	shift
	set -- $(printf '%s\n' "$@" | sed "s|@OUT@|$OUT/$name|g")
	"$IMF" "$@" >"$OUT/$name.out" 2>"$OUT/$name.err"
	echo $? >"$OUT/$name.rc"
	n=$((n + 1))
}
# Files written to a temporary folder by the simulator are needed by later runs.
TMP=$OUT/tmp
mkdir -p "$TMP"

# --- samples
pf=samples/paper-flight.csv
ps=samples/paper-flight-spin.csv
pr=samples/paper-rocket.json
run analyze-paper analyze $pf -o @OUT@.json --csv @OUT@.track.csv --angles @OUT@.angles.csv --plot @OUT@.svg
run analyze-paper-gz analyze $pf --signal gz -o @OUT@.json
run analyze-paper-complex analyze $pf --signal complex -o @OUT@.json
run analyze-spin analyze $ps -o @OUT@.json --csv @OUT@.track.csv --plot @OUT@.svg
run analyze-spin-rocket analyze $ps --rocket $pr -o @OUT@.json
run compare-paper compare $pf --rocket $pr --trajectory samples/paper-flight-truth.csv -o @OUT@.json --csv @OUT@.csv --plot @OUT@.svg
run compare-paper-sim compare $pf --rocket $pr -o @OUT@.json
run compare-spin compare $ps --rocket $pr --trajectory samples/paper-flight-spin-truth.csv -o @OUT@.json --plot @OUT@.svg
run theory-paper theory $pr -o @OUT@.json --save-trajectory @OUT@.traj.csv
run theory-paper-csv theory $pr -o @OUT@.csv
run theory-paper-roll theory $pr --roll-rate 2 -o @OUT@.json
run theory-paper-truth theory $pr -t samples/paper-flight-truth.csv -o @OUT@.csv
run aero-paper aero $pr -o @OUT@.csv
run aero-paper-json aero $pr -o @OUT@.json --plot @OUT@.svg
run aero-paper-cg aero $pr --mach 0.05:4:0.05 --cg 1.25 -o @OUT@.csv
run simulate-paper simulate $pr --rate 200 --seed 3 -o @OUT@.csv --truth @OUT@.truth.csv
run simulate-spin simulate $pr --rate 200 --sensor samples/spin-imu.json --seed 4 -o @OUT@.csv
run simulate-mems simulate $pr --rate 500 --sensor mems-16g --seed 1 --imu-position 0.36 -o @OUT@.csv
run simulate-imfb simulate $pr --rate 100 --seed 5 -o @OUT@.imfb
run inspect-paper inspect $pf
run inspect-paper-json inspect --json $pf
run inspect-spin-json inspect --json $ps
run convert-paper-imfb convert $pf @OUT@.imfb
run convert-paper-back convert "$OUT/convert-paper-imfb.imfb" @OUT@.csv
run analyze-paper-imfb analyze "$OUT/convert-paper-imfb.imfb" -o @OUT@.json
for f in $D/*.csv $D/*.tsv; do
	b=$(basename "$f" | tr . _)
	run "inspect-data-$b" inspect --json "$(rel "$f")"
	run "convert-data-$b" convert "$(rel "$f")" @OUT@.csv
done
for r in $D/*-rocket.json; do
	b=$(basename "$r" .json)
	run "aero-$b" aero "$(rel "$r")" -o @OUT@.csv
	run "theory-$b" theory "$(rel "$r")" -o @OUT@.json
done

# --- flights (skipped without ../shared)
if [ -d "$F" ]; then
	h=$F/hedy_tust_2025/imu.csv
	i=$F/issuiuc_intrepid3_irec2023/irec_2023_easymega.csv
	j=$F/ncsu_jackpot4_nsl2026/jackpot_launch_4.csv
	p=$F/prometheus_wert_2022/2022-06-24-serial-6583-flight-0003-TeleMega.csv
	o=$F/psas_l12_2015/Launch-12_openrocket_sim.csv
	l=$F/psas_l12_2015/telemetry.log
	nd=$F/ndrt_2020/ndrt_2020_flight_data.csv
	run inspect-hedy inspect --json $h
	run inspect-hedy-axes inspect --json --axes x=-y,y=+x,z=+z $h
	run inspect-intrepid inspect --json $i
	run inspect-intrepid-text inspect $i
	run inspect-jackpot inspect --json --mount z=135 $j
	run inspect-prometheus inspect --json $p
	run inspect-or inspect --json $o
	run inspect-ndrt inspect --json $nd
	run inspect-psas inspect --json --layout samples/psas-l12.layout.json $l
	run analyze-hedy analyze $h --axes x=-y,y=+x,z=+z -o @OUT@.json --csv @OUT@.csv
	run analyze-hedy-plain analyze $h -o @OUT@.json
	run analyze-intrepid analyze $i -o @OUT@.json --csv @OUT@.csv --plot @OUT@.svg
	run analyze-intrepid-xi analyze $i --signal complex -o @OUT@.json
	run analyze-jackpot analyze $j --mount z=135 -o @OUT@.json --angles @OUT@.angles.csv
	run analyze-prometheus analyze $p -o @OUT@.json
	run analyze-ndrt analyze $nd -o @OUT@.json
	run analyze-or analyze $o -o @OUT@.json
	run analyze-psas analyze --layout samples/psas-l12.layout.json $l --gap-factor 80 -o @OUT@.json
	run convert-psas convert --layout samples/psas-l12.layout.json $l "$TMP/l12.imfb"
	run compare-psas compare "$TMP/l12.imfb" --gap-factor 80 --rocket tests/data/psas-l12-rocket.json -o @OUT@.json --csv @OUT@.csv
	run compare-jackpot compare $j --mount z=135 --rocket tests/data/jackpot4-rocket.json -o @OUT@.json --plot @OUT@.svg
	run theory-psas-or theory tests/data/psas-l12-rocket.json -t $o -o @OUT@.csv
fi
rm -f "$TMP/l12.imfb"
rmdir "$TMP" 2>/dev/null
# The outputs name OUT in messages; make them independent of where OUT is.
grep -rl "$OUT" "$OUT" 2>/dev/null | while read -r f; do
	sed -i "s|$OUT|@OUT@|g" "$f"
done
# Timings printed by a run are not behaviour.
sed -i -E 's/[0-9.]+ m?s CPU \([0-9.]+ m?s wall\)/@TIME@/g' "$OUT"/*.out "$OUT"/*.err
echo "$n runs, outputs in $OUT"
