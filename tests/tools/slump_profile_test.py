"""bench/slump_profile.py on synthetic piles of known shape: a pile built to the thin-layer
yield profile of tau gives tau_eff = tau (and its radius), a flatter one (built for 0.6 tau_y)
gives 0.6 tau_y, and fluid in or on the lifted mould is left out."""
import math
import os
import re
import struct
import subprocess
import sys
import tempfile

import numpy as np

RHO, G, TAU_Y, DP = 2300.0, 9.81, 50.0, 0.005
failures = []


def check(ok, msg):
    print(("ok   " if ok else "FAIL ") + msg)
    if not ok:
        failures.append(msg)


def write_pile(d, tau_shape, radius, mould=False):
    """Columns of particles on a square lattice, each as high as h(r) of the yield profile of
    tau_shape (a random rounding keeps the volume unbiased); mould: a ring of moving-boundary
    particles from z = 0.2 up, with 50 fluid particles stuck on it."""
    rng = np.random.default_rng(7)
    xs = np.arange(-radius, radius, DP) + DP / 2
    pts = []
    for x in xs:
        for y in xs:
            r = math.hypot(x, y)
            if r >= radius:
                continue
            k = int(math.sqrt(2 * tau_shape * (radius - r) / (RHO * G)) / DP + rng.random())
            pts += [(x, y, (z + 0.5) * DP) for z in range(k)]
    kind = [2] * len(pts)
    if mould:
        a = np.linspace(0, 2 * math.pi, 200, endpoint=False)
        ring = [(0.12 * math.cos(t), 0.12 * math.sin(t), 0.2 + z * DP) for t in a for z in range(3)]
        stuck = [(0.11 * math.cos(t), 0.11 * math.sin(t), 0.21) for t in a[:50]]
        pts += ring + stuck
        kind += [1] * len(ring) + [2] * len(stuck)
    p = np.array(pts)
    hdr = f"time 1.0\nstep 1\nnp {len(p)}\nfield pos f64 3\nfield kind u8 1\n".encode()
    with open(os.path.join(d, "part_0000.fsph"), "wb") as f:
        f.write(b"FSPHSNAP" + struct.pack("<II", 1, len(hdr)) + hdr + p.astype("<f8").tobytes()
                + np.array(kind, np.uint8).tobytes() + b"FSPHEND\n")
    with open(os.path.join(d, "run.json"), "w") as f:
        f.write('{"constants": {"rho0": %r, "dp": %r, "massfluid": %r}, '
                '"rheology": {"phases": [{"yield_stress_pa": %r}]}}' % (RHO, DP, RHO * DP ** 3, TAU_Y))
    return sum(1 for k in kind if k == 2)


def measure(script, d):
    out = subprocess.run([sys.executable, script, d], capture_output=True, text=True, timeout=120)
    if out.returncode != 0:
        sys.exit(f"FAIL slump_profile.py exit {out.returncode}\n{out.stdout}{out.stderr}")
    text = out.stdout
    n = int(re.search(r"(\d+) fluid particles on the plate", text).group(1))
    ratio = float(re.search(r"= ([0-9.]+) tau_y", text).group(1))
    r_line = float(re.search(r"its h reaches 0 at ([0-9.]+) m", text).group(1))
    return n, ratio, r_line


def main():
    script = os.path.join(os.path.dirname(__file__), "..", "..", "bench", "slump_profile.py")
    with tempfile.TemporaryDirectory() as d:
        write_pile(d, TAU_Y, 0.30)
        _, ratio, r_line = measure(script, d)
        check(abs(ratio - 1) < 0.02, f"the yield profile of tau_y: tau_eff = {ratio:.3f} tau_y (1 within 2 %)")
        check(abs(r_line / 0.30 - 1) < 0.01, f"its radius: {r_line:.4f} m (0.30 within 1 %)")
    with tempfile.TemporaryDirectory() as d:
        write_pile(d, 0.6 * TAU_Y, 0.34)
        _, ratio, r_line = measure(script, d)
        check(abs(ratio - 0.6) < 0.015, f"a flatter pile (0.6 tau_y): tau_eff = {ratio:.3f} tau_y")
        check(abs(r_line / 0.34 - 1) < 0.01, f"its radius: {r_line:.4f} m (0.34 within 1 %)")
    with tempfile.TemporaryDirectory() as d:
        on_plate = write_pile(d, TAU_Y, 0.30, mould=True) - 50
        n, ratio, _ = measure(script, d)
        check(n == on_plate, f"fluid on the lifted mould left out: {n} particles counted, {on_plate} on the plate")
        check(abs(ratio - 1) < 0.02, f"with the mould: tau_eff = {ratio:.3f} tau_y")
    if failures:
        sys.exit(f"{len(failures)} check(s) failed")


if __name__ == "__main__":
    main()
