#!/usr/bin/python3
"""A finished 2-D (plane-strain) slump against the thin-layer stoppage on a no-slip base.

At rest with the base stress at yield, rho g h |dh/dx| = tau_y, so h^2 = k (L - |x|), k = 2 tau_y / (rho g),
and the area A = (4/3) sqrt(k) L^1.5: L_rc = (3 A / (4 sqrt(k)))^(2/3), h0 = sqrt(k L_rc).
L: half the extent of the fluid particles plus dp/2 (the mean of both sides' outermost particle).
A: fluid particles kept times massfluid / rho0.
h(x): fluid area per bin (about L_rc / 20 wide: narrower bins measure the particles' disorder, 2 dp bins gave
+-5 mm at dp 0.005) of |x - centroid| over the bin width (both sides folded), so the wall's offset does not enter; rms: RMS over the bins out to max(L, L_rc) of h - (bin mean of h_rc), over h0.
tau_eff: base stress of the thin-layer shape fitted (k and its end free) to the cumulative area
over 0.1-0.8 L, as bench/slump_profile.py does in 3-D; tau_eff = tau_y where the pile rests at yield.
usage: slump2d_profile.py OUTDIR LABEL | --header | --series OUTDIR | --profile OUTDIR"""
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tools"))
from fibersph_snapshot import KIND_FLUID, list_snapshots, read_snapshot  # noqa: E402
from slump_relation import G  # noqa: E402
HEADER = ("label,dp,particles,fluid,tau_y_pa,h0_over_L,stopped,t_end_s,ke_last_to_peak,rhoU2_over_tau_peak,steps,"
          "wall_s,cg_iter_per_step,L_left_m,L_right_m,L_m,L_filtered_m,L_rc_m,error_pct,h0_rc_m,h_centre_m,"
          "profile_rms,tau_eff_over_tau_y,vmax_end_mps,excluded")


def cum_fit(xs, vol, lo, hi):
    """Fits V(x) = sqrt(k) (2/3) (Lf^1.5 - (Lf - x)^1.5) to the one-sided cumulative area."""
    x = np.sort(xs)
    v = (np.arange(len(x)) + 1) * vol / 2  # half: both sides folded
    sel = (x >= lo) & (x <= hi)
    x, v = x[sel], v[sel]

    def at(lf):
        b = 2 / 3 * (lf ** 1.5 - (lf - x) ** 1.5)
        s = float(b @ v / (b @ b))
        return float(((s * b - v) ** 2).sum()), lf, s

    a, b = x.max() * 1.001, 4 * hi
    for _ in range(4):
        grid = np.linspace(a, b, 200)
        best = min((at(g) for g in grid), key=lambda t: t[0])
        st = grid[1] - grid[0]
        a, b = max(x.max() * 1.001, best[1] - 2 * st), best[1] + 2 * st
    return best[2] ** 2, best[1]  # k_eff, its end


