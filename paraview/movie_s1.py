"""Movie S1's frame in ParaView, from a gelview --vtk series.

    xvfb-run -a pvbatch movie_s1.py DIR/gel.pvd OUT.png [--time T] [--size WxH]

draws the output nearest to T (default: the last) as gelview draws its frames (src/render/
film.c): x across the period [0, Lambda]; the gel (0 < z < 1 H) linear in the lower half, the
supernatant (1 < z < 1 + alpha) logarithmic in the upper half, the fraction
ln(1 + (z - 1)/1 H) / ln(1 + alpha/1 H), so that the first tens of H above the gel get most
of the room; the gel by bound copper b (Blues, 0 to phi*/2), the supernatant by the fluid
speed |velocity| (YlOrBr, logarithmic over render.speed_min..speed_max), red streamlines of
the flow. phi* and the speed range come from the run's record in the files (provenance).

The data path (reading the .pvd, the z-stretch, the flow in the stretched frame) is plain
VTK, importable without ParaView (python3-vtk9: tests/paraview_check.py); only main() needs
paraview.simple.
"""
import json
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet, vtkStructuredGrid
from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataReader

ASPECT = 2.5   # the plot's width over its height, as in gelview's 1280x512 frames
BLOCKS = ("gel", "supernatant")
# gelview's colour maps (src/render/colormap.c: ColorBrewer's, 9 classes), pale to dark.
BLUES = [(247, 251, 255), (222, 235, 247), (198, 219, 239), (158, 202, 225), (107, 174, 214),
         (66, 146, 198), (33, 113, 181), (8, 81, 156), (8, 48, 107)]
YLORBR = [(255, 255, 229), (255, 247, 188), (254, 227, 145), (254, 196, 79), (254, 153, 41),
          (236, 112, 20), (204, 76, 2), (153, 52, 4), (102, 37, 6)]


def pvd_entries(pvd):
    """[(time, path of the .vtm)] of a gel.pvd, in order."""
    root = ET.parse(pvd).getroot()
    d = os.path.dirname(os.path.abspath(pvd))
    return [(float(s.get("timestep")), os.path.join(d, s.get("file")))
            for s in root.iter("DataSet")]


def nearest(entries, t):
    return min(entries, key=lambda e: abs(e[0] - t)) if t is not None else entries[-1]


def read_blocks(vtm):
    """{"gel": vtkStructuredGrid, "supernatant": vtkStructuredGrid} of one output."""
    r = vtkXMLMultiBlockDataReader()
    r.SetFileName(vtm)
    r.Update()
    mb = r.GetOutput()
    got = {mb.GetMetaData(i).Get(mb.NAME()): mb.GetBlock(i) for i in range(mb.GetNumberOfBlocks())}
    if set(got) != set(BLOCKS):
        raise SystemExit("%s: blocks %s, want %s (a gelview --vtk output)" % (vtm, sorted(got), BLOCKS))
    return got


def settings(blocks):
    """phi_star and the speed scale from the run's record (gelview's defaults without it)."""
    s = {"phi_star": 0.036, "speed_min": 1e-4, "speed_max": 0.1}
    rec = blocks["gel"].GetFieldData().GetAbstractArray("provenance")
    text = json.loads(rec.GetValue(0)).get("preset", "") if rec else ""
    for k in s:
        m = re.search(r"^%s = ([-+.\deE]+)" % k, text, re.M)
        if m:
            s[k] = float(m.group(1))
    return s


class FilmMap:
    """gelview's film map: (x, z) in H to the plot's (X, Y), X in [0, ASPECT], Y in [0, 1]."""

    def __init__(self, blocks):
        sup = blocks["supernatant"]
        pts = [sup.GetPoint(i) for i in range(sup.GetNumberOfPoints())]
        self.lid = max(p[2] for p in pts)          # 1 + alpha: the top row
        self.Lambda = max(p[0] for p in pts)       # the lid row's last column, undisplaced
        self.log_alpha = math.log1p(self.lid - 1)

    def xy(self, x, z):
        if z <= 1:
            return ASPECT * x / self.Lambda, 0.5 * z
        return ASPECT * x / self.Lambda, 0.5 + 0.5 * math.log1p(z - 1) / self.log_alpha

    def jacobian(self, z):
        """dX/dx and dY/dz at height z."""
        return ASPECT / self.Lambda, 0.5 if z <= 1 else 0.5 / (self.log_alpha * z)


def stretched(grid, fmap, speed_min):
    """A copy of one block in the plot's frame: points (X, Y, 0); its arrays, and where it has
    a velocity, 'speed' = |velocity| (U0) and 'flow', the velocity in the plot's frame (what
    streamlines there follow), zero below speed_min, the bottom of the colour scale, so that
    streamlines stop where gelview's frames show no flow."""
    out = vtkStructuredGrid()
    out.DeepCopy(grid)
    pts, n = vtkPoints(), grid.GetNumberOfPoints()
    vel = grid.GetPointData().GetArray("velocity")
    speed, flow = vtkFloatArray(), vtkFloatArray()
    speed.SetName("speed")
    flow.SetName("flow")
    flow.SetNumberOfComponents(3)
    for i in range(n):
        x, _, z = grid.GetPoint(i)
        pts.InsertNextPoint(*fmap.xy(x, z), 0.0)
        if vel:
            vx, _, vz = vel.GetTuple3(i)
            jx, jz = fmap.jacobian(z)
            v = math.hypot(vx, vz)
            speed.InsertNextValue(v)
            flow.InsertNextTuple3(*((jx * vx, jz * vz, 0.0) if v >= speed_min else (0, 0, 0)))
    out.SetPoints(pts)
    if vel:
        out.GetPointData().AddArray(speed)
        out.GetPointData().AddArray(flow)
    return out


