#!/usr/bin/env python3
"""The finite-strain column against the linear one (docs/finite_strain.md): runs each 1D scene
with model.mechanics = linear and = finite (the same parameters otherwise), on the preset's
grid and on a converged one (4x the cells, rtol 1e-7), and prints the derived quantities as a
Markdown table, with the linear model's error against the finite one.

usage: finite_table.py GELVIEW PRESETS_DIR [--csv DIR]   (--csv: also write h(t) per run)
"""
import json
import os
import subprocess
import sys
import tempfile
import time

SCENES = [
    ("strong_acid_1d", "1 M, the paper's gamma, chi", []),
    ("weak_acid_1d", "0.01 M then 0.05 M", []),
    ("strong_acid_finite_1d", "1 M, gamma, chi read through the finite law", []),
    ("strong_burst_finite_1d", "1 M, nu = 1300 (stronger burst)", []),
]
CONVERGED = ["grid.gel_cells=128", "grid.sup_cells=304", "grid.sup_first=0.05",
             "solver.rtol=1e-7", "solver.atol=1e-11"]


def run(gelview, preset, mech, extra, csv=None):
    with tempfile.TemporaryDirectory() as d:
        summary = os.path.join(d, "s.json")
        cmd = [gelview, "--headless", preset, "--quiet", "--summary", summary,
               "--set", "model.mechanics=" + mech]
        for kv in extra:
            cmd += ["--set", kv]
        if csv:
            cmd += ["--csv", csv]
        env = dict(os.environ, OMP_NUM_THREADS="1")
        t0 = time.process_time()
        subprocess.run(cmd, check=True, env=env)
        with open(summary) as f:
            return json.load(f)


def quantities(d):
    q = {"h(0)": d["h0"], "peak h": d["h_peak"], "t_peak": d["t_peak"],
         "peak strain": d["strain"]["peak"]}
    for f in d.get("decay_fits") or []:
        q[f["name"]] = f["tau"]
    q["dw"] = d["hysteresis"]["dw"]
    for i, s in enumerate(d.get("acid_steps") or []):
        q["swelling %d" % (i + 1)] = s["swelling"]
    return q


def main():
    gelview, presets = sys.argv[1], sys.argv[2]
    csv_dir = sys.argv[4] if len(sys.argv) > 4 and sys.argv[3] == "--csv" else None
    for name, what, extra in SCENES:
        preset = os.path.join(presets, name)
        res = {}
        for mech in ("linear", "finite"):
            csv = os.path.join(csv_dir, "%s_%s.csv" % (name, mech)) if csv_dir else None
            res[mech] = quantities(run(gelview, preset, mech, extra, csv))
            res[mech + "_conv"] = quantities(run(gelview, preset, mech, extra + CONVERGED))
        print("\n### %s (%s)\n" % (name, what))
        print("| quantity | linear | finite | linear - finite | relative | finite: preset grid - converged |")
        print("|---|---|---|---|---|---|")
        for k in res["finite"]:
            lin, fin = res["linear"][k], res["finite"][k]
            rel = (lin - fin) / abs(fin) if fin else float("nan")
            conv = fin - res["finite_conv"][k]
            print("| %s | %.6g | %.6g | %.3g | %.2f %% | %.2g |" % (k, lin, fin, lin - fin,
                                                                 100 * rel, conv))


if __name__ == "__main__":
    main()
