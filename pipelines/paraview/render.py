"""Pictures of Solidus checkpoints rendered by ParaView from their XDMF files: run by pvbatch,
under xvfb-run (make -f pipelines/pictures.mk).

  xvfb-run -a pvbatch pipelines/paraview/render.py heat-cut HEAT.h5 OUT.png [--z-range Z0 Z1]
          [--t-min T] [--contour T ...]
      the FE temperature [degC] at the last snapshot, on the x-z plane through the middle of the
      mesh (the axis of a cylinder along z), optionally a stretch of z only, the colour scale from
      T, with isotherms;
  xvfb-run -a pvbatch pipelines/paraview/render.py section SPH.h5 TIME FIELD OUT.png [--z-range Z0 Z1]
      the fluid particles of a hybrid (or any 3D) run at the snapshot nearest TIME [s], the half
      x <= 0 seen from +x (so the section through the axis faces the viewer), coloured by FIELD
      (temperature in degC, or solid_fraction);
  xvfb-run -a pvbatch pipelines/paraview/render.py particles SPH.h5 TIME OUT.png
      the particles at the snapshot nearest TIME [s], coloured by speed (the moving ones) and
      grey (the walls), seen from above at an angle.
A missing file is one line and exit 2.
"""
import os
import sys

from paraview.simple import (Calculator, Clip, Contour, ColorBy, CreateRenderView, GetColorTransferFunction, GetScalarBar,
                             SaveScreenshot, Show, Slice, Text, Threshold, UpdatePipeline, XDMFReader)


def fail(message, status=2):
    print(f"render.py: {message}", file=sys.stderr)
    sys.exit(status)


def open_reader(path):
    xmf = path + ".xmf"
    if not os.path.isfile(xmf):
        fail(f"{xmf}: no such file (expected the XDMF file a Solidus stage writes beside {path})")
    return XDMFReader(FileNames=[xmf])


def new_view(size):
    view = CreateRenderView()
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    return view


def label(view, text, position="upper_left_corner"):
    t = Text(Text=text)
    d = Show(t, view)
    d.Color = [0, 0, 0]
    d.FontSize = 14
    d.WindowLocation = "Upper Left Corner" if position == "upper_left_corner" else "Lower Left Corner"


def scalar_bar(view, lut, title):
    bar = GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.Orientation = "Horizontal"
    bar.WindowLocation = "Any Location"
    bar.Position = [0.55, 0.05]
    bar.ScalarBarLength = 0.4
    bar.AutomaticLabelFormat = 0
    bar.LabelFormat = bar.RangeLabelFormat = "%-#.4g"
    bar.Visibility = 1


def heat_cut(path, out, z_range=None, t_min=None, contours=()):
    reader = open_reader(path)
    t = reader.TimestepValues[-1] if len(reader.TimestepValues) else 0.0
    UpdatePipeline(time=t, proxy=reader)
    b = reader.GetDataInformation().GetBounds()
    cut = Slice(Input=reader)
    cut.SliceType = "Plane"
    cut.SliceType.Origin = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
    cut.SliceType.Normal = [0, 1, 0]
    shown = cut
    if z_range:  # keep z0 <= z <= z1
        for z, invert in ((z_range[0], 0), (z_range[1], 1)):
            shown = Clip(Input=shown)
            shown.ClipType = "Plane"
            shown.ClipType.Origin = [0, 0, z]
            shown.ClipType.Normal = [0, 0, 1]
            shown.Invert = invert
    celsius = Calculator(Input=shown)
    celsius.ResultArrayName = "T_C"
    celsius.Function = "temperature - 273.15"
    UpdatePipeline(time=t, proxy=celsius)
    lo, hi = celsius.PointData["T_C"].GetRange()
    view = new_view([1000, 420])
    view.ViewTime = t
    d = Show(celsius, view)
    ColorBy(d, ("POINTS", "T_C"))
    lut = GetColorTransferFunction("T_C")
    lut.ApplyPreset("Inferno (matplotlib)", True)
    lut.RescaleTransferFunction(max(lo, t_min) if t_min is not None else lo, hi)
    scalar_bar(view, lut, "temperature [degC]")
    levels = [c for c in contours if lo < c < hi]
    if levels:
        lines = Contour(Input=celsius)
        lines.ContourBy = ["POINTS", "T_C"]
        lines.Isosurfaces = levels
        dl = Show(lines, view)
        ColorBy(dl, None)
        dl.AmbientColor = dl.DiffuseColor = [0.2, 0.8, 1.0]
        dl.LineWidth = 2
    view.CameraPosition = [0, -1, 0]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [1, 0, 0]
    view.CameraParallelProjection = 1
    view.ResetCamera()
    z0, z1 = z_range or (b[4], b[5])
    view.CameraFocalPoint = [0.5 * (b[0] + b[1]), 0, 0.5 * (z0 + z1)]
    view.CameraPosition = [0.5 * (b[0] + b[1]), -1, 0.5 * (z0 + z1)]
    view.CameraParallelScale = 0.5 * (z1 - z0) * 420 / 1000 * 1.15
    note = f"; lines: {', '.join(f'{c:g}' for c in levels)} degC" if levels else ""
    label(view, f"{os.path.basename(path)}: temperature on the x-z plane through the middle, t = {t:g} s{note}")
    SaveScreenshot(out, view, ImageResolution=[1000, 420], CompressionLevel="9")


