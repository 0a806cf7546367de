#!/usr/bin/env python3
"""Steady state of the SPH Bingham Poiseuille equations on one snapshot's frozen particle positions
(bench/results/bingham_poiseuille_study.md, 2026-12-14): Picard iterations of
    sum_b m_b mu_ab fac_ab r^2/(r^2 + eta^2) (u_a - u_b) / (rho_a rho_b) = -f,   walls u = 0,
the laminar operator of src_common/physics/viscous_operator.h (cubic kernel, wall pairs 2 mu_a),
mu_a from the Papanastasiou law of a shear rate. Reproduces a run's plug and half-width from its
snapshot in about a minute, so that one ingredient can be changed at a time.

    poiseuille_frozen.py SNAPSHOT [--shear corr|raw|analytic] [--mean harmonic|arithmetic|geometric]
                         [--snap-rows]      (rows moved to z = k dp exactly)
                         [--first-moment]   (the operator's first-moment error removed)
Prints plug velocity, half-width (the validation test's parabola fit) and RMS in % of Bingham.
"""
import argparse
import json
import os
import sys

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spl
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tools"))
from fibersph_snapshot import read_snapshot  # noqa: E402

H, RHO0, F, TAU_Y, MU, M = 0.005, 1000.0, 10.0, 25.0, 1.0, 100.0


def fac(r, h):  # cubic spline (dW/dr)/r, 2-D
    q = r / h
    d = np.where(q < 1, -3 * q + 2.25 * q * q, -0.75 * (2 - q) ** 2)
    return np.where(q < 2, 10 / (7 * np.pi * h * h) / h * d / r, 0.0)


def mu_app(g):
    x = M * g
    return MU + TAU_Y * np.where(x < 1e-4, M * (1 - x / 2), -np.expm1(-x) / np.maximum(g, 1e-300))


def first_moment_term(a, b, fi, idx, fl, ff, dx, dz, r2, h, vol, mass, rho, fw, mu):
    """grad(u)_a . m_a as a matrix, m_a = sum_b m_b 2 mu_a fac w (x_b - x_a) / (rho_a rho_b): the
    operator's zeroth-order error where the neighbours are not symmetric about a (it is zero on a
    regular lattice); grad(u) the corrected gradient (fluid neighbours). Not symmetric: a test only."""
    n = len(fl)
    m = np.zeros((n, 2))
    bm = np.zeros((n, 2, 2))
    fk = fac(np.sqrt(r2), h)
    for i, j, sg in ((a, b, 1.0), (b, a, -1.0)):
        cg = mass / (rho[a] * rho[b]) * fw * 2 * mu[i]
        gw = np.c_[sg * fk * dx, sg * fk * dz]
        for c in range(2):
            np.add.at(m[:, c], i, -sg * cg * np.c_[dx, dz][:, c])
            for r in range(2):
                np.add.at(bm[:, r, c], i[ff], (vol[j] * -sg * np.c_[dx, dz][:, r] * gw[:, c])[ff])
    bm[~fl] = np.eye(2)
    bi = np.linalg.inv(bm)
    rows, cols, vals = [], [], []
    for i, j, sg in ((a, b, 1.0), (b, a, -1.0)):
        gc = np.einsum("nj,njk->nk", np.c_[sg * fk * dx, sg * fk * dz], bi[i])
        wgt = vol[j] * (gc * m[i]).sum(axis=1)
        sel = ff
        rows += [idx[i[sel]], idx[i[sel]]]
        cols += [idx[j[sel]], idx[i[sel]]]
        vals += [wgt[sel], -wgt[sel]]
    return sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(len(fi),) * 2)


