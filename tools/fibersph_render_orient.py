"""Renders a fibersph-vtk snapshot to a PNG with ParaView: fibre orientation ellipsoids
(TensorGlyph of the 9-component 'orient' tensor, axes = eigenvalues x --glyph-scale) or,
with --glyph none, the particles as spheres; coloured by any point array.

    pvpython tools/fibersph_render_orient.py OUT/vtk/series.pvd orient.png --time 0.5 --view top
    pvpython tools/fibersph_render_orient.py OUT/vtk/part_0010.vtp vel.png --glyph none --color vel

Debian's ParaView renders through X only: without a display the script starts its own Xvfb.
Exit status: 0 rendered, 1 error (message on stderr), 2 usage.
"""
import argparse
import json
import math
import os
import select
import shutil
import subprocess
import sys

# Camera direction (from the focal point to the camera) and view-up per view.
# side: camera on the -y side, so x runs to the right and z up, as in the x-z plane plots.
VIEWS = {"side": ((0, -1, 0), (0, 0, 1)), "top": ((0, 0, 1), (0, 1, 0)),
         "iso": ((1, -1, 1), (0, 0, 1))}


class Fail(Exception):
    pass


def parse_args(argv):
    p = argparse.ArgumentParser(prog="fibersph_render_orient.py", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("input", help="part_NNNN.vtp, or series.pvd (with --time)")
    p.add_argument("output", help="PNG to write")
    p.add_argument("--time", type=float, help="series.pvd: snapshot nearest this time (default: last)")
    p.add_argument("--view", choices=sorted(VIEWS), default="side",
                   help="side: x right, z up (default); top: x right, y up; iso")
    p.add_argument("--size", type=int, nargs=2, metavar=("W", "H"), default=[1280, 720], help="pixels")
    p.add_argument("--glyph", choices=["ellipsoid", "none"], default="ellipsoid")
    p.add_argument("--tensor", default="orient", help="9-component tensor array (default orient)")
    p.add_argument("--color", default="orient_alignment",
                   help="point array to colour by; a vector gives its magnitude, NAME:K component K")
    p.add_argument("--range", type=float, nargs=2, metavar=("MIN", "MAX"),
                   help="colour range (default: the data's)")
    p.add_argument("--dp", type=float, help="particle spacing (default: run.json beside the vtk folder, "
                   "else the median nearest-neighbour distance)")
    p.add_argument("--glyph-scale", type=float,
                   help="length of an axis of eigenvalue 1 (default 0.9 dp, x N^(1/3) with --every N)")
    p.add_argument("--thicken", type=float, default=0.05, metavar="E",
                   help="draw the tensor + E I, so that aligned fibres stay visible (default 0.05)")
    p.add_argument("--point-radius", type=float, help="--glyph none: sphere radius (default 0.5 dp)")
    p.add_argument("--every", type=int, default=1, metavar="N", help="keep every Nth particle")
    p.add_argument("--clip", type=float, nargs=6, metavar=("X0", "X1", "Y0", "Y1", "Z0", "Z1"),
                   help="keep only particles inside this box")
    p.add_argument("--fluid-only", action="store_true", help="drop boundary particles")
    p.add_argument("--resolution", type=int, default=12, help="ellipsoid sphere resolution")
    p.add_argument("--no-scalar-bar", action="store_true")
    p.add_argument("--no-time", action="store_true", help="no time label")
    p.add_argument("--no-axes", action="store_true", help="no orientation axes")
    a = p.parse_args(argv)
    if a.size[0] < 16 or a.size[1] < 16:
        p.error("--size: at least 16 x 16 pixels")
    if a.every < 1:
        p.error("--every: N >= 1")
    for name in ("dp", "glyph_scale", "point_radius"):
        v = getattr(a, name)
        if v is not None and not (v > 0 and math.isfinite(v)):
            p.error(f"--{name.replace('_', '-')}: a positive number")
    if not (a.thicken >= 0 and math.isfinite(a.thicken)):
        p.error("--thicken: a number >= 0")
    if a.range and not a.range[0] < a.range[1]:
        p.error("--range: MIN < MAX")
    if a.clip and not all(a.clip[i] < a.clip[i + 1] for i in (0, 2, 4)):
        p.error("--clip: each MIN < MAX")
    return a


def array(info, name):
    """The array information of that name, or None (ParaView's lists have no get)."""
    return info[name] if name in info.keys() else None


def die_with_parent():
    """Xvfb must not outlive a pvpython that crashed (Linux: PR_SET_PDEATHSIG)."""
    try:
        import ctypes
        ctypes.CDLL(None).prctl(1, 15)
    except (OSError, AttributeError):
        pass


def start_xvfb(a):
    """Debian's build has only an X render window: without a display, start a private Xvfb.
    Returns it (to stop) or None. -displayfd picks a free display without xvfb-run's race."""
    if os.environ.get("DISPLAY"):
        return None
    from vtkmodules.vtkRenderingCore import vtkRenderWindow
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (registers the OpenGL window class)
    if vtkRenderWindow().GetClassName() != "vtkXOpenGLRenderWindow":
        return None  # EGL or OSMesa: renders without a display
    if not shutil.which("Xvfb"):
        raise Fail("no X display (DISPLAY unset) and no Xvfb to start (apt-get install xvfb)")
    rfd, wfd = os.pipe()
    screen = f"{max(1280, a.size[0])}x{max(1024, a.size[1])}x24"
    # -noreset: ParaView opens and closes a probe connection first; a reset then refuses the next.
    cmd = ["Xvfb", "-displayfd", str(wfd), "-screen", "0", screen, "-nolisten", "tcp", "-noreset"]
    xvfb = subprocess.Popen(cmd, pass_fds=[wfd], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            preexec_fn=die_with_parent)
    os.close(wfd)
    num = b""
    while select.select([rfd], [], [], 20)[0]:
        chunk = os.read(rfd, 16)
        num += chunk
        if not chunk or num.endswith(b"\n"):
            break
    os.close(rfd)
    if not num.strip().isdigit():
        xvfb.kill()
        raise Fail("no X display (DISPLAY unset) and Xvfb did not start")
    os.environ["DISPLAY"] = ":" + num.decode().strip()
    return xvfb


def open_input(pv, a):
    """Reader and the time of the snapshot chosen."""
    if not os.path.isfile(a.input):
        raise Fail(f"'{a.input}': no such file")
    ext = os.path.splitext(a.input)[1].lower()
    if ext == ".pvd":
        r = pv.PVDReader(FileName=a.input)
        times = list(r.TimestepValues) if r.TimestepValues else []
        if not times:
            raise Fail(f"'{a.input}': no snapshots listed")
        t = times[-1] if a.time is None else min(times, key=lambda x: abs(x - a.time))
        r.UpdatePipeline(t)
    elif ext == ".vtp":
        if a.time is not None:
            raise Fail("--time applies to a .pvd series; a .vtp is one snapshot")
        r = pv.XMLPolyDataReader(FileName=[a.input])
        r.UpdatePipeline()
        tv = array(r.FieldData, "TimeValue")
        t = tv.GetRange()[0] if tv else None
    else:
        raise Fail(f"'{a.input}': expected a .vtp or .pvd file")
    if r.GetDataInformation().GetNumberOfPoints() == 0:
        raise Fail(f"'{a.input}': no particles read (not a fibersph-vtk file?)")
    return r, t


def spacing(pv, a, src):
    """--dp, else run.json's constants.dp (fibersph writes it beside vtk/), else measured."""
    if a.dp:
        return a.dp
    run = os.path.join(os.path.dirname(os.path.abspath(a.input)), os.pardir, "run.json")
    try:
        with open(run) as f:
            return float(json.load(f)["constants"]["dp"])
    except (OSError, ValueError, KeyError, TypeError):
        pass
    from paraview import servermanager
    from vtkmodules.vtkCommonDataModel import vtkStaticPointLocator
    from vtkmodules.vtkCommonCore import vtkIdList
    data = servermanager.Fetch(pv.PassArrays(Input=src, PointDataArrays=[]))  # points only
    n = data.GetNumberOfPoints()
    if n < 2:
        raise Fail("cannot measure the particle spacing of fewer than 2 particles: give --dp")
    loc = vtkStaticPointLocator()
    loc.SetDataSet(data)
    loc.BuildLocator()
    ids, d = vtkIdList(), []
    for i in range(0, n, max(1, n // 500)):  # a sample is enough for the median
        x = data.GetPoint(i)
        loc.FindClosestNPoints(2, x, ids)
        d.append(math.dist(x, data.GetPoint(ids.GetId(1))))
    d = sorted(v for v in d if v > 0)
    if not d:
        raise Fail("all particles coincide: give --dp")
    return d[len(d) // 2]


def color_source(pv, src, spec):
    """A Calculator holding the 1-component colour values, and their title."""
    name, _, comp = spec.partition(":")
    info = array(src.PointData, name)
    if info is None:
        names = sorted(k for k in src.PointData.keys() if not k.startswith("fsph_"))
        raise Fail(f"no point array '{name}' (arrays: {', '.join(names)})")
    nc = info.GetNumberOfComponents()
    if comp:
        if not comp.isdigit() or int(comp) >= nc:
            raise Fail(f"--color {spec}: '{name}' has components 0..{nc - 1}")
        suffix = "XYZ"[int(comp)] if nc == 3 else comp  # the Calculator's component names
        expr, title = f"{name}_{suffix}", f"{name} ({comp})"
    else:
        expr, title = (name, name) if nc == 1 else (f"mag({name})", f"{name} magnitude")
    calc = pv.Calculator(Input=src, ResultArrayName="fsph_color", Function=expr)
    return calc, title


def pipeline(pv, a, reader, t):
    """The particles to draw, after --fluid-only, --clip, --every and (ellipsoids) the fibre test."""
    src = reader
    if a.glyph == "ellipsoid":
        info = array(src.PointData, a.tensor)
        if info is None or info.GetNumberOfComponents() != 9:
            raise Fail(f"no 9-component point array '{a.tensor}' in '{a.input}' "
                       "(a run without fibres, or not converted by fibersph-vtk?)")
    if a.fluid_only:
        if array(src.PointData, "fluid") is None:
            raise Fail("--fluid-only: no point array 'fluid'")
        src = pv.Threshold(Input=src, Scalars=["POINTS", "fluid"],
                           LowerThreshold=0.5, UpperThreshold=1.5)
    if a.clip:
        src = pv.Clip(Input=src, ClipType="Box", Exact=1, Invert=1)
        x0, x1, y0, y1, z0, z1 = a.clip
        src.ClipType.Position, src.ClipType.Length = [x0, y0, z0], [x1 - x0, y1 - y0, z1 - z0]
    if a.every > 1:
        src = pv.MaskPoints(Input=src, OnRatio=a.every, MaximumNumberofPoints=2**31 - 1,
                            GenerateVertices=1, SingleVertexPerCell=1)
    if a.glyph == "ellipsoid":  # trace 0: a particle without fibres (wall, fibre-less mk)
        tr = pv.Calculator(Input=src, ResultArrayName="fsph_trace",
                           Function=f"{a.tensor}_0+{a.tensor}_4+{a.tensor}_8")
        src = pv.Threshold(Input=tr, Scalars=["POINTS", "fsph_trace"],
                           LowerThreshold=1e-9, UpperThreshold=1e30)
    src.UpdatePipeline(t) if t is not None else src.UpdatePipeline()
    n = src.GetDataInformation().GetNumberOfPoints()
    if n == 0:
        raise Fail("nothing to draw: no particle left after --fluid-only / --clip / --every"
                   + (f" with a non-zero '{a.tensor}' tensor" if a.glyph == "ellipsoid" else ""))
    if a.glyph == "ellipsoid" and a.thicken > 0:  # aligned fibres: two eigenvalues near 0, invisible
        src = pv.PythonCalculator(Input=src, ArrayName="fsph_tensor",
                                  Expression=f"{a.tensor} + {a.thicken!r} * numpy.eye(3)")
    if a.glyph == "ellipsoid" and n > 300000:
        print(f"note: {n} ellipsoids; --every N draws fewer", file=sys.stderr)
    return src, n


def draw(pv, a, view, calc, title, dp, t):
    """Shows calc in view: ellipsoids or spheres, colour map, bar, time label, camera."""
    view.ViewSize = list(a.size)
    view.OrientationAxesVisibility = 0 if a.no_axes else 1
    view.OrientationAxesLabelColor = [0, 0, 0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    if t is not None:
        view.ViewTime = t
    if a.glyph == "ellipsoid":
        tensor = "fsph_tensor" if a.thicken > 0 else a.tensor
        shown = pv.TensorGlyph(Input=calc, GlyphType="Sphere", Tensors=["POINTS", tensor],
                               Scalars=["POINTS", "fsph_color"], ExtractEigenvalues=1, ColorGlyphs=1,
                               ScaleFactor=a.glyph_scale or 0.9 * dp * a.every ** (1 / 3))
        shown.GlyphType.ThetaResolution = a.resolution
        shown.GlyphType.PhiResolution = max(4, a.resolution // 2)
        disp = pv.Show(shown, view)
        disp.Representation = "Surface"
    else:
        shown = calc
        disp = pv.Show(shown, view)
        disp.SetRepresentationType("Point Gaussian")
        disp.ShaderPreset = "Sphere"
        disp.GaussianRadius = a.point_radius or 0.5 * dp
    pv.ColorBy(disp, ("POINTS", "fsph_color"))
    lut = pv.GetColorTransferFunction("fsph_color")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lo, hi = a.range or calc.PointData["fsph_color"].GetRange()
    lut.RescaleTransferFunction(lo, hi if hi > lo else lo + 1e-12)
    bar = pv.GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle = title, ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.RangeLabelFormat = "%-#.3g"
    bar.Visibility = 0 if a.no_scalar_bar else 1
    if t is not None and not a.no_time:
        ld = pv.Show(pv.Text(Text=f"t = {t:.4g} s"), view)
        ld.Color, ld.WindowLocation, ld.FontSize = [0, 0, 0], "Upper Left Corner", 14

    pv.Render(view)  # the first Render resets the camera: place it after
    place_camera(view, a, shown.GetDataInformation().GetBounds(),
                 0 if a.glyph == "ellipsoid" else disp.GaussianRadius)  # sphere bounds: centres only
    pv.Render(view)
    if not pv.SaveScreenshot(a.output, view, ImageResolution=list(a.size)):
        raise Fail(f"cannot write '{a.output}'")


def cross(u, v):
    return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]


def unit(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def place_camera(view, a, b, pad):
    """Parallel projection fitting the bounds b (+ pad), leaving the right edge to the scalar bar."""
    b = [b[i] + (pad if i % 2 else -pad) for i in range(6)]
    d, up = unit(VIEWS[a.view][0]), VIEWS[a.view][1]
    right = unit(cross(up, d))
    upn = cross(d, right)
    corners = [(x, y, z) for x in b[0:2] for y in b[2:4] for z in b[4:6]]
    c = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    w = max(abs(sum((p[i] - c[i]) * right[i] for i in range(3))) for p in corners)
    h = max(abs(sum((p[i] - c[i]) * upn[i] for i in range(3))) for p in corners)
    aspect = a.size[0] / a.size[1]
    fw = 0.96 if a.no_scalar_bar else 0.84  # image width for the data, from 2 % on the left
    scale = max(h / 0.92, w / (aspect * fw), 1e-12)  # half the image height, in metres
    shift = (0.5 - (0.02 + fw / 2)) * 2 * aspect * scale
    focal = [c[i] + shift * right[i] for i in range(3)]
    size = max(b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-9)
    view.CameraFocalPoint = focal
    view.CameraPosition = [focal[i] + 10 * size * d[i] for i in range(3)]
    view.CameraViewUp = list(upn)
    view.CameraParallelProjection = 1
    view.CameraParallelScale = scale


def render(a):
    out_dir = os.path.dirname(os.path.abspath(a.output))
    if not os.path.isdir(out_dir):
        raise Fail(f"'{out_dir}': no such folder for the PNG")
    import paraview.simple as pv
    reader, t = open_input(pv, a)
    src, n = pipeline(pv, a, reader, t)
    dp = spacing(pv, a, reader)
    calc, title = color_source(pv, src, a.color)
    view = pv.CreateView("RenderView")
    try:
        draw(pv, a, view, calc, title, dp, t)
    finally:
        pv.Delete(view)  # else Debian's X build fails at exit (GLXBadContext, status 1)
    what = f"{n} ellipsoids" if a.glyph == "ellipsoid" else f"{n} particles"
    n_in = reader.GetDataInformation().GetNumberOfPoints()
    when = f", t = {t:.6g} s" if t is not None else ""
    print(f"{a.output}: {what} of {n_in} particles{when}, dp {dp:.4g}, {a.view} view, colour {title}")


def with_display(prog, a, draw_png):
    """draw_png(a) with an X display (a private Xvfb where none is set); exit status 0, or 1
    with a one-line message for a Fail."""
    xvfb = None
    try:
        xvfb = start_xvfb(a)
        draw_png(a)
    except Fail as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return 1
    finally:
        if xvfb:
            xvfb.terminate()
            xvfb.wait()
    return 0


def main(argv):
    return with_display("fibersph_render_orient", parse_args(argv), render)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
