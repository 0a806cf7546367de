#!/usr/bin/env python3
"""The shape of a slump at rest against the thin-layer statics behind Roussel & Coussot's relation.

A thin yield-stress layer at rest has a base shear stress rho g h |dh/dr| of at most tau_y; the
relation is the shape with equality everywhere, h(r)^2 = 2 tau_y (R - r) / (rho g). So h^2 against
r is a line whose slope gives the base stress the pile actually holds:
tau_eff = -(rho g / 2) d(h^2)/dr, fitted to the cumulative volume inside r (no binning noise).
tau_eff = tau_y: the pile stopped at the yield limit (a spread beyond the relation's R then comes
from elsewhere: edge, volume, measure); tau_eff < tau_y: it stopped flatter than it could stand
(it arrived with momentum, or slid), and R > R_rc follows.

h(r) is the fluid volume per annulus (particles' mass / rho0) over the annulus' area, so the
wall's offset does not enter. Particles in or on the lifted mould (at or above its lowest point)
are left out, as in fibersph-measure spread.
usage: slump_profile.py OUTDIR [--bin DR_IN_DP] [--fit LO HI] [--save F.npz]   (LO, HI: fit range as fractions of the edge radius)
Prints the profile, the fit and tau_eff / tau_y."""
import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tools"))
from fibersph_snapshot import KIND_FLUID, KIND_MOVING, list_snapshots, read_snapshot  # noqa: E402
import slump_relation as relation  # noqa: E402


def profile(out, bin_dp=2.0, fit=(0.1, 0.8)):
    j = json.load(open(os.path.join(out, "run.json")))
    c = j["constants"]
    tau = j["rheology"]["phases"][0]["yield_stress_pa"]
    rho, dp, vol = c["rho0"], c["dp"], c["massfluid"] / c["rho0"]
    g = relation.G
    s = read_snapshot(list_snapshots(out)[-1])
    pos, kind = s.fields["pos"].astype(float), s.fields["kind"]
    moving = pos[kind == KIND_MOVING]
    rim = moving[:, 2].min() if len(moving) else math.inf
    p = pos[(kind == KIND_FLUID) & (pos[:, 2] < rim)]
    cx, cy = p[:, 0].mean(), p[:, 1].mean()
    r = np.hypot(p[:, 0] - cx, p[:, 1] - cy)
    omega = len(p) * vol
    r_rc = relation.radius(rho, tau, omega)
    dr = bin_dp * dp
    edges = np.arange(0, r.max() + dr, dr)
    counts, _ = np.histogram(r, edges)
    mid = 0.5 * (edges[1:] + edges[:-1])
    h = counts * vol / (math.pi * (edges[1:] ** 2 - edges[:-1] ** 2))
    # The edge: where the layer, once above one particle, falls below half a particle.
    thick = np.nonzero(h >= 0.5 * dp)[0]
    r_edge = edges[thick[-1] + 1] if len(thick) else float("nan")
    # Fit the thin-layer shape to the cumulative volume V(r) inside radius r (no binning noise):
    # V(r) = 2 pi sqrt(a) [2/3 R (R^1.5 - (R-r)^1.5) - 2/5 (R^2.5 - (R-r)^2.5)], a = 2 tau / (rho g),
    # linear in sqrt(a) for a given R; R by a scan. Over the fit range only (the edge is left out).
    rs = np.sort(r)
    vcum = (np.arange(len(rs)) + 1) * vol
    sel = (rs >= fit[0] * r_edge) & (rs <= fit[1] * r_edge)
    x, y = rs[sel], vcum[sel]
    def fit_at(big_r):
        u = big_r - x
        basis = 2 * math.pi * (2 / 3 * big_r * (big_r ** 1.5 - u ** 1.5) - 0.4 * (big_r ** 2.5 - u ** 2.5))
        sa = float(basis @ y / (basis @ basis))
        return float(((sa * basis - y) ** 2).sum()), big_r, sa

    lo, hi = x.max() * 1.001, 3 * r_edge
    for _ in range(3):  # a scan, then two finer ones around its best
        grid = np.linspace(lo, hi, 200)
        best = min((fit_at(b) for b in grid), key=lambda t: t[0])
        step = grid[1] - grid[0]
        lo, hi = max(x.max() * 1.001, best[1] - 2 * step), best[1] + 2 * step
    _, r_line, sa = best
    tau_eff = sa ** 2 * rho * g / 2
    return dict(pos=p, t=s.time, dp=dp, particles=len(p), omega=omega, tau=tau, r_rc=r_rc,
                h0_rc=relation.centre_height(rho, tau, r_rc), r_edge=r_edge, tau_eff=tau_eff,
                r_line=r_line, h_centre=h[:2].mean(), mid=mid, h=h, rho=rho, g=g)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--bin", type=float, default=2.0, help="annulus width in dp")
    ap.add_argument("--save", help="also write the fluid's positions on the plate (float32) and the profile to this .npz")
    ap.add_argument("--fit", type=float, nargs=2, default=(0.1, 0.8), help="fit range, fractions of the edge radius")
    a = ap.parse_args()
    q = profile(a.out, a.bin, tuple(a.fit))
    if a.save:
        np.savez_compressed(a.save, pos=q["pos"].astype(np.float32), r=q["mid"], h=q["h"], t=q["t"], dp=q["dp"])
    rc = lambda x: math.sqrt(max(0.0, 2 * q["tau"] * (q["r_rc"] - x) / (q["rho"] * q["g"])))
    print(f"# {a.out}: t {q['t']:.3f} s, dp {q['dp']}, {q['particles']} fluid particles on the plate, "
          f"Omega {q['omega'] * 1e3:.3f} L")
    print("r_m,h_m,h_relation_m")
    for x, y in zip(q["mid"], q["h"]):
        print(f"{x:.4f},{y:.5f},{rc(x):.5f}")
    print(f"# relation: R {q['r_rc']:.4f} m, h0 {q['h0_rc']:.4f} m; measured: edge {q['r_edge']:.4f} m "
          f"({100 * (q['r_edge'] / q['r_rc'] - 1):+.1f} %), centre h {q['h_centre']:.4f} m")
    print(f"# thin-layer shape fitted over {a.fit[0]:g}-{a.fit[1]:g} of the edge radius: base stress tau_eff "
          f"{q['tau_eff']:.1f} Pa = {q['tau_eff'] / q['tau']:.3f} tau_y, its h reaches 0 at {q['r_line']:.4f} m")


if __name__ == "__main__":
    main()
