#!/usr/bin/env python3
"""paraview/movie_s1.py checked without ParaView (python3-vtk9), and the frame it rendered.
Usage: paraview_check.py data SCRIPT_DIR DIR/gel.pvd
       paraview_check.py png FRAME.png WIDTH HEIGHT

data: the script's data path on the series' last output: the film map (Lambda, the lid from
the files), the settings from the run's record, both blocks in the plot's frame (the gel
below Y = 0.5 but for its bump, the supernatant from the gel's top row, point for point, up
to the lid at Y = 1), the speed and the streamlines' flow (zero below the speed scale).
png: the frame is WIDTH x HEIGHT, the gel blue and the supernatant pale away from the
bump, orange flow and red streamlines above it.
Prints FAIL lines and exits 1 on any failure."""
import math
import sys

failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL: " + msg)


def points(g):
    return [g.GetPoint(i) for i in range(g.GetNumberOfPoints())]


def check_data(script_dir, pvd):
    sys.path.insert(0, script_dir)
    import movie_s1 as m
    t, vtm = m.nearest(m.pvd_entries(pvd), None)
    blocks = m.read_blocks(vtm)
    fmap = m.FilmMap(blocks)
    if abs(fmap.Lambda - 2500) > 1e-3 or abs(fmap.lid - 771) > 1e-3:
        fail("film map: Lambda %g, lid %g, want 2500 and 771 (the preset's)" % (fmap.Lambda, fmap.lid))
    s = m.settings(blocks)
    if s != {"phi_star": 0.036, "speed_min": 1e-4, "speed_max": 0.1}:
        fail("settings from the record: %s" % s)
    mb, _ = m.film(vtm)
    gel, sup = mb.GetBlock(0), mb.GetBlock(1)
    g, p = points(gel), points(sup)
    dims = [0, 0, 0]
    gel.GetDimensions(dims)
    nxp = dims[0]
    if min(q[1] for q in g) != 0 or max(q[1] for q in g) > 0.5 + 0.02:
        fail("gel: Y over %g..%g, want 0 to about 0.5" % (min(q[1] for q in g), max(q[1] for q in g)))
    if p[:nxp] != g[-nxp:]:
        fail("the supernatant does not start on the gel's top row")
    if any(abs(q[1] - 1) > 1e-6 for q in p[-nxp:]) or abs(p[-1][0] - m.ASPECT) > 1e-6:
        fail("the supernatant's top row is not the lid at Y = 1 across [0, %g]: %s" % (m.ASPECT, p[-1]))
    speed, flow = (sup.GetPointData().GetArray(k) for k in ("speed", "flow"))
    v = [speed.GetValue(i) for i in range(speed.GetNumberOfTuples())]
    if not speed or max(v) < 1e-2:
        fail("t = %g: the fastest flow is %g U0, want > 1e-2 (Movie S1's plume)" % (t, max(v or [0])))
    slow = [i for i, x in enumerate(v) if x < s["speed_min"]]
    if not slow or any(flow.GetTuple3(i) != (0, 0, 0) for i in slow):
        fail("the flow below the speed scale (%d points) is not zero" % len(slow))
    vel = sup.GetPointData().GetArray("velocity")
    for i in range(0, len(v), 97):
        if abs(v[i] - math.hypot(vel.GetTuple3(i)[0], vel.GetTuple3(i)[2])) > 1e-6 * max(v[i], 1e-6):
            fail("speed at point %d is not |velocity|" % i)
            break


def check_png(path, w, h):
    from vtkmodules.vtkIOImage import vtkPNGReader
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    dims = img.GetDimensions()
    if dims[:2] != (w, h):
        return fail("%s is %dx%d, want %dx%d" % (path, dims[0], dims[1], w, h))
    a = img.GetPointData().GetScalars()
    nc = a.GetNumberOfComponents()

    def px(x, y):  # y from the top
        return [a.GetComponent((h - 1 - y) * w + x, c) for c in range(3)] if nc >= 3 else [0, 0, 0]

    def mean(x0, x1, y0, y1):
        cs = [px(x, y) for x in range(int(x0 * w), int(x1 * w), 7) for y in range(int(y0 * h), int(y1 * h), 7)]
        return [sum(c[k] for c in cs) / len(cs) for k in range(3)]

    gel, sup = mean(0.05, 0.3, 0.65, 0.85), mean(0.05, 0.3, 0.15, 0.4)
    if not (gel[2] > gel[0] + 60):
        fail("the gel away from the bump is not blue: mean %s" % gel)
    if not (min(sup) > 200 and sup[2] < sup[0]):
        fail("the supernatant away from the plume is not pale yellow: mean %s" % sup)
    red = orange = 0
    for y in range(0, h, 2):
        for x in range(0, w, 2):
            c = px(x, y)
            red += c[0] > 180 and c[1] < 60 and c[2] < 60
            orange += c[0] > 200 and 80 < c[1] < 180 and c[2] < 60
    if red < 200 or orange < 200:
        fail("%d red (streamline) and %d orange (fast flow) pixels of every 4, want > 200 each" % (red, orange))


def main():
    if sys.argv[1] == "data":
        check_data(sys.argv[2], sys.argv[3])
    else:
        check_png(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]))
    print("paraview_check %s: %d failures" % (sys.argv[1], len(failures)))
    sys.exit(1 if failures else 0)


main()