def film(vtm):
    """The output as a two-block vtkMultiBlockDataSet in the plot's frame, and its settings."""
    blocks = read_blocks(vtm)
    fmap, s = FilmMap(blocks), settings(blocks)
    mb = vtkMultiBlockDataSet()
    for i, name in enumerate(BLOCKS):
        mb.SetBlock(i, stretched(blocks[name], fmap, s["speed_min"]))
        mb.GetMetaData(i).Set(mb.NAME(), name)
    return mb, s


def parse_args(argv):
    args = {"time": None, "size": (1280, 512)}
    rest = []
    it = iter(argv)
    for a in it:
        if a == "--time":
            args["time"] = float(next(it))
        elif a == "--size":
            args["size"] = tuple(int(v) for v in next(it).split("x"))
        else:
            rest.append(a)
    if len(rest) != 2:
        raise SystemExit("usage: pvbatch movie_s1.py DIR/gel.pvd OUT.png [--time T] [--size WxH]")
    return rest[0], rest[1], args


def stops(table, lo, hi, log):
    """ParaView's RGBPoints for gelview's table spread evenly over [lo, hi] (in log if log)."""
    pts = []
    for k, rgb in enumerate(table):
        f = k / (len(table) - 1)
        pts += [lo * (hi / lo) ** f if log else lo + f * (hi - lo)] + [c / 255 for c in rgb]
    return pts


def flat(rep):
    """Colours as given, unlit, as in gelview's frames."""
    rep.Ambient, rep.Diffuse, rep.Specular = 1.0, 0.0, 0.0


def colour(pv, rep, view, array, table, lo, hi, log, title):
    pv.ColorBy(rep, ("POINTS", array))
    flat(rep)
    lut = pv.GetColorTransferFunction(array)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ColorSpace = "RGB"
    lut.UseLogScale = 1 if log else 0
    lut.RGBPoints = stops(table, lo, hi, log)
    bar = pv.GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle = title, ""
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    rep.SetScalarBarVisibility(view, True)
    return bar


def streamlines(pv, src, view, y, n):
    """Red streamlines of 'flow' through n seeds across the plot at height y."""
    st = pv.StreamTracer(Input=src, SeedType="Line")
    st.Vectors = ["POINTS", "flow"]
    st.SeedType.Point1 = [0.002 * ASPECT, y, 0]
    st.SeedType.Point2 = [0.998 * ASPECT, y, 0]
    st.SeedType.Resolution = n
    st.IntegrationDirection = "BOTH"
    st.MaximumStreamlineLength = 4 * ASPECT
    rep = pv.Show(st, view)
    pv.ColorBy(rep, None)
    flat(rep)
    rep.AmbientColor = rep.DiffuseColor = [0.85, 0.05, 0.05]
    rep.LineWidth = 2


def main():
    pvd, out, args = parse_args(sys.argv[1:])
    t, vtm = nearest(pvd_entries(pvd), args["time"])
    mb, s = film(vtm)
    import paraview.simple as pv
    src = pv.TrivialProducer(registrationName="gelview")
    src.GetClientSideObject().SetOutput(mb)
    view = pv.CreateView("RenderView")
    view.ViewSize = list(args["size"])
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    gel = pv.Show(pv.ExtractBlock(Input=src, Selectors=["/Root/gel"]), view)
    colour(pv, gel, view, "b", BLUES, 0.0, s["phi_star"] / 2, False, "bound copper b")
    sup = pv.Show(pv.ExtractBlock(Input=src, Selectors=["/Root/supernatant"]), view)
    bar = colour(pv, sup, view, "speed", YLORBR, s["speed_min"], s["speed_max"], True,
                 "fluid speed |U|/U0")
    bar.WindowLocation = "Upper Right Corner"
    streamlines(pv, src, view, 0.53, 40)   # just above the gel
    streamlines(pv, src, view, 0.25, 40)   # through the gel
    title = pv.Text(Text="t = %.2f tau" % t)
    trep = pv.Show(title, view)
    trep.WindowLocation, trep.FontSize, trep.Color = "Upper Center", 14, [0, 0, 0]
    view.CameraParallelProjection = 1
    view.CameraPosition = [0.58 * ASPECT, 0.5, 10]
    view.CameraFocalPoint = [0.58 * ASPECT, 0.5, 0]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelScale = 0.58
    pv.SaveScreenshot(out, view, ImageResolution=list(args["size"]))
    print("%s: t = %g from %s" % (out, t, vtm))


if __name__ == "__main__":
    main()
