#!/usr/bin/env python3
"""CPU/GPU parity: compares the final snapshots of runs of one case, particle by particle (by id).

usage: parity.py CASE_NAME DIR_CPU_SINGLE DIR_CPU_DOUBLE DIR_GPU_SINGLE DIR_GPU_DOUBLE

Differences are scaled: positions by dp, velocities by the largest speed, densities by rho0.
The yardstick is the precision's own error, the CPU single-against-double difference (E_sd).
Each single-precision run is off from the double answer by about E_sd, their rounding differs
(the GPU contracts multiply-adds), so two single runs may differ by up to 2 E_sd (triangle
inequality): GPU single must agree with CPU single within 2 E_sd, and be as accurate as CPU
single (GPU single against CPU double within 2 E_sd); GPU double must agree with CPU double
within 1e-4 E_sd (four orders below what single precision changes). With implicit viscosity
the double floor is the CG tolerance tol (run.json): a solve stops once its relative residual is
below tol, rounding can make one engine stop an iteration later than the other, and since
|M^-1| <= 1 their velocities then differ by up to about tol |v|. Those stops' errors build up
over the steps, so bench/gpu_check.sh runs implicit cases at tol 1e-10. One CSV row per check.
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tools"))
from fibersph_snapshot import list_snapshots, read_snapshot  # noqa: E402


def last(d):
    files = list_snapshots(d)
    if not files:
        raise SystemExit(f"no snapshots in {d}")
    return read_snapshot(files[-1])


def by_id(s):
    order = np.argsort(s.fields["idp"])
    return {k: (v[order] if v.ndim == 1 else v[order, :]) for k, v in s.fields.items()}


def diff(a, b, dp, rho0):
    fa, fb = by_id(a), by_id(b)
    if not np.array_equal(fa["idp"], fb["idp"]):
        return None
    vref = max(float(np.max(np.linalg.norm(fa["vel"].astype(np.float64), axis=1))), 1e-30)
    dpos = float(np.max(np.abs(fa["pos"] - fb["pos"]))) / dp
    dvel = float(np.max(np.abs(fa["vel"].astype(np.float64) - fb["vel"].astype(np.float64)))) / vref
    drho = float(np.max(np.abs(fa["rho"].astype(np.float64) - fb["rho"].astype(np.float64)))) / rho0
    if "orient" in fa and "orient" in fb:  # orientation tensor components are O(1): absolute difference
        dori = float(np.max(np.abs(fa["orient"].astype(np.float64) - fb["orient"].astype(np.float64))))
        return dpos, dvel, drho, dori
    return dpos, dvel, drho


def main():
    name, cs, cd, gs, gd = sys.argv[1:6]
    snaps = {k: last(d) for k, d in (("cs", cs), ("cd", cd), ("gs", gs), ("gd", gd))}
    dp = float(snaps["cd"].attributes["dp"])
    rho0 = float(np.median(snaps["cd"].fields["rho"]))
    for s in snaps.values():
        for k in ("pos", "vel", "rho"):
            if not np.all(np.isfinite(s.fields[k])):
                print(f"{name},FAIL,non-finite {k}")
                return 1
    e_sd = diff(snaps["cs"], snaps["cd"], dp, rho0)
    e_s = diff(snaps["gs"], snaps["cs"], dp, rho0)
    e_d = diff(snaps["gd"], snaps["cd"], dp, rho0)
    e_sa = diff(snaps["gs"], snaps["cd"], dp, rho0)
    if e_sd is None or e_s is None or e_d is None or e_sa is None:
        print(f"{name},FAIL,particle sets differ")
        return 1
    ok = True
    print("case,check,steps,pos/dp,vel/vmax,rho/rho0,orient,tolerance,result")
    step = snaps["cd"].step
    fmt = lambda e: ",".join(f"{x:.3e}" for x in e) + ("" if len(e) > 3 else ",-")
    print(f"{name},cpu single vs cpu double,{step},{fmt(e_sd)},yardstick,-")
    tol_cg = 0.0
    try:
        tol_cg = float(json.load(open(os.path.join(cd, "run.json")))["implicit_viscosity"]["tolerance"])
    except (OSError, KeyError, ValueError):
        pass
    for label, e, factor in (("gpu single vs cpu single", e_s, 2.0), ("gpu single vs cpu double", e_sa, 2.0),
                             ("gpu double vs cpu double", e_d, 1e-4)):
        # A floor of a few ulps keeps a bit-identical yardstick from failing exact agreement.
        tol = [max(factor * y, 4 * (6e-8 if factor > 1e-3 else 1.1e-16), 0 if factor > 1e-3 else tol_cg) for y in e_sd]
        passed = all(x <= t for x, t in zip(e, tol))
        ok &= passed
        print(f"{name},{label},{step},{fmt(e)},{'/'.join(f'{t:.1e}' for t in tol)},{'PASS' if passed else 'FAIL'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
