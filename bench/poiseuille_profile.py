#!/usr/bin/env python3
"""Layer profile of a Bingham Poiseuille run (xml_cases/bingham_poiseuille2d_Def.xml geometry:
plates at z = 0 and 2H = 1 cm, flow along x) from its last snapshot, against the analytic Bingham
solution (PHYSICS.md section 4), and against another run when given.

    poiseuille_profile.py RUN [REFERENCE_RUN] [--time T | --since T] [--tau-y 25 --mu 1 --g 10]
Prints: plug velocity (centre layers |y| < y0/2), its error against the analytic one, and with a
reference run the plug velocity difference and the RMS of the layer-profile difference, both in
percent of the reference plug velocity.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tools"))
from fibersph_snapshot import list_snapshots, read_snapshot  # noqa: E402

H = 0.005


def layers(s):
    kind, pos, vel = s.fields["kind"], s.fields["pos"], s.fields["vel"]
    dp = float(s.attributes["dp"])
    f = kind == 2
    layer = np.rint(pos[f, 2] / dp).astype(int)
    ks = np.unique(layer)
    return ks * dp - H, np.array([vel[f, 0][layer == k].mean() for k in ks])


def profile(run, time=None, since=None):
    """Layer profile of the snapshot nearest `time` (default the last), or the mean of the
    profiles of every snapshot with t >= since (the rows slide: an instantaneous profile carries
    the lattice's phase, bench/results/bingham_poiseuille_study.md)."""
    snaps = [read_snapshot(f) for f in list_snapshots(run)]
    if since is not None:
        sel = [s for s in snaps if s.time >= since - 1e-9]
        ys, us = zip(*(layers(s) for s in sel))
        return sel[-1].time, ys[0], np.mean(us, axis=0)
    s = snaps[-1] if time is None else min(snaps, key=lambda x: abs(x.time - time))
    y, u = layers(s)
    return s.time, y, u


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("ref", nargs="?")
    ap.add_argument("--time", type=float, help="snapshot nearest this time (default: the last)")
    ap.add_argument("--since", type=float, help="average the profiles of the snapshots from this time on")
    ap.add_argument("--tau-y", type=float, default=25.0)
    ap.add_argument("--mu", type=float, default=1.0)
    ap.add_argument("--g", type=float, default=10.0)
    a = ap.parse_args()
    G = 1000 * a.g
    y0 = a.tau_y / G
    up = G * (H - y0) ** 2 / (2 * a.mu)
    t, y, u = profile(a.run, a.time, a.since)
    plug = np.abs(y) < 0.5 * y0
    uc = u[plug].mean()
    print(f"run {a.run}: t={t:.4f} s, plug velocity {uc * 1e3:.4f} mm/s, analytic {up * 1e3:.4f} mm/s "
          f"({100 * (uc / up - 1):+.2f} %)")
    # As the validation test measures it: the yield surface where du/d|y| = 0 of a parabola fitted to
    # the sheared layers (1.3 y0 < |y| < H - 1.5 dp), and the layer RMS against the Bingham profile.
    dp = y[1] - y[0]
    ab = np.abs(y)
    fit = (ab > 1.3 * y0) & (ab < H - 1.5 * dp)
    c = np.polyfit(ab[fit], u[fit], 2)
    y0s = -c[1] / (2 * c[0])
    ub = np.where(ab < y0, up, G * (H * H - ab * ab) / (2 * a.mu) - a.tau_y * (H - ab) / a.mu)
    rms_an = np.sqrt(np.mean((u - ub) ** 2)) / up
    print(f"STUDY,{dp:.6g},{t:.4f},{100 * (uc / up - 1):.2f},{100 * (y0s / y0 - 1):.2f},{100 * rms_an:.2f},{fit.sum()}")
    if a.ref:
        tr, yr, ur = profile(a.ref, a.time, a.since)
        if len(yr) != len(y) or np.max(np.abs(yr - y)) > 1e-9:
            sys.exit("runs have different layers")
        ucr = ur[plug].mean()
        rms = np.sqrt(np.mean((u - ur) ** 2)) / ucr
        print(f"reference {a.ref}: t={tr:.4f} s, plug velocity {ucr * 1e3:.4f} mm/s; run - reference: plug "
              f"{100 * (uc / ucr - 1):+.3f} %, RMS profile difference {100 * rms:.3f} % of the reference plug velocity")
        print(f"CSV,{uc:.6e},{ucr:.6e},{100 * (uc / ucr - 1):.4f},{100 * rms:.4f},{100 * (uc / up - 1):.3f},{100 * (ucr / up - 1):.3f}")


if __name__ == "__main__":
    main()
