"""gelview's outputs in pandas, with their units, and gelview run from Python.

    import gelview
    df = gelview.run("strong_acid_1d", until=2, set={"acid.phi_i": 3e-3})
    df.attrs["units"]["h"]                      # 'H'
    prof = gelview.read_profiles("prof.csv", t=[0.5, 1.0])
    s = gelview.read_summary("run.json")
    s["h_peak"], s.unit("h_peak"), s.not_reached

The units come from the provenance record gelview writes beside every CSV (FILE.meta.json,
its "columns") and from the summary's "units" object; docs/python.md describes them.
"""
import json
import math
import os
import re
import shutil
import subprocess
import tempfile

import pandas as pd

__all__ = ["read_csv", "read_profiles", "read_summary", "read_meta", "run", "Summary",
           "GelviewError"]

META_SUFFIX = ".meta.json"


class GelviewError(RuntimeError):
    """gelview could not be found, or a run failed (returncode and stderr kept)."""

    def __init__(self, message, returncode=None, stderr=""):
        super().__init__(message)
        self.returncode = returncode
        self.stderr = stderr


def _meta_path(path):
    path = os.fspath(path)
    return path if path.endswith(META_SUFFIX) else path + META_SUFFIX


def read_meta(path):
    """The provenance record of a CSV (PATH or PATH.meta.json) as a dict: gelview's version,
    the command, the configuration as applied ("preset"), the solver settings, the outputs
    and each column's name, unit and meaning ("columns")."""
    with open(_meta_path(path)) as f:
        return json.load(f)


def _frame(path, meta):
    # Lines starting with '#' mark the control panel's restarts and live changes.
    df = pd.read_csv(path, comment="#")
    if meta is None and os.path.exists(_meta_path(path)):
        meta = read_meta(path)
    columns = {c["name"]: c for c in (meta or {}).get("columns", [])}
    df.attrs["units"] = {k: columns[k].get("unit") for k in df.columns if k in columns}
    df.attrs["meaning"] = {k: columns[k].get("meaning") for k in df.columns
                           if k in columns and "meaning" in columns[k]}
    df.attrs["meta"] = meta
    df.attrs["path"] = os.fspath(path)
    return df


def read_csv(path, meta=None):
    """A --csv time series as a DataFrame; attrs["units"] maps each column to its unit
    (from PATH.meta.json; empty when there is none, as for --csv -), attrs["meaning"] to
    what it is, attrs["meta"] is the whole provenance record (or None)."""
    return _frame(path, meta)


def read_profiles(path, t=None, meta=None):
    """A --profiles CSV (long form: one row per cell centre z, 2D: per x point, at every
    output time; the gel-only fields are NaN above the gel) as a DataFrame with units as in
    read_csv. T (a time or a list of times): keep only the output times nearest to them."""
    df = _frame(path, meta)
    if t is not None:
        times = pd.unique(df["t"])
        wanted = [t] if isinstance(t, (int, float)) else list(t)
        keep = sorted({min(times, key=lambda s: abs(s - w)) for w in wanted})
        attrs = df.attrs
        df = df[df["t"].isin(keep)].reset_index(drop=True)
        df.attrs = attrs
    return df