def at_time(path, when, size):
    """The reader of `path`, the snapshot time nearest `when`, and a view of `size` at it."""
    reader = open_reader(path)
    times = list(reader.TimestepValues) or [0.0]
    t = min(times, key=lambda v: abs(v - when))
    view = new_view(size)
    view.ViewTime = t
    return reader, t, view


def of_kind(reader, lo, hi):
    """The particles whose kind lies in [lo, hi] (0 fluid, 1 boundary, 2 FE-coupled)."""
    chosen = Threshold(Input=reader)
    chosen.Scalars = ["POINTS", "kind"]
    chosen.LowerThreshold, chosen.UpperThreshold = lo - 0.5, hi + 0.5
    return chosen


def particles(path, when, out):
    reader, t, view = at_time(path, when, [700, 500])
    moving = of_kind(reader, 0, 0)
    walls = of_kind(reader, 1, 9)
    dw = Show(walls, view)
    ColorBy(dw, None)
    dw.AmbientColor = dw.DiffuseColor = [0.75, 0.75, 0.75]
    dw.Representation = "Points"
    dw.PointSize = 1
    dm = Show(moving, view)
    dm.Representation = "Points"
    dm.PointSize = 2
    ColorBy(dm, ("POINTS", "velocity", "Magnitude"))
    lut = GetColorTransferFunction("velocity")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(0.0, 1.5)
    scalar_bar(view, lut, "speed [m/s]")
    view.CameraPosition = [0.9, -0.9, 0.6]
    view.CameraFocalPoint = [0.08, 0.08, 0.0]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    view.GetActiveCamera().Dolly(1.6)
    label(view, f"{os.path.basename(path)}: t = {t:.2f} s; moving particles by speed, walls grey")
    SaveScreenshot(out, view, ImageResolution=[700, 500], CompressionLevel="9")


def section(path, when, field, out, z_range=None):
    reader, t, view = at_time(path, when, [1000, 420])
    half = Clip(Input=of_kind(reader, 0, 0))
    half.ClipType = "Plane"
    half.ClipType.Origin = [0, 0, 0]
    half.ClipType.Normal = [1, 0, 0]
    half.Invert = 1
    shown = half
    name, title, lo, hi = field, field, None, None
    if field == "temperature":
        shown = Calculator(Input=half)
        shown.ResultArrayName = "T_C"
        shown.Function = "temperature - 273.15"
        name, title = "T_C", "temperature [degC]"
    elif field == "solid_fraction":
        lo, hi, title = 0.0, 1.0, "solid fraction [1]"
    UpdatePipeline(time=t, proxy=shown)
    d = Show(shown, view)
    d.Representation = "Points"
    d.PointSize = 6
    ColorBy(d, ("POINTS", name))
    lut = GetColorTransferFunction(name)
    lut.ApplyPreset("Inferno (matplotlib)" if field == "temperature" else "Viridis (matplotlib)", True)
    if lo is not None:
        lut.RescaleTransferFunction(lo, hi)
    else:
        r = shown.PointData[name].GetRange()
        lut.RescaleTransferFunction(r[0], r[1])
    scalar_bar(view, lut, title)
    b = shown.GetDataInformation().GetBounds()
    z0, z1 = z_range or (b[4], b[5])
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = [0, 0.5 * (b[2] + b[3]), 0.5 * (z0 + z1)]
    view.CameraPosition = [1, 0.5 * (b[2] + b[3]), 0.5 * (z0 + z1)]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelScale = 0.5 * max(b[3] - b[2], (z1 - z0) * 420 / 1000) * 1.15
    label(view, f"{os.path.basename(path)}: fluid particles x <= 0 seen from +x (y up, z to the left), t = {t:.2f} s")
    SaveScreenshot(out, view, ImageResolution=[1000, 420], CompressionLevel="9")


def main():
    import argparse
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="what", required=True)
    h = sub.add_parser("heat-cut")
    h.add_argument("checkpoint")
    h.add_argument("out")
    h.add_argument("--z-range", nargs=2, type=float, help="show z0 <= z <= z1 only [m]")
    h.add_argument("--t-min", type=float, help="lowest temperature of the colour scale [degC]")
    h.add_argument("--contour", type=float, nargs="*", default=[], help="isotherms to draw [degC]")
    p = sub.add_parser("particles")
    p.add_argument("checkpoint")
    p.add_argument("time", type=float)
    p.add_argument("out")
    c = sub.add_parser("section")
    c.add_argument("checkpoint")
    c.add_argument("time", type=float)
    c.add_argument("field", choices=["temperature", "solid_fraction"])
    c.add_argument("out")
    c.add_argument("--z-range", nargs=2, type=float, help="show z0 <= z <= z1 only [m]")
    a = ap.parse_args()
    if a.what == "heat-cut":
        heat_cut(a.checkpoint, a.out, a.z_range, a.t_min, a.contour)
    elif a.what == "section":
        section(a.checkpoint, a.time, a.field, a.out, a.z_range)
    else:
        particles(a.checkpoint, a.time, a.out)


main()
