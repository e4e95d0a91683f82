#!/usr/bin/env python3
"""Structural check of a gelview --vtk series. Usage: vtk_check.py DIR CSV NX NZ NGEL [EVERY]

DIR/gel.pvd must be a well-formed VTK Collection whose DataSet times are the CSV's t column
(every EVERY-th row, and the last); each listed .vtr must be well-formed XML, a
RectilinearGrid of NX x 1 x NZ points, with coordinates of NX, 1 and NZ values, every point
array decoding (base64, UInt32 byte count) to exactly points x components Float64 values,
the gel-only arrays NaN exactly above the NGEL gel rows, and TimeValue equal to the .pvd's
time. If VTK's Python bindings are importable, VTK's own reader must read the last file to
the same dimensions and arrays. Prints FAIL lines and exits 1 on any failure."""
import base64
import csv
import math
import os
import struct
import sys
import xml.etree.ElementTree as ET

failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL: " + msg)


def decode(text, byte_order):
    raw = base64.b64decode("".join(text.split()))
    end = "<" if byte_order == "LittleEndian" else ">"
    (nbytes,) = struct.unpack(end + "I", raw[:4])
    if nbytes != len(raw) - 4 or nbytes % 8:
        raise ValueError("byte count %d, %d bytes of data" % (nbytes, len(raw) - 4))
    return struct.unpack(end + "%dd" % (nbytes // 8), raw[4:])


def check_vtr(path, t_expected, nx, nz, ngel):
    root = ET.parse(path).getroot()
    name = os.path.basename(path)
    order = root.get("byte_order")
    if root.tag != "VTKFile" or root.get("type") != "RectilinearGrid":
        return fail("%s: not a VTKFile of type RectilinearGrid" % name)
    extent = "0 %d 0 0 0 %d" % (nx - 1, nz - 1)
    grid = root.find("RectilinearGrid")
    piece = grid.find("Piece")
    if grid.get("WholeExtent") != extent or piece.get("Extent") != extent:
        fail("%s: extent %s / %s, want %s" % (name, grid.get("WholeExtent"), piece.get("Extent"), extent))
    coords = piece.find("Coordinates").findall("DataArray")
    sizes = [len(decode(a.text, order)) for a in coords]
    if sizes != [nx, 1, nz]:
        fail("%s: coordinates of %s values, want %s" % (name, sizes, [nx, 1, nz]))
    points = nx * nz
    arrays = {}
    for a in piece.find("PointData").findall("DataArray"):
        comps = int(a.get("NumberOfComponents", "1"))
        values = decode(a.text, order)
        if a.get("type") != "Float64" or len(values) != points * comps:
            fail("%s: %s has %d values, want %d x %d" % (name, a.get("Name"), len(values), points, comps))
        arrays[a.get("Name")] = (comps, values)
    want = {"c", "a", "b", "beta", "p", "u_x", "u_z"} | ({"velocity"} if nx > 2 else set())
    if set(arrays) != want:
        fail("%s: arrays %s, want %s" % (name, sorted(arrays), sorted(want)))
    for key in ("b", "beta", "p", "u_x", "u_z"):
        if key not in arrays:
            continue
        vals = arrays[key][1]
        gel_nan = sum(math.isnan(v) for v in vals[: ngel * nx])
        sup_nan = sum(math.isnan(v) for v in vals[ngel * nx:])
        if gel_nan or sup_nan != (nz - ngel) * nx:
            fail("%s: %s has %d NaN in the gel, %d above (want 0, %d)" % (name, key, gel_nan, sup_nan, (nz - ngel) * nx))
    for key in ("c", "a"):
        if key in arrays and any(math.isnan(v) for v in arrays[key][1]):
            fail("%s: %s has NaN" % (name, key))
    tv = grid.find("FieldData/DataArray[@Name='TimeValue']")
    if tv is None or abs(float(tv.text) - t_expected) > 1e-12:
        fail("%s: TimeValue %s, want %r" % (name, None if tv is None else tv.text, t_expected))
    return arrays


def check_with_vtk(path, nx, nz, arrays):
    try:
        from vtkmodules.vtkIOXML import vtkXMLRectilinearGridReader
    except ImportError:
        print("(VTK's Python bindings not importable: VTK's reader not tried)")
        return
    r = vtkXMLRectilinearGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    if r.GetErrorCode() or g.GetDimensions() != (nx, 1, nz):
        return fail("VTK reads %s with error %d, dimensions %s" % (path, r.GetErrorCode(), g.GetDimensions()))
    pd = g.GetPointData()
    names = {pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())}
    if names != set(arrays):
        fail("VTK reads the arrays %s, want %s" % (sorted(names), sorted(arrays)))
    c = pd.GetArray("c")
    if c is None or abs(c.GetValue(nx * nz - 1) - arrays["c"][1][-1]) != 0:
        fail("VTK reads a different value of c")
    print("VTK %s reads %s: %s points, arrays %s" % (
        __import__("vtkmodules.vtkCommonCore", fromlist=["x"]).vtkVersion.GetVTKVersion(),
        os.path.basename(path), g.GetNumberOfPoints(), sorted(names)))


def main():
    d, csv_path = sys.argv[1], sys.argv[2]
    nx, nz, ngel = (int(v) for v in sys.argv[3:6])
    every = int(sys.argv[6]) if len(sys.argv) > 6 else 1
    with open(csv_path) as f:
        rows = list(csv.reader(f))[1:]
    times = [float(r[0]) for k, r in enumerate(rows) if k % every == 0 or k == len(rows) - 1]
    root = ET.parse(os.path.join(d, "gel.pvd")).getroot()
    if root.tag != "VTKFile" or root.get("type") != "Collection":
        fail("gel.pvd: not a VTKFile of type Collection")
    sets = root.find("Collection").findall("DataSet")
    listed = [float(s.get("timestep")) for s in sets]
    if len(listed) != len(times) or any(abs(a - b) > 1e-12 for a, b in zip(listed, times)):
        fail("gel.pvd lists %d times %s..., want %d %s..." % (len(listed), listed[:4], len(times), times[:4]))
    files = [s.get("file") for s in sets]
    if len(set(files)) != len(files):
        fail("gel.pvd lists a file twice")
    arrays = None
    for s in sets:
        path = os.path.join(d, s.get("file"))
        if not os.path.exists(path):
            fail("gel.pvd lists %s, which does not exist" % s.get("file"))
            continue
        try:
            arrays = check_vtr(path, float(s.get("timestep")), nx, nz, ngel)
        except (ET.ParseError, ValueError, AttributeError, struct.error) as e:
            fail("%s: %s" % (s.get("file"), e))
    if arrays and sets:
        check_with_vtk(os.path.join(d, sets[-1].get("file")), nx, nz, arrays)
    print("%d files checked, %d failures" % (len(sets), len(failures)))
    sys.exit(1 if failures else 0)


main()