def solve(s, h, shear="corr", mean="harmonic", snap_rows=False, first_moment=False, iters=60):
    pos, kind, rho = s.fields["pos"].copy(), s.fields["kind"], s.fields["rho"].astype(float)
    fl = kind == 2
    dp = float(s.attributes["dp"])
    if snap_rows:
        pos[fl, 2] = np.rint(pos[fl, 2] / dp) * dp
    x, z, wl = pos[:, 0], pos[:, 2], ~fl
    lx = (wl & (np.abs(z - z[wl].min()) < 0.1 * dp)).sum() * dp  # periodic length: one wall row
    xm = np.mod(x - x[wl].min(), lx)
    a, b = cKDTree(np.c_[xm, z - z.min()], boxsize=[lx, 1e9]).query_pairs(2 * h, output_type="ndarray").T
    keep = fl[a] | fl[b]
    a, b = a[keep], b[keep]
    dx = xm[a] - xm[b]
    dx -= lx * np.rint(dx / lx)
    dz = z[a] - z[b]
    r2 = dx * dx + dz * dz
    fw = fac(np.sqrt(r2), h) * r2 / (r2 + 0.01 * h * h)
    mass, n, ff = RHO0 * dp * dp, len(x), fl[a] & fl[b]
    vol = mass / rho

    def gdot(u):
        if shear == "analytic":
            return np.maximum(RHO0 * F * np.abs(z - H) - TAU_Y, 0) / MU
        use = ff if shear == "corr" else np.ones(len(a), bool)
        g, bm = np.zeros((n, 2)), np.zeros((n, 2, 2))
        fk = fac(np.sqrt(r2), h)
        for i, j, sg in ((a, b, 1.0), (b, a, -1.0)):
            gw = np.c_[sg * fk * dx, sg * fk * dz]
            for c in range(2):
                np.add.at(g[:, c], i[use], (vol[j] * (u[j] - u[i]) * gw[:, c])[use])
                for r in range(2):
                    np.add.at(bm[:, r, c], i[use], (vol[j] * -sg * np.c_[dx, dz][:, r] * gw[:, c])[use])
        if shear == "corr":  # L <- L B^-1, fluid neighbours only
            bm[~fl] = np.eye(2)
            g = np.einsum("nj,njk->nk", g, np.linalg.inv(bm))
        return np.sqrt(4 / 3 * g[:, 0] ** 2 + g[:, 1] ** 2)  # u = u(x, z) along x: sqrt(2 Ds:Ds)

    fi = np.where(fl)[0]
    idx = -np.ones(n, int)
    idx[fi] = np.arange(len(fi))
    yc, y0 = np.abs(z - H), TAU_Y / (RHO0 * F)
    up = RHO0 * F * (H - y0) ** 2 / (2 * MU)
    u = np.where(fl, np.where(yc < y0, up, RHO0 * F * (H * H - yc * yc) / (2 * MU) - TAU_Y * (H - yc) / MU), 0.0)
    for it in range(iters):
        mu = mu_app(gdot(u))
        if mean == "harmonic":
            mp = 4 * mu[a] * mu[b] / (mu[a] + mu[b])
        elif mean == "geometric":
            mp = 2 * np.sqrt(mu[a] * mu[b])
        else:
            mp = mu[a] + mu[b]
        mp = np.where(ff, mp, np.where(fl[a], 2 * mu[a], 2 * mu[b]))
        c = mass / (rho[a] * rho[b]) * fw * mp
        diag = np.zeros(len(fi))
        rows, cols, vals = [], [], []
        for i, j in ((a, b), (b, a)):
            mi = fl[i]
            np.add.at(diag, idx[i[mi]], c[mi])
            mj = mi & fl[j]
            rows.append(idx[i[mj]]), cols.append(idx[j[mj]]), vals.append(-c[mj])
        mat = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                            shape=(len(fi),) * 2) + sp.diags(diag)
        if first_moment:
            mat = mat + first_moment_term(a, b, fi, idx, fl, ff, dx, dz, r2, h, vol, mass, rho, fw, mu)
        new = spl.spsolve(mat.tocsc(), np.full(len(fi), -F))
        du = np.abs(new - u[fi]).max() / up
        u[fi] = 0.5 * (u[fi] + new) if it < 10 else new  # damped start: the viscosity contrast is 2500
        if du < 1e-9:
            break
    lay = np.rint(z / dp).astype(int)
    ks = np.unique(lay[fl])
    ab = np.abs(ks * dp - H)
    ul = np.array([u[fl & (lay == k)].mean() for k in ks])
    fit = (ab > 1.3 * y0) & (ab < H - 1.5 * dp)
    cf = np.polyfit(ab[fit], ul[fit], 2)
    ub = np.where(ab < y0, up, RHO0 * F * (H * H - ab * ab) / (2 * MU) - TAU_Y * (H - ab) / MU)
    return (100 * (ul[ab < 0.5 * y0].mean() / up - 1), 100 * (-cf[1] / (2 * cf[0]) / y0 - 1),
            100 * np.sqrt(np.mean((ul - ub) ** 2)) / up, du)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("snapshot")
    ap.add_argument("--shear", default="corr", choices=["corr", "raw", "analytic"])
    ap.add_argument("--mean", default="harmonic", choices=["harmonic", "arithmetic", "geometric"])
    ap.add_argument("--snap-rows", action="store_true")
    ap.add_argument("--first-moment", action="store_true", help="add the operator's first-moment correction")
    a = ap.parse_args()
    s = read_snapshot(a.snapshot)
    # h in full precision from the run's run.json (the snapshot attribute is rounded)
    with open(os.path.join(os.path.dirname(os.path.abspath(a.snapshot)), "run.json")) as f:
        h = json.load(f)["constants"]["h"]
    plug, width, rms, du = solve(s, h, a.shear, a.mean, a.snap_rows, a.first_moment)
    print(f"t={s.time:.4f} shear={a.shear} mean={a.mean} snap_rows={int(a.snap_rows)} "
          f"first_moment={int(a.first_moment)}: plug {plug:+.2f} %, "
          f"half-width {width:+.2f} %, RMS {rms:.2f} % (last Picard change {du:.1e} of u_p)")


if __name__ == "__main__":
    main()
