#!/usr/bin/env python3
"""Where an L-box run lost its fluid particles (bench/lbox_exclusions.sh KEEP=1).

For every fluid particle of the first snapshot missing from the last, its last seen snapshot,
position and velocity; counts by the region it was last seen in and by the time it went.
    python3 bench/lbox_lost.py RUN_DIR [--dp 0.006]
"""
import argparse
import collections
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tools"))
from fibersph_snapshot import KIND_FLUID, list_snapshots, read_snapshot  # noqa: E402


def region(x, y, z, dp):
    """The L-box's parts (xml_cases/lbox/lbox_Def.xml): walls at y = 0, 0.1, x = 0, 0.4, floor z = 0."""
    near = []
    if y < 1.5 * dp: near.append("wall y=0")
    if y > 0.1 - 1.5 * dp: near.append("wall y=0.1")
    if z < 1.5 * dp: near.append("floor")
    if x < 1.5 * dp: near.append("wall x=0")
    if 0.15 - 1.5 * dp < x < 0.16 + 1.5 * dp: near.append("gate")
    if x > 0.4 - 1.5 * dp: near.append("wall x=0.4")
    if z > 0.3: near.append("above the walls")
    return " + ".join(near) or "inside"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("--dp", type=float, required=True)
    a = ap.parse_args()
    files = list_snapshots(a.run)
    snaps = [read_snapshot(f) for f in files]
    first = snaps[0]
    fluid0 = set(first.fields["idp"][first.fields["kind"] == KIND_FLUID].tolist())
    last_seen = {}
    for s in snaps:
        ids = s.fields["idp"]
        for k in np.nonzero(np.isin(ids, list(fluid0)))[0]:
            last_seen[int(ids[k])] = (s.time, s.fields["pos"][k], s.fields["vel"][k])
    present = set(snaps[-1].fields["idp"].tolist())
    lost = sorted(fluid0 - present)
    print(f"{a.run}: {len(fluid0)} fluid particles at t={first.time:g}, {len(lost)} missing at t={snaps[-1].time:g}")
    by_region, by_time = collections.Counter(), collections.Counter()
    for i in lost:
        t, p, v = last_seen[i]
        by_region[region(*p, a.dp)] += 1
        by_time[round(t, 3)] += 1
    for r, n in by_region.most_common():
        print(f"  last seen {r}: {n}")
    for t, n in sorted(by_time.items()):
        print(f"  last seen at t={t:g} s: {n}")
    for i in lost[:10]:
        t, p, v = last_seen[i]
        print(f"  id {i}: t={t:g} pos=({p[0]:.4f}, {p[1]:.4f}, {p[2]:.4f}) vel=({v[0]:.3f}, {v[1]:.3f}, {v[2]:.3f})")


if __name__ == "__main__":
    main()
