"""truth_angles.py: alpha and beta RMS error of an analysis against a simulation's truth
(tests only). Imported by the shell tests' Python blocks with sys.path set to tests/.

rms(angles_csv, report_json, truth_csv) -> (alpha RMS deg, beta RMS deg, samples): the
analysis's --angles columns against the truth's alpha_rad/beta_rad, interpolated linearly
at the analysis's times, from the start to the report's apogee, NaN rows left out."""
import bisect
import csv
import json
import math


def cols(path):
    """A CSV (lines starting with # skipped) as {column: [float]}; '' and nan are NaN."""
    r = csv.DictReader(l for l in open(path) if not l.startswith("#"))
    out = {k: [] for k in r.fieldnames}
    for row in r:
        for k, v in row.items():
            out[k].append(float(v) if v not in ("", "nan") else math.nan)
    return out


def rms(angles_csv, report_json, truth_csv):
    tr = cols(truth_csv)
    tt = tr["time_s"]

    def at(k, t):
        i = bisect.bisect_left(tt, t)
        if i <= 0 or i >= len(tt):
            return math.nan
        return tr[k][i - 1] + (tr[k][i] - tr[k][i - 1]) * (t - tt[i - 1]) / (tt[i] - tt[i - 1])

    a = cols(angles_csv)
    apo = json.load(open(report_json))["events"]["apogee"]["t_s"]
    ea = eb = 0.0
    n = 0
    for t, al, be in zip(a["time_s"], a["alpha_deg"], a["beta_deg"]):
        ta, tb = at("alpha_rad", t), at("beta_rad", t)
        if t > apo or math.isnan(al) or math.isnan(ta):
            continue
        ea += (al - math.degrees(ta)) ** 2
        eb += (be - math.degrees(tb)) ** 2
        n += 1
    return math.sqrt(ea / n), math.sqrt(eb / n), n
