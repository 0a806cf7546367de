"""End-to-end test of tools/fibersph_render_orient.py and tools/fibersph_plot_front.py: a short fibre
run, fibersph-vtk, pvpython renders and plots, then the PNGs are decoded (zlib only) and checked for
size and for what was drawn."""
import argparse
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

W, H = 480, 360
failures = []


def check(ok, msg):
    print(("ok   " if ok else "FAIL ") + msg)
    if not ok:
        failures.append(msg)


def run(cmd, expect_rc=0):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    if p.returncode != expect_rc:
        sys.exit(f"FAIL {' '.join(cmd)}: exit {p.returncode} (expected {expect_rc})\n{p.stdout}{p.stderr}")
    return p


def read_png(path):
    """(width, height, rows of RGB tuples) of an 8-bit RGB/RGBA PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, hdr = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            hdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    w, h, depth, ctype, _, _, interlace = hdr
    if depth != 8 or ctype not in (2, 6) or interlace:
        raise ValueError(f"{path}: PNG depth {depth} colour type {ctype} interlace {interlace} not handled")
    bpp = 3 if ctype == 2 else 4
    raw, stride = zlib.decompress(idat), w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        ftype, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):  # PNG filters: None, Sub, Up, Average, Paeth
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if ftype == 1:
                line[i] = (line[i] + a) & 255
            elif ftype == 2:
                line[i] = (line[i] + b) & 255
            elif ftype == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ftype == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[i:i + 3]) for i in range(0, stride, bpp)])
        prev = line
    return w, h, rows


def stats(path):
    """Size, fraction of pixels unlike the background (the corner pixel), distinct colours."""
    w, h, rows = read_png(path)
    bg = rows[0][0]
    drawn = sum(px != bg for row in rows for px in row)
    return w, h, rows, drawn / (w * h), len({px for row in rows for px in row}), bg


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pvpython", default="")
    ap.add_argument("--bin", required=True)
    ap.add_argument("--source", required=True)
    a = ap.parse_args()
    if not a.pvpython or not os.path.exists(a.pvpython):
        sys.exit("FAIL pvpython not installed (scripts/install_deps.sh installs paraview)")
    script = os.path.join(a.source, "tools", "fibersph_render_orient.py")
    work = tempfile.mkdtemp(prefix="fsph_render_")
    out, vtk = os.path.join(work, "run"), os.path.join(work, "run", "vtk")
    run([os.path.join(a.bin, "fibersph"), os.path.join(a.source, "xml_cases", "fibre_shear2d_Def.xml"), out,
         "-cpu", "--max-steps", "60", "--tout", "0.01"])
    run([os.path.join(a.bin, "fibersph-vtk"), out])
    render = [a.pvpython, script]
    bare = ["--size", str(W), str(H), "--no-scalar-bar", "--no-time", "--no-axes"]

    # Ellipsoids alone on the background: they must cover part of the image in many shades.
    ell = os.path.join(work, "ellipsoids.png")
    run(render + [os.path.join(vtk, "series.pvd"), ell, "--time", "0.02"] + bare)
    w, h, rows_e, frac, ncol, bg = stats(ell)
    check((w, h) == (W, H), f"ellipsoid PNG is {w}x{h} (asked {W}x{H})")
    check(bg == (255, 255, 255), f"background {bg} is white")
    check(frac > 0.01, f"ellipsoids cover {100 * frac:.1f} % of the image (> 1 %)")
    check(ncol > 20, f"ellipsoid render has {ncol} colours (> 20: shaded, colour-mapped)")

    # The same particles as spheres: a different picture, so the glyphs above were drawn.
    pts = os.path.join(work, "points.png")
    run(render + [os.path.join(vtk, "series.pvd"), pts, "--time", "0.02", "--glyph", "none"] + bare)
    _, _, rows_p, frac_p, _, _ = stats(pts)
    differ = sum(pe != pp for re, rp in zip(rows_e, rows_p) for pe, pp in zip(re, rp)) / (W * H)
    check(frac_p > 0.03, f"spheres cover {100 * frac_p:.1f} % of the image")
    check(differ > 0.03, f"ellipsoid and sphere renders differ in {100 * differ:.1f} % of pixels (> 3 %)")

    # Defaults (scalar bar, time label, axes) from one .vtp, top view, colour by a vector.
    top = os.path.join(work, "top.png")
    vtp = os.path.join(vtk, "part_0002.vtp")
    run(render + [vtp, top, "--view", "top", "--size", "320", "200", "--color", "vel"])
    w, h, _, frac, ncol, _ = stats(top)
    check((w, h) == (320, 200) and frac > 0.01 and ncol > 20,
          f"top view {w}x{h}, {100 * frac:.1f} % drawn, {ncol} colours")

    # Subsampling and clipping (the lower half of the channel: the mk 0 fibres), iso view.
    iso = os.path.join(work, "iso.png")
    box = ["-1", "1", "-1", "1", "-1", "0.005"]
    p = run(render + [vtp, iso, "--view", "iso", "--every", "2", "--clip"] + box + bare)
    w, h, _, frac, _, _ = stats(iso)
    kept = int(p.stdout.split(": ")[1].split()[0])  # "FILE: N ellipsoids of ..."
    check(25 < kept < 60 and frac > 0.01, f"iso view, every 2nd of the 84 fibre particles in the box: {kept}")

    # Errors: a clear message and status 1, no traceback.
    for args, words in (([vtp, top, "--color", "nope"], "no point array 'nope'"),
                        ([os.path.join(work, "none.vtp"), top], "no such file")):
        p = run(render + args, expect_rc=1)
        check(words in p.stderr and "Traceback" not in p.stderr,
              f"error names '{words}': {p.stderr.strip()[-120:]}")

    # tools/fibersph_plot_front.py: the curve in the first palette colour, the experiment's
    # level as a dashed line in the second; without --mark no pixel of the second colour.
    plot = [a.pvpython, os.path.join(a.source, "tools", "fibersph_plot_front.py")]
    front = os.path.join(work, "front.csv")
    with open(front, "w") as f:
        f.write("t,front,speed\n" + "".join(f"{0.05 * i},{0.15 + 0.3 * (1 - 0.9 ** i)},0\n" for i in range(13)))
    near = lambda px, c: all(abs(px[i] - c[i]) < 40 for i in range(3))
    blue, red = (31, 89, 191), (217, 26, 26)
    with_mark, no_mark = os.path.join(work, "front_mark.png"), os.path.join(work, "front.png")
    run(plot + [front, with_mark, "--mark", "0.6", "0.32", "experiment", "--size", str(W), str(H)])
    run(plot + [front, no_mark, "--size", str(W), str(H)])
    w, h, rows_m, _, _, _ = stats(with_mark)
    _, _, rows_n, _, _, _ = stats(no_mark)
    count = lambda rows, c: sum(near(px, c) for row in rows for px in row)
    check((w, h) == (W, H), f"front plot is {w}x{h}")
    check(count(rows_m, blue) > 200, f"front curve drawn: {count(rows_m, blue)} pixels of its colour")
    check(count(rows_m, red) > 100 and count(rows_n, red) == 0,
          f"experiment level drawn only when marked: {count(rows_m, red)} and {count(rows_n, red)} pixels")
    p = run(plot + [vtp, no_mark], expect_rc=1)
    check("not a front CSV" in p.stderr and "Traceback" not in p.stderr,
          f"plot of a non-CSV fails clearly: {p.stderr.strip()[-120:]}")

    if failures:
        sys.exit(f"{len(failures)} check(s) failed; images kept in {work}")
    shutil.rmtree(work)
    print("all render checks passed")


if __name__ == "__main__":
    main()
