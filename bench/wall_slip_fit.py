#!/usr/bin/env python3
"""Slip of a steady Poiseuille run (bench/wall_slip_study.sh): the layer means of u_x fitted by
u(z) = A - g/(2 nu) (z - 0.5 mm)^2 (the curvature fixed by the body force), walls' first particle
layers at z = 0 and 1 mm. Prints dp,gap/dp,factor,steps,u_centre,u_wall,b,b/dp,fit_rms/u_centre where
u_wall is the fit at the wall layers' plane and b = u_wall / |du/dz| there (Navier slip length).
    wall_slip_fit.py RUN FACTOR [--g 1e-4 --nu 1e-6]
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tools"))
from fibersph_snapshot import list_snapshots, read_snapshot  # noqa: E402

GAP = 0.001


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("factor")
    ap.add_argument("--g", type=float, default=1e-4)
    ap.add_argument("--nu", type=float, default=1e-6)
    a = ap.parse_args()
    s = read_snapshot(list_snapshots(a.run)[-1])
    dp = float(s.attributes["dp"])
    f = s.fields["kind"] == 2
    z, u = s.fields["pos"][f, 2], s.fields["vel"][f, 0].astype(float)
    layer = np.rint(z / dp).astype(int)
    ks = np.unique(layer)
    zl = np.array([z[layer == k].mean() for k in ks])
    ul = np.array([u[layer == k].mean() for k in ks])
    shape = a.g / (2 * a.nu) * (zl - GAP / 2) ** 2
    A = float(np.mean(ul + shape))  # least squares for A with the curvature fixed
    fit = A - shape
    u_wall = A - a.g / (2 * a.nu) * (GAP / 2) ** 2
    b = u_wall / (a.g * (GAP / 2) / a.nu)
    steps = json.load(open(os.path.join(a.run, "run.json")))["steps"]
    rms = float(np.sqrt(np.mean((ul - fit) ** 2)) / A)
    print(f"{dp:g},{GAP / dp:g},{a.factor},{steps},{A:.6e},{u_wall:.4e},{b:.4e},{b / dp:.3f},{rms:.2e}")


if __name__ == "__main__":
    main()
