#!/usr/bin/env python3
"""A gelview --vtk series read with VTK's own readers (python3-vtk9).
Usage: vtk_check.py DIR CSV PROFILES NX NGEL NSUP [EVERY]

DIR/gel.pvd must list, with the CSV's times (every EVERY-th row and the last), one .vtm each,
which vtkXMLMultiBlockDataReader reads as two blocks: "gel", a vtkStructuredGrid of
(NX + 1) x 1 x (NGEL + 2) points (NX = 1 for a 1D column), and "supernatant", a
vtkStructuredGrid of (NX + 1) x 1 x (NSUP + 2) points, both zlib-compressed, with the
arrays of vtk.h and their units, values in the model's ranges, the periodic seam closed (the
last point column equal to the first) and TimeValue equal to the .pvd's time. The gel's
deformed top row must be the surface h(x, t) of PROFILES (2D) or the CSV's h (1D) at the
same time; the supernatant must start on it, point for point, rise in every column and end
at the lid z = 1 + alpha.
Prints FAIL lines and exits 1 on any failure."""
import csv
import math
import os
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonCore import vtkDataArray, vtkVersion
from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataReader

failures = []
PHI_STAR = 0.036     # the presets' COO- sites: bound species stay within [0, phi*]
F32 = 2.0 ** -23     # Float32's relative precision
FRACTION_TOL = 5e-3  # Fourier ringing at fronts, pointwise, on the tests' coarse 2D grids
LID = 771.0          # the presets' 1 + alpha, H
UNITS = {"b": "volume fraction", "beta": "volume fraction", "c": "volume fraction",
         "a": "volume fraction", "p": "pbar", "u": "H", "velocity": "U0 = H/tau", "Points": "H"}


def key(t):
    """Times as the CSVs print them (%.12g) and the .pvd (%.17g) agree to 1e-12: a common key."""
    return round(t, 9)


def fail(msg):
    failures.append(msg)
    print("FAIL: " + msg)


def arrays(g):
    pd = g.GetPointData()
    return {pd.GetArrayName(i): pd.GetArray(i) for i in range(pd.GetNumberOfArrays())}


def values(a, comp=0):
    return [a.GetComponent(i, comp) for i in range(a.GetNumberOfTuples())]


def check_ranges(name, arr, t):
    lo_hi = {"b": (-FRACTION_TOL, PHI_STAR + FRACTION_TOL), "beta": (-FRACTION_TOL, PHI_STAR + FRACTION_TOL),
             "c": (-FRACTION_TOL, 0.02), "a": (-FRACTION_TOL, 0.02), "p": (-10.0, 10.0),
             "u": (-0.2, 0.2), "velocity": (-1.0, 1.0)}
    for key, a in arr.items():
        lo, hi = lo_hi[key]
        for comp in range(a.GetNumberOfComponents()):
            r = a.GetRange(comp)
            if not (lo <= r[0] <= r[1] <= hi) or any(map(math.isnan, r)):
                fail("t = %g: %s %s[%d] ranges over %s, want within [%g, %g]" % (t, name, key, comp, r, lo, hi))
        if a.GetNumberOfComponents() == 3 and a.GetRange(1) != (0.0, 0.0):
            fail("t = %g: %s %s has a y component" % (t, name, key))


def check_units(name, arr, t):
    for key, a in arr.items():
        unit = a and a.GetInformation().Get(vtkDataArray.UNITS_LABEL())
        want = UNITS.get(key, "tau" if key == "TimeValue" else None)
        if unit != want:
            fail("t = %g: %s %s has unit %r, want %r" % (t, name, key, unit, want))


