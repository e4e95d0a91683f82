#!/usr/bin/env python3
"""The tables figures.gp draws, from a make_figures.sh run directory (the four presets' CSVs,
the columns' --profiles CSVs and --summary), written to DATA_DIR (media/paper/data/, committed,
so the figures can be redrawn without running gelview): the time series the figures use
(s1, w1: t, h, h_r = h - h(0), bound_cu, p_avg; s2, w2: t, h, bound_cu), the profiles across the
column at the figures' times (Figs. S2-S4; one block per time), the terms of Eq. 13 over
(t, z) (Fig. S5) and the fitted decay lines (the time-scale figure).
Usage: tables.py RUN_DIR PRESET_1D DATA_DIR (the preset: its gamma, chi, nu)"""
import configparser
import csv
import json
import math
import os
import sys

RUN = sys.argv[1]
OUT = sys.argv[3]
TIMES = {"s1": [0.1, 0.3, 0.5, 0.8, 1.5, 4.0], "w1": [8.5, 9.0, 10.0, 12.0, 16.0, 24.0]}


def read_profiles(scene):
    """{t: (z list, {column: list})} from the scene's --profiles CSV (gel-only fields empty
    above the gel: NaN)."""
    out = {}
    with open(os.path.join(RUN, scene + "_prof.csv")) as f:
        for row in csv.DictReader(f):
            t = float(row["t"])
            z, a = out.setdefault(t, ([], {}))
            z.append(float(row["z"]))
            for k in ("u_z", "b", "beta", "c", "a"):
                a.setdefault(k, []).append(float(row[k]) if row[k] != "" else float("nan"))
    return out


def nearest(series, t):
    return min(series, key=lambda s: abs(s - t))


def finite(x):
    return x if math.isfinite(x) else float("nan")


def profiles(scene, data):
    """One block per time of TIMES (gnuplot's index 0, 1, ...), two blank lines apart."""
    with open(os.path.join(OUT, "%s_prof.dat" % scene), "w") as f:
        for t in TIMES[scene]:
            tt = nearest(data, t)
            z, a = data[tt]
            f.write("# t = %g: z u_z b beta c a\n" % tt)
            for j, zj in enumerate(z):
                f.write("%.6g %.6g %.6g %.6g %.6g %.6g\n" % (zj, finite(a["u_z"][j]),
                        finite(a["b"][j]), finite(a["beta"][j]), a["c"][j], a["a"][j]))
            f.write("\n\n")


def series(scene, h0, full, every):
    """The time series the figures draw, the columns they use: every sample up to t = 1, then
    every EVERY-th (the weak acid's 24 tau at 0.02 tau is still 1200 samples)."""
    rows = [r for k, r in enumerate(csv.DictReader(open(os.path.join(RUN, scene + ".csv"))))
            if float(r["t"]) <= 1 or k % every == 0]
    with open(os.path.join(OUT, scene + ".csv"), "w") as f:
        f.write("t,h,h_r,bound_cu,p_avg\n" if full else "t,h,bound_cu\n")
        for r in rows:
            h = float(r["h"])
            if full:
                f.write("%s,%.9g,%.6g,%.6g,%.7g\n" % (r["t"], h, h - h0, float(r["bound_cu"]),
                                                    float(r["p_avg"])))
            else:
                f.write("%s,%.9g,%.6g\n" % (r["t"], h, float(r["bound_cu"])))


def derivative(z, v, j):
    return (v[j + 1] - v[j - 1]) / (z[j + 1] - z[j - 1])


def eq13_terms(model, data):
    """log10 |gamma db/dz + chi dbeta/dz| / |du/dt| over (t, z) in the gel, du/dt being the
    sum of Eq. 13's right-hand side (every term from the same profile)."""
    g, chi, nu = model
    out = open(os.path.join(OUT, "s1_eq13.dat"), "w")
    for t in sorted(data):
        if t > 4.0 + 1e-9 or t < 0.05 - 1e-9 or abs(t / 0.05 - round(t / 0.05)) > 1e-6:
            continue
        z, a = data[t]
        gel = [j for j in range(len(z)) if math.isfinite(a["b"][j])]
        for j in gel[1:-1]:
            uzz = (a["u_z"][j + 1] - 2 * a["u_z"][j] + a["u_z"][j - 1]) / ((z[j + 1] - z[j - 1]) / 2) ** 2
            chem = g * derivative(z, a["b"], j) + chi * derivative(z, a["beta"], j)
            dp = -nu * derivative(z, a["c"], j)
            dudt = uzz + chem + dp
            r = abs(chem) / abs(dudt) if dudt != 0 else float("nan")
            out.write("%.4g %.6g %.4g\n" % (t, z[j], math.log10(r) if r > 0 else float("nan")))
        out.write("\n")
    out.close()


def fit_lines():
    """For each fit of the strong column: tau and the least-squares line's centroid."""
    summary = json.load(open(os.path.join(RUN, "s1.json")))
    rows = list(csv.DictReader(open(os.path.join(RUN, "s1.csv"))))
    h0 = summary["h0"]
    with open(os.path.join(OUT, "s1_fits.gp"), "w") as f:
        for k, fit in enumerate(summary["decay_fits"]):
            pts = [(float(r["t"]), math.log(float(r["h"]) - h0)) for r in rows
                   if fit["t_from"] <= float(r["t"]) <= fit["t_to"] and float(r["h"]) > h0]
            tm = sum(p[0] for p in pts) / len(pts)
            ym = sum(p[1] for p in pts) / len(pts)
            f.write("tau%d = %.6g; tm%d = %.6g; ym%d = %.6g; from%d = %g; to%d = %g\n"
                    % (k + 1, fit["tau"], k + 1, tm, k + 1, ym, k + 1, fit["t_from"], k + 1,
                       fit["t_to"]))
        peak = max(rows, key=lambda r: float(r["h"]))
        f.write("tpk = %s; ypk = %.6g\n" % (peak["t"], math.log(float(peak["h"]) - h0)))
        f.write("h0s = %.10g; h0w = %.10g\n" % (h0, json.load(open(os.path.join(RUN, "w1.json")))["h0"]))


os.makedirs(OUT, exist_ok=True)
for scene, full, every in (("s1", True, 1), ("w1", True, 2), ("s2", False, 1), ("w2", False, 2)):
    series(scene, json.load(open(os.path.join(RUN, scene[0] + "1.json")))["h0"], full, every)
strong, weak = read_profiles("s1"), read_profiles("w1")
profiles("s1", strong)
profiles("w1", weak)
preset = configparser.ConfigParser(inline_comment_prefixes=(";",))
preset.read(sys.argv[2])
eq13_terms(tuple(float(preset["model"][k]) for k in ("gamma", "chi", "nu")), strong)
fit_lines()
