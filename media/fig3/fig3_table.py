#!/usr/bin/env python3
"""The Markdown tables of docs/fig3_timing.md from the sweeps' CSVs in this folder.

For every point: the flow reversal at x = L/2, the time the height maximum leaves the centre
(the bump's break-up), the centre band's peak h and its time, their distances from the
paper's statements (reversal and break-up at t = 0.5; the centre near the column's peak,
0.985 at 0.82), and whether all three hold within the tolerances below.
Usage: python3 media/fig3/fig3_table.py [DIR]"""
import csv
import math
import os
import sys

HERE = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
T_PAPER = 0.5              # reversal and break-up (paper, Fig. 3d)
H_COL, T_COL = 0.98505, 0.8192  # the column's peak (presets/strong_acid_1d)
H0 = 0.9057
TOL_T = 0.1                # |t - 0.5| for "at t = 0.5" (the panels are 0.2 apart)
TOL_H = 0.1 * (H_COL - H0)  # "deviates only slightly": within 10 % of the column's swelling
TOL_TPK = 0.1 * T_COL      # ... and of its time

SWEEPS = [  # file, axis column(s), label
    ("fig3_dip", ["acid.dip_depth"], "h2 (h1 = 1.04158)"),
    ("fig3_dip_amount", ["acid.z0", "acid.dip_depth"], "h1, h2"),
    ("fig3_width", ["acid.dip_width"], "lambda"),
    ("fig3_gamma", ["acid.Gamma"], "Gamma(2D)"),
    ("fig3_poisson", ["model.poisson"], "Poisson ratio"),
    ("fig3_choices", ["model.interface_pressure", "acid.zeta_length"], "interface p', zeta length"),
    ("fig3_dip_zeta", ["acid.zeta_length", "acid.dip_depth"], "zeta length, h2"),
]


def num(s):
    return float(s) if s not in ("", None) else math.nan


def fmt(v, d=3):
    return "–" if math.isnan(v) else f"{v:.{d}f}"


def verdict(r):
    rev, brk = num(r["t_flow_reversal"]), num(r["t_max_leaves_centre"])
    h, t = num(r["h_peak"]), num(r["t_peak"])
    ok = [abs(rev - T_PAPER) <= TOL_T, abs(brk - T_PAPER) <= TOL_T,
          abs(h - H_COL) <= TOL_H and abs(t - T_COL) <= TOL_TPK]
    return ok, max(abs(rev - T_PAPER) / T_PAPER if not math.isnan(rev) else math.inf,
                   abs(brk - T_PAPER) / T_PAPER if not math.isnan(brk) else math.inf,
                   abs(h - H_COL) / (H_COL - H0), abs(t - T_COL) / T_COL)


def main():
    best = []
    for name, axes, label in SWEEPS:
        path = os.path.join(HERE, name + ".csv")
        if not os.path.exists(path):
            continue
        rows = list(csv.DictReader(open(path)))
        print(f"\n**{name}** ({label})\n")
        print("| " + " | ".join(axes) + " | reversal | break-up | centre peak h | its t | "
              "Δh, Δt vs column | holds (rev, break-up, centre) |")
        print("|" + "---|" * (len(axes) + 6))
        for r in rows:
            if r["status"] != "ok":
                print("| " + " | ".join(r[a] for a in axes) + " | failed: " + r["reason"] + " |")
                continue
            ok, dist = verdict(r)
            h, t = num(r["h_peak"]), num(r["t_peak"])
            print("| " + " | ".join(r[a] for a in axes) +
                  f" | {fmt(num(r['t_flow_reversal']))} | {fmt(num(r['t_max_leaves_centre']))}"
                  f" | {fmt(h, 4)} | {fmt(t)} | {h - H_COL:+.4f}, {t - T_COL:+.3f} | "
                  + ", ".join("yes" if o else "no" for o in ok) + " |")
            best.append((dist, name, ", ".join(f"{a} = {r[a]}" for a in axes), ok))
    best.sort()
    print("\nClosest (largest relative miss of the four numbers: reversal and break-up against "
          "0.5, centre peak h against the column's swelling, its time against 0.82):\n")
    for dist, name, point, ok in best[:5]:
        print(f"- {name}: {point}: largest miss {dist:.0%}; holds {ok}")
    print("\nAll three within tolerance:", [b[1:3] for b in best if all(b[3])] or "none")


main()
