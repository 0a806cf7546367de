#!/usr/bin/env python3
"""Counts what one warp of the GPU neighbour loop does per particle (bench/results/gpu_neighbour_cut.md).

A lattice of spacing dp = 1 (jittered by 0.05), h = sqrt(3) (the 3-D dam break), support 2h,
particles sorted by cell as the engines sort them. For warps of 32 consecutive interior particles:
- scan: candidates the warp steps through in lockstep (the most any of its threads has, row by row),
  with whole rows of 2 reach + 1 cells, and with rows cut to the support sphere's chord;
- pairs: in-support pairs the warp runs the pair body for in lockstep when the buffer is handed over
  after every row, and after every plane of rows; and the mean a thread really has.
- the same with the buffer handed over when a warp vote says some lane holds more than T (VOTES);
- grouped: the buffer handed over after every GROUPS consecutive rows of a plane (an entry would then
  carry which of its group's rows it came from);
- pooled: the warp's pairs of a row (of a plane) shared out over its 32 lanes, ceil(sum / 32) pair
  bodies, as lanes that run one another's pairs would (their i-side loads and sums not counted);
- ring (built in session 21 and dropped: 21 % slower on an H100, gpu_register_cap.md): a ring of C
  pairs a lane; after each row the warp runs as many pairs as its emptiest lane holds, before a row
  as many as room for the row's candidates needs (RINGS), and at the end what the fullest lane has left.
  python3 bench/neighbour_scan_model.py [warps]
"""
import sys

import numpy as np

H, S = np.sqrt(3.0), 2 * np.sqrt(3.0)


# Buffer of B entries handed over at a row's end only when some lane of the warp holds more than T
# (a warp vote, so the lanes run the pair body together), and always at a plane's end; a lane that
# fills mid-row hands its B over alone (counted as B pair bodies for the whole warp).
VOTES = [(32, 8), (32, 12), (32, 16), (48, 16), (48, 24), (64, 32)]
RINGS = [16, 32, 64]
GROUPS = [2, 3]


def ring_runs(rows, cap):
    """Pair bodies a warp runs with a ring of cap entries a lane; rows: (pairs, candidates) per lane."""
    held, cost = np.zeros(len(rows[0][0]), int), 0
    for ins, cand in rows:
        k = int((held + cand - cap).max())
        if k > 0:
            cost += k
            held = np.maximum(held - k, 0)
        held = held + ins
        k = int(held.min())
        cost += k
        held -= k
    return cost + int(held.max())


def voted_flush(rows, b, t):
    nb, cost = np.zeros(len(rows[0]), int), 0
    for ins in rows:
        nb = nb + ins
        over = nb // b
        cost += b * int(over.sum())
        nb = nb - b * over
        if (nb > t).any():
            cost += int(nb.max())
            nb[:] = 0
    return cost + int(nb.max())


def model(reach, warps, n=36):
    g = np.stack(np.meshgrid(*[np.arange(n)] * 3, indexing="ij"), -1).reshape(-1, 3) + 0.513
    g = g + np.random.default_rng(1).normal(0, 0.05, g.shape)
    cs = S / reach
    c = np.floor(g / cs).astype(int)
    nc = c.max(0) + 1
    key = c[:, 0] + nc[0] * (c[:, 1] + nc[1] * c[:, 2])
    order = np.lexsort((g[:, 0], g[:, 1], g[:, 2], key))
    p, cc = g[order], c[order]
    start = np.concatenate([[0], np.cumsum(np.bincount(key[order], minlength=nc.prod()))])
    inner = np.nonzero(np.all((cc >= reach + 1) & (cc < nc - reach - 1), axis=1))[0]
    inner = inner[: len(inner) // 32 * 32][: 32 * warps]

    def gap(d, r):
        return 0.0 if d == 0 else (d * cs - r if d > 0 else r - (d + 1) * cs)

    nv = len(VOTES)  # scan full, scan cut, pairs per-row flush, per-plane flush, mean pairs, VOTES, pooled x2, RINGS
    ng = len(GROUPS)
    tot = np.zeros(7 + nv + len(RINGS) + ng)
    for w in range(0, len(inner), 32):
        ws = inner[w: w + 32]
        lane_rows = []
        for dz in range(-reach, reach + 1):
            plane = np.zeros(len(ws))
            rows = []
            for dy in range(-reach, reach + 1):
                full, cut, ins = [], [], []
                for i in ws:
                    ci, f = cc[i], p[i] - cc[i] * cs
                    base = nc[0] * (ci[1] + dy + nc[1] * (ci[2] + dz))
                    a, b = start[ci[0] - reach + base], start[ci[0] + reach + base + 1]
                    full.append(b - a)
                    d = p[a:b] - p[i]
                    ins.append(int(((d * d).sum(1) < S * S).sum()) - (1 if dy == 0 and dz == 0 else 0))
                    rem = S * S - gap(dy, f[1]) ** 2 - gap(dz, f[2]) ** 2
                    if rem <= 0:
                        cut.append(0)
                        continue
                    e = np.sqrt(rem)
                    lo = max(-reach, int(np.floor((f[0] - e) / cs)))
                    hi = min(reach, int(np.floor((f[0] + e) / cs)))
                    cut.append(start[ci[0] + hi + base + 1] - start[ci[0] + lo + base])
                lane_rows.append((np.array(ins), np.array(cut)))
                tot[:3] += [max(full), max(cut), max(ins)]
                plane += ins
                rows.append(np.array(ins))
                tot[4] += np.mean(ins)
                tot[5 + nv] += -(-sum(ins) // 32)
            tot[3] += plane.max()
            tot[5:5 + nv] += [voted_flush(rows, b, t) for b, t in VOTES]
            tot[6 + nv] += -(-int(plane.sum()) // 32)
            tot[7 + nv + len(RINGS):] += [sum(int(sum(rows[s:s + k]).max()) for s in range(0, len(rows), k)) for k in GROUPS]
        tot[7 + nv:7 + nv + len(RINGS)] += [ring_runs(lane_rows, c) for c in RINGS]
    return tot / (len(inner) // 32)


if __name__ == "__main__":
    warps = int(sys.argv[1]) if len(sys.argv) > 1 else 150
    votes = ",".join(f"pairs_vote_b{b}_t{t}" for b, t in VOTES)
    print(f"reach,cell_over_h,scan_whole_rows,scan_cut_rows,pairs_flush_per_row,pairs_flush_per_plane,pairs_mean,{votes},"
          "pairs_pooled_per_row,pairs_pooled_per_plane," + ",".join(f"pairs_ring_{c}" for c in RINGS) + ","
          + ",".join(f"pairs_flush_per_{k}_rows" for k in GROUPS))
    for reach in (2, 3):
        r = model(reach, warps)
        print(f"{reach},{2 / reach:.3f}," + ",".join(f"{x:.0f}" for x in r))
