"""The gelview Python module (python/gelview) on short runs of strong_acid_1d: run() with
--until, --set, --csv, --summary and --profiles, the units from the provenance record and
the summary, not_reached, read_profiles' time selection, a failing run, and a CSV with the
control panel's '#' lines. Exits 77 (skipped) without pandas.
Usage: python3 python_check.py GELVIEW PRESET_DIR (PYTHONPATH: the source tree's python/)"""
import math
import os
import sys
import tempfile

try:
    import pandas  # noqa: F401
except ImportError:
    print("pandas not found (apt-get install python3-pandas): skipped")
    sys.exit(77)
import gelview

GELVIEW, PRESETS = sys.argv[1], sys.argv[2]
failures = checks = 0


def check(what, ok, seen=""):
    global failures, checks
    checks += 1
    if not ok:
        failures += 1
        print("FAIL: %s%s" % (what, (": " + str(seen)) if seen != "" else ""))


work = tempfile.mkdtemp()
csv = os.path.join(work, "run.csv")
prof = os.path.join(work, "prof.csv")
df = gelview.run(os.path.join(PRESETS, "strong_acid_1d"), until=0.5, set={"run.output_dt": 0.05},
                 csv=csv, summary=True, profiles=prof, gelview=GELVIEW)

# the run: --until and --set applied, the CSV and its record kept where asked
check("11 rows at output_dt 0.05 up to 0.5", len(df) == 11, len(df))
check("t = 0, 0.05, ..., 0.5", all(abs(t - 0.05 * i) < 1e-9 for i, t in enumerate(df["t"])), list(df["t"]))
check("the acid swells the gel by t = 0.5", df["h"].iloc[-1] > df["h"].iloc[0] + 0.01, list(df["h"]))
check("csv kept", os.path.exists(csv) and os.path.exists(csv + ".meta.json"))
u = df.attrs["units"]
check("units: t tau, h H, p_avg pbar, bound_cu volume fraction x H",
      (u.get("t"), u.get("h"), u.get("p_avg"), u.get("bound_cu")) == ("tau", "H", "pbar", "volume fraction x H"), u)
check("a unit for every column", set(u) == set(df.columns), set(df.columns) - set(u))
check("meaning of h", df.attrs["meaning"].get("h") == "gel height", df.attrs["meaning"].get("h"))
again = gelview.read_csv(csv)
check("read_csv: the same table", again.equals(df) and again.attrs["units"] == u)
meta = gelview.read_meta(csv)
check("read_meta: the command line", "--until" in meta["command"] and "0.5" in meta["command"] and
      "run.output_dt=0.05" in meta["command"], meta["command"])
check("read_meta from the .meta.json path too", gelview.read_meta(csv + ".meta.json") == meta)

# the summary: numbers with units, what a 0.5 tau run cannot have reached
s = df.attrs["summary"]
check("summary: h_peak in H", s.unit("h_peak") == "H", s.unit("h_peak"))
check("summary: h_peak >= every sampled h", s["h_peak"] >= df["h"].max() - 1e-12, (s["h_peak"], df["h"].max()))
check("summary: an indexed path's unit", s.unit("acid_steps[0].t_peak") == "tau", s.unit("acid_steps[0].t_peak"))
nr = s.not_reached
check("not_reached: the 99 % release, with the reason",
      "not reached" in nr.get("bound_cu.release[2].t", ""), nr)
table = s.table()
row = table[table["path"] == "bound_cu.release[2].t"]
check("table: the unreached release as NaN with unit and reason", len(row) == 1 and
      math.isnan(row["value"].iloc[0]) and row["unit"].iloc[0] == "tau" and
      row["not_reached"].iloc[0] == nr["bound_cu.release[2].t"], row)
check("table: h_peak", float(table.loc[table["path"] == "h_peak", "value"].iloc[0]) == s["h_peak"])
check("table: every reached number has a unit", table[table["not_reached"].isna()]["unit"].notna().all(),
      list(table[table["unit"].isna()]["path"]))

# the profiles: units, two times picked, the gel-only fields empty in the supernatant
p = gelview.read_profiles(prof, t=[0.26, 0.5])
check("read_profiles: the nearest times 0.25 and 0.5", sorted(p["t"].unique()) == [0.25, 0.5], sorted(p["t"].unique()))
check("read_profiles: units z H, b volume fraction, p pbar",
      (p.attrs["units"].get("z"), p.attrs["units"].get("b"), p.attrs["units"].get("p")) == ("H", "volume fraction", "pbar"),
      p.attrs["units"])
last = p[p["t"] == 0.5]  # z: the reference coordinate, the gel 0 < z < 1
check("read_profiles: b in the gel, NaN above it, c in both", last[last["z"] < 1]["b"].notna().all() and
      last[last["z"] > 1]["b"].isna().all() and (last["z"] > 1).any() and last["c"].notna().all())

# a run that fails: the error, its status and gelview's message
try:
    gelview.run(os.path.join(PRESETS, "strong_acid_1d"), until=0.1, set={"no.such_key": 1}, gelview=GELVIEW)
    check("unknown key: GelviewError", False, "no exception")
except gelview.GelviewError as e:
    check("unknown key: exit status 2 and the key named", e.returncode == 2 and "no.such_key" in str(e), e)

# without csv=: read from a temporary directory, removed afterwards
df2 = gelview.run(os.path.join(PRESETS, "strong_acid_1d"), until=0.1, gelview=GELVIEW)
check("no csv=: rows, temporary CSV removed", len(df2) > 1 and not os.path.exists(df2.attrs["path"]), df2.attrs["path"])

# the control panel's CSV marks restarts with '#' lines
with open(csv) as f:
    lines = f.readlines()
panel = os.path.join(work, "panel.csv")
with open(panel, "w") as f:
    f.writelines(lines[:4] + ["# restart at t = 0.15: model.nu = 100\n"] + lines[4:])
pd_ = gelview.read_csv(panel, meta=meta)
check("'#' lines skipped", len(pd_) == len(df) and not pd_.isna().any().any(), len(pd_))

print("%d of %d checks failed" % (failures, checks))
sys.exit(1 if failures else 0)
