#!/usr/bin/env python3
"""Agreement of two flow-front curves (issue 6: the GPU run against the CPU run at equal dp).

Reads two CSVs of `fibersph-measure front` (t,front,speed), pairs their snapshots by time and
prints, per pair and at the worst, the difference of the fronts as a fraction of the distance
the front of A has travelled by then (front - front at t = 0). Exits 1 if the worst exceeds LIMIT.
  bench/front_agreement.py cpu.csv gpu.csv [--limit 0.05] [--tmin 0.1]
"""
import argparse
import csv
import sys


def read(path):
    with open(path) as f:
        rows = [(float(r["t"]), float(r["front"])) for r in csv.DictReader(f)]
    if not rows:
        sys.exit(f"{path}: no snapshots")
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--limit", type=float, default=0.05)
    # Before tmin the front has barely moved, so a fraction of its travel says nothing.
    ap.add_argument("--tmin", type=float, default=0.1)
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args()
    a, b = read(args.a), read(args.b)
    x0 = a[0][1]
    worst = (0.0, None)
    paired = 0
    for t, fa in a:
        tb, fb = min(b, key=lambda r: abs(r[0] - t))
        if abs(tb - t) > 1e-3 or t < args.tmin:
            continue
        paired += 1
        rel = abs(fa - fb) / max(fa - x0, 1e-12)
        if not args.quiet:
            print(f"t {t:.3f}  A {fa:.4f}  B {fb:.4f}  diff {fa - fb:+.5f} m  {100 * rel:.3f} % of travel")
        if rel >= worst[0]:
            worst = (rel, t)
    if paired == 0:
        sys.exit("no snapshots at equal times after tmin")
    ok = worst[0] <= args.limit
    print(f"worst {100 * worst[0]:.3f} % of travel at t {worst[1]:.3f} over {paired} snapshots; "
          f"limit {100 * args.limit:.1f} %: {'PASS' if ok else 'FAIL'}")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
