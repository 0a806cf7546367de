"""Plots a flow front against time (the CSV of `fibersph-measure front`: t,front,speed) to a PNG
with ParaView's line chart, with measured values marked as dashed level lines (e.g. the L-box
experiment's 32 cm at about 0.6 s), so a run is compared with the experiment at a glance.

    pvpython tools/fibersph_plot_front.py OUT/front.csv front.png --mark 0.6 0.32 "experiment"

Several CSV files with the same snapshot times may be given (--label names each curve). Exit status: 0 plotted, 1 error, 2 usage.
"""
import argparse
import csv
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fibersph_render_orient import Fail, with_display  # noqa: E402

COLOURS = [(0.12, 0.35, 0.75), (0.85, 0.1, 0.1), (0.1, 0.6, 0.2), (0.9, 0.55, 0.0), (0.5, 0.2, 0.7)]


def parse_args(argv):
    p = argparse.ArgumentParser(prog="fibersph_plot_front.py", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv", nargs="+", help="front CSV files (columns t,front[,speed])")
    p.add_argument("output", help="PNG to write")
    p.add_argument("--label", action="append", default=[], help="curve name, once per CSV (default: file name)")
    p.add_argument("--mark", nargs=3, action="append", default=[], metavar=("T", "X", "LABEL"),
                   help="a measured value: time (s), front (m), legend text")
    p.add_argument("--size", type=int, nargs=2, metavar=("W", "H"), default=[1000, 640], help="pixels")
    p.add_argument("--title", default="flow front")
    a = p.parse_args(argv)
    if a.label and len(a.label) != len(a.csv):
        p.error("--label: once per CSV file")
    for m in a.mark:
        try:
            m[0], m[1] = float(m[0]), float(m[1])
        except ValueError:
            p.error("--mark: T and X are numbers")
    return a


def read_front(path):
    """(t, front) rows with a finite front; Fail on a file that is not a front CSV."""
    if not os.path.isfile(path):
        raise Fail(f"'{path}': no such file")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        if not rows or "t" not in rows[0] or "front" not in rows[0]:
            raise ValueError
        out = []
        for r in rows:
            t, x = float(r["t"]), float(r["front"])
            if math.isfinite(t) and math.isfinite(x):
                out.append((t, x))
    except (ValueError, TypeError, UnicodeDecodeError, csv.Error):
        raise Fail(f"'{path}': not a front CSV (columns t,front, as fibersph-measure front writes)") from None
    if not out:
        raise Fail(f"'{path}': no finite front values")
    return out


def plot(a):
    out_dir = os.path.dirname(os.path.abspath(a.output))
    if not os.path.isdir(out_dir):
        raise Fail(f"'{out_dir}': no such folder for the PNG")
    curves = [read_front(c) for c in a.csv]
    labels = a.label or [os.path.splitext(os.path.basename(c))[0] for c in a.csv]
    # One table, one chart representation: ParaView's chart drew neither a second
    # representation nor the points after a nan. So every curve shares the time column and a
    # mark is a dashed level line at its front value across the whole time range.
    times = [t for t, _ in curves[0]]
    for c, path in zip(curves[1:], a.csv[1:]):
        if [t for t, _ in c] != times:
            raise Fail(f"'{path}': other snapshot times than '{a.csv[0]}' (plot runs of equal TimeOut)")
    cols = [(lab, [x for _, x in c], False) for lab, c in zip(labels, curves)]
    cols += [(f"{m[2]} ({m[1]:g} m at {m[0]:g} s)", [m[1]] * len(times), True) for m in a.mark]
    names = [f"s{k}" for k in range(len(cols))]
    import paraview.simple as pv
    view = pv.CreateView("XYChartView")
    try:
        with tempfile.TemporaryDirectory(prefix="fsph_plot_") as tmp:
            view.ViewSize = list(a.size)
            view.ChartTitle = a.title
            view.LeftAxisTitle = "front position (m)"
            view.BottomAxisTitle = "time (s)"
            view.ShowLegend = 1
            f = os.path.join(tmp, "front.csv")
            with open(f, "w") as out:
                out.write("t," + ",".join(names) + "\n")
                for i, t in enumerate(times):
                    out.write(f"{t!r}," + ",".join(repr(c[1][i]) for c in cols) + "\n")
            xs = [x for c in cols for x in c[1]]
            for axis, v in (("Bottom", times), ("Left", xs)):
                lo, hi = min(v), max(v)
                pad = 0.05 * (hi - lo) if hi > lo else 0.05 * max(abs(hi), 1e-3)
                setattr(view, axis + "AxisUseCustomRange", 1)
                setattr(view, axis + "AxisRangeMinimum", lo - pad)
                setattr(view, axis + "AxisRangeMaximum", hi + pad)
            d = pv.Show(pv.CSVReader(FileName=[f]), view, "XYChartRepresentation")
            d.UseIndexForXAxis = 0
            d.XArrayName = "t"
            d.SeriesVisibility = names
            label, thick, style, colour = [], [], [], []
            for k, (lab, _, mark) in enumerate(cols):
                n = names[k]
                label += [n, lab]
                thick += [n, "2" if mark else "3"]
                style += [n, "2" if mark else "1"]  # dashed for marks
                colour += [n] + [str(c) for c in COLOURS[k % len(COLOURS)]]
            d.SeriesLabel, d.SeriesLineThickness, d.SeriesLineStyle, d.SeriesColor = label, thick, style, colour
            pv.SaveScreenshot(a.output, view, ImageResolution=list(a.size))
    finally:
        pv.Delete(view)  # else Debian's X build fails at exit (GLXBadContext)
    print(f"{a.output}: {len(curves)} front curve(s), {len(a.mark)} mark(s)")


def main(argv):
    return with_display("fibersph_plot_front", parse_args(argv), plot)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