class Summary(dict):
    """A --summary as the dict of its JSON, with the units and what the run did not reach.

    units: the unit of every number by its path ("h_peak", "bound_cu.release[].t");
    not_reached: the quantities the run left out, by path ("bound_cu.release[2].t"), each
    with the reason; unit(path) also takes indexed paths; table() lists every number."""

    @property
    def units(self):
        return self.get("units", {})

    @property
    def not_reached(self):
        return self.get("not_reached", {})

    def unit(self, path):
        """The unit of the number at PATH ("acid_steps[0].t_peak" or "acid_steps[].t_peak")."""
        u = self.units
        return u.get(path, u.get(re.sub(r"\[\d+\]", "[]", path)))

    def table(self):
        """Every number of the summary (the provenance record left out) and every quantity not
        reached, as a DataFrame with columns path, value, unit and not_reached (the reason,
        or None); a not-reached quantity's value is NaN."""
        rows = []

        def walk(v, path):
            if isinstance(v, dict):
                for k, x in v.items():
                    walk(x, path + "." + k if path else k)
            elif isinstance(v, list):
                for i, x in enumerate(v):
                    walk(x, "%s[%d]" % (path, i))
            elif isinstance(v, (int, float)) and not isinstance(v, bool):
                rows.append((path, float(v), self.unit(path), None))

        for k, v in self.items():
            if k not in ("units", "not_reached", "provenance", "format"):
                walk(v, k)
        for path, why in self.not_reached.items():
            rows.append((path, math.nan, self.unit(path), why))
        return pd.DataFrame(rows, columns=["path", "value", "unit", "not_reached"])


def read_summary(path):
    """A --summary JSON file as a Summary (a dict with .units, .not_reached, .unit(),
    .table())."""
    with open(path) as f:
        return Summary(json.load(f))


def _gelview(explicit):
    if explicit:
        return os.fspath(explicit)
    if os.environ.get("GELVIEW"):
        return os.environ["GELVIEW"]
    try:  # written by meson install: the gelview installed with this module
        from . import _install
        here = os.path.dirname(os.path.abspath(__file__))
        for candidate in (os.path.join(here, _install.REL_GELVIEW) if _install.REL_GELVIEW else "",
                          _install.GELVIEW):
            if candidate and os.access(candidate, os.X_OK):
                return os.path.normpath(candidate)
    except ImportError:
        pass
    found = shutil.which("gelview")
    if found:
        return found
    raise GelviewError("gelview not found: pass gelview=PATH, set GELVIEW or put it on PATH")


def _value(v):
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def run(preset, until=None, set=None, csv=None, summary=None, profiles=None, args=(),
        gelview=None, cwd=None):
    """Runs gelview --headless --quiet on PRESET (a file or a shipped preset's name) and
    returns its time series as read_csv does.

    until: the end time (tau); set: {key: value} for --set (applied in order); csv: where to
    keep the CSV (and its .meta.json; default: a temporary directory, removed); summary:
    True (attrs["summary"], a Summary) or a path to keep the JSON at (also read into
    attrs["summary"]); profiles: a path for --profiles (read it with read_profiles); args:
    further command-line arguments; gelview: the executable (default: $GELVIEW, the one
    installed with this module, or gelview on PATH). Raises GelviewError when the run fails."""
    exe = _gelview(gelview)
    tmp = tempfile.mkdtemp(prefix="gelview-")
    try:
        csv_path = os.fspath(csv) if csv is not None else os.path.join(tmp, "run.csv")
        cmd = [exe, "--headless", os.fspath(preset), "--quiet", "--csv", csv_path]
        if until is not None:
            cmd += ["--until", _value(until)]
        for k, v in (set or {}).items():
            cmd += ["--set", "%s=%s" % (k, _value(v))]
        summary_path = None
        if summary is not None and summary is not False:
            summary_path = os.path.join(tmp, "summary.json") if summary is True else os.fspath(summary)
            cmd += ["--summary", summary_path]
        if profiles is not None:
            cmd += ["--profiles", os.fspath(profiles)]
        cmd += [os.fspath(a) for a in args]
        p = subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, text=True, cwd=cwd)
        if p.returncode != 0:
            raise GelviewError("gelview exited with %d: %s" % (p.returncode, p.stderr.strip()),
                               p.returncode, p.stderr)
        df = read_csv(csv_path if cwd is None else os.path.join(cwd, csv_path))
        if summary_path is not None:
            df.attrs["summary"] = read_summary(summary_path if cwd is None
                                               else os.path.join(cwd, summary_path))
        df.attrs["command"] = cmd
        return df
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