def measure(out, snap=-1):
    j = json.load(open(os.path.join(out, "run.json")))
    c = j["constants"]
    tau = j["rheology"]["phases"][0]["yield_stress_pa"]
    rho, dp, vol = c["rho0"], c["dp"], c["massfluid"] / c["rho0"]
    s = read_snapshot(list_snapshots(out)[snap])
    fl = s.fields["kind"] == KIND_FLUID
    p, vel = s.fields["pos"][fl].astype(float), s.fields["vel"][fl].astype(float)
    x, z = p[:, 0], p[:, 2]
    k = 2 * tau / (rho * G)
    area = len(x) * vol
    l_rc = (3 * area / (4 * math.sqrt(k))) ** (2 / 3)
    h0 = math.sqrt(k * l_rc)
    ll, lr = -x.min() + dp / 2, x.max() + dp / 2
    # The same with a neighbour filter (>= 2 fluid particles within 1.5 dp): detached particles would show here.
    order = np.argsort(x)
    xs, zs = x[order], z[order]
    keep = np.zeros(len(xs), bool)
    for i in range(len(xs)):
        a, b = np.searchsorted(xs, xs[i] - 1.5 * dp), np.searchsorted(xs, xs[i] + 1.5 * dp)
        keep[i] = (np.hypot(xs[a:b] - xs[i], zs[a:b] - zs[i]) < 1.5 * dp).sum() - 1 >= 2
    lf = (xs[keep].max() - xs[keep].min()) / 2 + dp / 2
    xc = x.mean()
    ax = np.abs(x - xc)
    big_l = (ll + lr) / 2
    nb = max(2, round(l_rc / 20 / dp))  # whole dp per bin, edges between lattice columns (else it aliases)
    edges = np.concatenate([[0], (0.5 + nb * np.arange(1, (max(big_l, l_rc) + dp) / (nb * dp) + 2)) * dp])
    dx = np.diff(edges)
    cnt, _ = np.histogram(ax, edges)
    h = cnt * vol / (2 * dx)
    a_, b_ = np.minimum(edges[:-1], l_rc), np.minimum(edges[1:], l_rc)
    h_rc = math.sqrt(k) * 2 / 3 * ((l_rc - a_) ** 1.5 - (l_rc - b_) ** 1.5) / dx  # bin mean
    on = edges[:-1] < max(big_l, l_rc)
    rms = float(np.sqrt(np.mean((h - h_rc)[on] ** 2)) / h0)
    k_eff, _ = cum_fit(ax, vol, 0.1 * big_l, 0.8 * big_l)
    mass = len(x) * c["massfluid"]
    ke = j["kinetic_energy"]
    u2 = 2 * ke["peak_j"] / mass  # peak mean square speed
    return dict(j=j, t=s.time, dp=dp, tau=tau, rho=rho, area=area, l_rc=l_rc, h0=h0, ll=ll, lr=lr, L=big_l, lf=lf,
                rms=rms, err=100 * (big_l / l_rc - 1), tau_eff=k_eff / k, mid=0.5 * (edges[1:] + edges[:-1]), h=h, h_rc=h_rc,
                h_centre=float(h[:2].mean()), vmax=float(np.abs(vel).max()), rhou2=rho * u2 / tau, n=len(x))


def row(out, label):
    q = measure(out)
    j = q["j"]
    stopped = int(j["status"].startswith("completed: the flow stopped"))
    it = j.get("implicit_viscosity", {}).get("iterations_per_step", {}).get("mean", 0)
    return (f"{label},{q['dp']},{j['particles']['total']},{q['n']},{q['tau']:.2f},{q['h0'] / q['l_rc']:.4f},{stopped},"
            f"{j['simulated_time']:.3f},{j['kinetic_energy']['last_to_peak']:.3g},{q['rhou2']:.3g},{j['steps']},"
            f"{j['wall_seconds']:.0f},{it:.1f},{q['ll']:.4f},{q['lr']:.4f},{q['L']:.4f},{q['lf']:.4f},{q['l_rc']:.4f},"
            f"{q['err']:.2f},{q['h0']:.4f},{q['h_centre']:.4f},{q['rms']:.4f},"
            f"{q['tau_eff']:.3f},{q['vmax']:.3g},{j['excluded']['total']}")


def main():
    a = sys.argv[1:]
    if a == ["--header"]:
        print(HEADER)
    elif a[0] == "--series":  # L, tau_eff and the largest speed at every snapshot after the initial one
        print("t_s,L_m,error_pct,tau_eff_over_tau_y,profile_rms,vmax_mps")
        for i in range(1, len(list_snapshots(a[1]))):
            q = measure(a[1], i)
            print(f"{q['t']:.3f},{q['L']:.4f},{q['err']:.2f},{q['tau_eff']:.3f},"
                  f"{q['rms']:.4f},{q['vmax']:.3g}")
    elif a[0] == "--profile":
        q = measure(a[1])
        print("x_m,h_m,h_rc_m")
        for m, h, hr in zip(q["mid"], q["h"], q["h_rc"]):
            print(f"{m:.4f},{h:.5f},{hr:.5f}")
    else:
        print(row(a[0], a[1]))


if __name__ == "__main__":
    main()