def check_supernatant(t, gel, sup, nxp, ngel):
    """The supernatant starts on the gel's top row, rises in every column and ends at the lid."""
    nz = sup.GetDimensions()[2]
    for i in range(nxp):
        if sup.GetPoint(i) != gel.GetPoint((ngel + 1) * nxp + i):
            return fail("t = %g: the supernatant's bottom point %d is %s, not the gel's top %s" % (
                t, i, sup.GetPoint(i), gel.GetPoint((ngel + 1) * nxp + i)))
        zs = [sup.GetPoint(k * nxp + i)[2] for k in range(nz)]
        if any(b <= a for a, b in zip(zs, zs[1:])) or abs(zs[-1] - LID) > F32 * LID:
            return fail("t = %g: the supernatant's column %d goes %s ... %s, want rising to %g" % (
                t, i, zs[:3], zs[-2:], LID))


def check_seam(name, g, arr, nxp):
    nz = g.GetDimensions()[2]
    for key, a in arr.items():
        for k in range(nz):
            for comp in range(a.GetNumberOfComponents()):
                if a.GetComponent(k * nxp, comp) != a.GetComponent(k * nxp + nxp - 1, comp):
                    return fail("%s %s: the seam is open at row %d (x = 0 and x = Lambda differ)" % (name, key, k))


def check_block(name, g, cls, dims, want_arrays, t):
    if g is None or g.GetClassName() != cls or g.GetDimensions() != dims:
        return fail("t = %g: block %s is %s %s, want %s %s" % (
            t, name, g and g.GetClassName(), g and g.GetDimensions(), cls, dims))
    arr = arrays(g)
    if set(arr) != set(want_arrays):
        fail("t = %g: %s has arrays %s, want %s" % (t, name, sorted(arr), sorted(want_arrays)))
    for key, comps in want_arrays.items():
        if key in arr and arr[key].GetNumberOfComponents() != comps:
            fail("t = %g: %s %s has %d components, want %d" % (t, name, key, arr[key].GetNumberOfComponents(), comps))
    tv = g.GetFieldData().GetArray("TimeValue")
    if tv is None or abs(tv.GetValue(0) - t) > 1e-12:
        fail("%s: TimeValue %s, want %r" % (name, tv and tv.GetValue(0), t))
    check_units(name, dict(arr, Points=g.GetPoints().GetData(), TimeValue=tv), t)
    check_ranges(name, {k: v for k, v in arr.items() if k in want_arrays}, t)
    check_seam(name, g, arr, dims[0])
    return arr


def compressed(d, vtm):
    root = ET.parse(os.path.join(d, vtm)).getroot()
    for ds in root.iter("DataSet"):
        with open(os.path.join(d, ds.get("file")), "rb") as f:
            head = f.read(400)
        if b'compressor="vtkZLibDataCompressor"' not in head:
            fail("%s: not zlib-compressed" % ds.get("file"))


def top_surface(g, nxp, ngel):
    """x and z of the gel's deformed top row."""
    top = (ngel + 1) * nxp
    pts = [g.GetPoint(top + i) for i in range(nxp)]
    return [p[0] for p in pts], [p[2] for p in pts]


def check_surface(t, g, nxp, ngel, want_h, x_ref):
    xs, zs = top_surface(g, nxp, ngel)
    for i, (x, z) in enumerate(zip(xs, zs)):
        h = want_h[i % len(want_h)]
        if abs(z - h) > 2 * F32 * max(1.0, abs(h)):
            return fail("t = %g: the gel's top at point %d is z = %.9g, h = %.9g" % (t, i, z, h))
        if x_ref is not None and abs(x - x_ref[i]) > 2 * F32 * max(1.0, abs(x_ref[i])):
            return fail("t = %g: the gel's top at point %d is x = %.9g, want %.9g + u_x" % (t, i, x, x_ref[i]))


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def profiles_by_time(path, nx, ngel, nsup):
    head, rows = read_csv(path)
    by_t = {}
    for r in rows:
        by_t.setdefault(key(float(r[0])), []).append(dict(zip(head, r)))
    want = nx if nx > 1 else ngel + nsup
    for t, lines in by_t.items():
        if len(lines) != want:
            fail("profiles at t = %g: %d lines, want %d" % (t, len(lines), want))
    return by_t


