#!/bin/sh
# Speed of `imufreq analyze` end to end on a one-hour 1 kHz CSV log (issue 5: < 3 s on
# one core, peak RSS < 800 MB): prints CPU time (median and spread of REPEAT runs), peak
# RSS and the stage times (--timing), for the default signal and for --signal gy.
# usage: [REPEAT=N] bench/analyze.sh [IMUFREQ] [LOG]   (the log is generated once if absent)
set -eu
exe=${1:-build/src/imufreq}
log=${2:-${TMPDIR:-/tmp}/imufreq-bench-1h-1khz.csv}
if [ ! -s "$log" ]; then
	echo "generating $log (3.6 M rows)..." >&2
	python3 - "$log" <<'PY'
import math, random, sys
random.seed(2385)
g = 9.80665
with open(sys.argv[1], "w") as f:
    f.write("time_s,ax_mps2,ay_mps2,az_mps2,gx_dps,gy_dps,gz_dps,pressure_pa\n")
    w = 2 * math.pi * 2.385
    out = []
    for i in range(3600 * 1000):
        t = i / 1000.0
        tau = t - 10.0
        if tau < 0:
            ax, amp = g, 0.0
        elif tau < 3:
            ax, amp = 60.0, 0.05
        else:
            ax, amp = -3.0, 0.05 * math.exp(-0.01 * (tau - 3))
        gy = amp * math.sin(w * tau) * 57.29577951308232 if tau > 0 else 0.0
        gz = amp * math.cos(w * tau) * 57.29577951308232 if tau > 0 else 0.0
        out.append("%.3f,%.6f,%.6f,%.6f,%.5f,%.5f,%.5f,%.1f\n" % (
            t, ax + random.gauss(0, 0.05), random.gauss(0, 0.05), random.gauss(0, 0.05),
            random.gauss(0, 0.1), gy + random.gauss(0, 0.1), gz + random.gauss(0, 0.1),
            101325.0 + random.gauss(0, 2)))
        if len(out) == 100000:
            f.writelines(out)
            out = []
    f.writelines(out)
PY
fi
ls -l "$log" | awk '{printf "log: %s, %.0f MB\n", $9, $5 / 1e6}'
# One core; the analysed span is the whole hour (--end) so the STFT (1 s windows, 90 %
# overlap) runs over all of it. Both the default signal (the complex rate q + i r in the
# non-rolling frame, two-sided, both modes tracked: what a user gets) and one gyro axis
# (--signal gy, a real signal like the pandas + scipy script the target is set against),
# each run REPEAT times (default 3): this machine is shared, so the spread is printed with
# the median, and the stage times are the median run's. CPU time is user + system of the
# process (page faults are system time), peak RSS its maximum resident set.
repeat=${REPEAT:-3}
cmd="$exe analyze $log --end 1e9 --window 1 --hop 0.1 --no-baro -q -o /dev/null --timing"
python3 - "$cmd" "$repeat" <<'PY'
import os, subprocess, sys, time
base, repeat = sys.argv[1].split(), int(sys.argv[2])
def one(extra):
    """One run: exit status, CPU (user + sys), system, wall (s), peak RSS (MB), stderr."""
    t0 = time.monotonic()
    p = subprocess.Popen(["taskset", "-c", "0"] + base + extra, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    err = p.stderr.read()
    _, status, ru = os.wait4(p.pid, 0)   # this child's own rusage
    p.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - t0
    return (p.returncode, ru.ru_utime + ru.ru_stime, ru.ru_stime, wall, ru.ru_maxrss / 1024,
            err)
for label, extra in (("default signal (complex rate, two-sided)", []),
                     ("--signal gy (one gyro axis, one-sided)", ["--signal", "gy"])):
    runs = sorted((one(extra) for _ in range(repeat)), key=lambda r: r[1])
    med = runs[len(runs) // 2]
    print("%s: exit %s; CPU (user+sys) median %.2f s, min %.2f, max %.2f over %d runs "
          "(system %.2f s and wall %.2f s in the median run); peak RSS %.0f to %.0f MB" % (
          label, ",".join(str(r[0]) for r in runs), med[1], runs[0][1], runs[-1][1], repeat,
          med[2], med[3], min(r[4] for r in runs), max(r[4] for r in runs)))
    for line in med[5].splitlines():
        if line.startswith("timing:"):
            print("  " + line)
    sys.stdout.flush()
PY