def main():
    d, csv_path, prof_path = sys.argv[1:4]
    nx, ngel, nsup = (int(v) for v in sys.argv[4:7])
    every = int(sys.argv[7]) if len(sys.argv) > 7 else 1
    head, rows = read_csv(csv_path)
    col = {name: i for i, name in enumerate(head)}
    csv_at = {key(float(r[0])): r for r in rows}
    times = [float(r[0]) for k, r in enumerate(rows) if k % every == 0 or k == len(rows) - 1]
    prof = profiles_by_time(prof_path, nx, ngel, nsup)
    if sorted(prof) != sorted(csv_at):
        fail("profiles at %d times, the CSV has %d rows" % (len(prof), len(csv_at)))
    root = ET.parse(os.path.join(d, "gel.pvd")).getroot()
    sets = root.find("Collection").findall("DataSet") if root.get("type") == "Collection" else []
    listed = [float(s.get("timestep")) for s in sets]
    if len(listed) != len(times) or any(abs(a - b) > 1e-12 for a, b in zip(listed, times)):
        fail("gel.pvd lists %d times %s..., want %d %s..." % (len(listed), listed[:4], len(times), times[:4]))
    files = [s.get("file") for s in sets]
    if len(set(files)) != len(files) or not all(f.endswith(".vtm") for f in files):
        fail("gel.pvd lists a file twice, or not a .vtm: %s" % files[:4])
    two_d = nx > 1
    gel_arrays = {"c": 1, "a": 1, "b": 1, "beta": 1, "p": 1, "u": 3}
    sup_arrays = {"c": 1, "a": 1}
    if two_d:
        gel_arrays["velocity"] = sup_arrays["velocity"] = 3
    moved = 0.0
    for s, t in zip(sets, listed):
        vtm = s.get("file")
        compressed(d, vtm)
        r = vtkXMLMultiBlockDataReader()
        r.SetFileName(os.path.join(d, vtm))
        r.Update()
        mb = r.GetOutput()
        names = [mb.GetMetaData(b).Get(mb.NAME()) for b in range(mb.GetNumberOfBlocks())]
        if r.GetErrorCode() or names != ["gel", "supernatant"]:
            fail("%s: read with error %d, blocks %s" % (vtm, r.GetErrorCode(), names))
            continue
        gel = check_block("gel", mb.GetBlock(0), "vtkStructuredGrid", (nx + 1, 1, ngel + 2), gel_arrays, t)
        sup = check_block("supernatant", mb.GetBlock(1), "vtkStructuredGrid", (nx + 1, 1, nsup + 2), sup_arrays, t)
        if gel is None:
            continue
        if sup is not None:
            check_supernatant(t, mb.GetBlock(0), mb.GetBlock(1), nx + 1, ngel)
        if two_d:
            lines = prof.get(key(t), [])
            want_h = [float(p["h"]) for p in lines]
            dx = float(lines[1]["x"]) - float(lines[0]["x"]) if len(lines) > 1 else 0.0
            x_ref = [float(p["x"]) for p in lines] + [nx * dx]  # the seam's column at Lambda
            h_max = csv_at[key(t)][col["h_max"]]
            if max(want_h, default=0) != float(h_max):
                fail("t = %g: h_max %s is not the profiles' highest h %r" % (t, h_max, max(want_h, default=0)))
            moved = max(moved, max(want_h, default=0) - min(want_h, default=0))
            u = gel["u"]
            x_ref = [x + u.GetComponent((ngel + 1) * (nx + 1) + i, 0) for i, x in enumerate(x_ref)]
        else:
            want_h, x_ref = [float(csv_at[key(t)][col["h"]])], None
        if want_h:
            check_surface(t, mb.GetBlock(0), nx + 1, ngel, want_h, x_ref)
    if two_d and len(sets) > 1 and moved < 1e-4:
        fail("the film's surface is flat at every time (h varies by %g): no 2D structure" % moved)
    print("VTK %s read %d outputs in %s, %d failures" % (vtkVersion.GetVTKVersion(), len(sets), d, len(failures)))
    sys.exit(1 if failures else 0)


main()
