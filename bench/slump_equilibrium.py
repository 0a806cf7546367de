#!/usr/bin/env python3
"""The slump case started from a thin-layer pile at rest: the concrete of xml_cases/slump3d_Def.xml drawn
as h(r)^2 = S 2 tau_y (R - r) / (rho g) on the plate (the volume of the cone), no mould, the density
hydrostatic per column (rhopgradient 2). The pile's base stress rho g h |h'| is S tau_y everywhere:
S = 1 is Roussel & Coussot's shape, which a yield-stress layer holds at its limit; S < 1 is flatter and
must stay; S > 1 is steeper and must spread to at least the relation's R. What the solver does with
each says whether its numerics hold a layer more (or less) firmly than the law (bench/results/slump_study.md).
  slump_equilibrium.py case DP S OUT.xml [TIME_MAX [STOP_RATIO]]  writes the case at dp (lattice planes every
      dp/2), the run ending at TIME_MAX (default 2 s) or once the kinetic energy is below STOP_RATIO of its
      peak (default 0: never)
  slump_equilibrium.py measure RUN_DIR MEASURE_BIN   R(t) against the relation for the run's volume
"""
import json
import math
import os
import re
import subprocess
import sys

import slump_relation as relation

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tools"))
from fibersph_snapshot import KIND_FLUID, list_snapshots, read_snapshot  # noqa: E402

RHO, TAU = 2300.0, 50.0  # xml_cases/slump3d_Def.xml's concrete, which the pile is drawn for
OMEGA = 5.5e-3  # m^3, the Abrams cone's
K = 2 * TAU / (RHO * relation.G)  # h^2 = K (R - r) at the yield limit


def case(dp, stress, out, tmax, stop):
    k = stress * K
    r0 = (15 * OMEGA / (8 * math.pi * math.sqrt(k))) ** 0.4  # Omega = (8 pi / 15) sqrt(k) R^(5/2)
    src = open("xml_cases/slump3d_Def.xml").read()
    # One cylinder a lattice plane (planes dp / 2 apart on the body-centred lattice), the first at z = dp
    # as in the cone. The wall's surface lies dp / 2 below the first plane, so plane n stands for the slab
    # [n dp / 2, (n + 1) dp / 2] above it and takes the shape's radius at the slab's middle.
    cyl = []
    z = dp
    while True:
        zc = z - 0.75 * dp
        r = r0 - zc * zc / k
        if r < dp:
            break
        cyl.append(f'<drawcylinder radius="{r:.6f}"><point x="0" y="0" z="{z - dp / 4:.6f}" />'
                   f'<point x="0" y="0" z="{z + dp / 4:.6f}" /></drawcylinder>')
        z += dp / 2
    plate = re.search(r'<setmkbound mk="0" />\s*<drawcylinder radius="0.38">.*?</drawcylinder>', src, re.S).group(0)
    body = (plate + '\n<setmkfluid mk="0" />\n' + "\n".join(cyl) + "\n")
    s = re.sub(r"<mainlist>.*</mainlist>", lambda m: "<mainlist>\n" + '<setdrawmode mode="solid" />\n' + body + "</mainlist>",
               src, flags=re.S)
    s = re.sub(r"<motion>.*</motion>", "", s, flags=re.S)
    s = s.replace('<lattice bound="1" fluid="1" />', '<lattice bound="1" fluid="2" />')
    s = s.replace('<pointmin x="-0.45" y="-0.45" z="-0.05" />',
                  '<pointref x="0" y="0" z="0" />\n<pointmin x="-0.45" y="-0.45" z="-0.05" />')
    s = re.sub(r'<parameter key="TimeMax" value="[^"]*"', f'<parameter key="TimeMax" value="{tmax}"', s)
    s = re.sub(r'<parameter key="StopKineticRatio" value="[^"]*"', f'<parameter key="StopKineticRatio" value="{stop}"', s)
    s = re.sub(r'<definition dp="[^"]*">', f'<definition dp="{dp}">', s)
    s = s.replace('z="default + 300%"', 'z="default + 100%"')
    for want in ['fluid="2"', "<pointref", f'value="{tmax}"', f'"StopKineticRatio" value="{stop}"', f'<definition dp="{dp}">']:
        if want not in s:
            sys.exit(f"slump_equilibrium.py: the case edit for {want} did not match")
    if "<motion>" in s or "mk=\"1\"" in s:
        sys.exit("slump_equilibrium.py: the mould is still in the case")
    open(out, "w").write(s)
    print(f"S {stress}: R {r0:.4f} m, h0 {math.sqrt(k * r0):.4f} m; {len(cyl)} planes, the top one at z = {z - dp / 2:.4f} m")


def measure(run, measure_bin):
    j = json.load(open(f"{run}/run.json"))
    c = j["constants"]
    omega = relation.plate_volume(j)  # no mould: nothing on it
    r_rc = relation.radius(c["rho0"], j["rheology"]["phases"][0]["yield_stress_pa"], omega)
    rows = subprocess.run([measure_bin, "spread", run], check=True, capture_output=True, text=True).stdout.split()
    print(f"# dp {c['dp']}, {j['particles']['fluid']} fluid particles, Omega {omega * 1e3:.3f} L, "
          f"R_rc {r_rc:.4f} m, {j['steps']} steps, {j['step_seconds']:.0f} s; {j['status'][:60]}")
    rows = [r for r in rows if re.match(r"^[0-9.]", r)]
    snaps = list_snapshots(run)
    assert len(rows) == len(snaps), f"{len(rows)} spread rows for {len(snaps)} snapshots in {run}"
    print("t_s,radius_m,radius_min_m,radius_max_m,height_m,vs_relation_pct,kinetic_J,mean_speed_mm_s")
    for row, snap in zip(rows, snaps):
        v = [float(x) for x in row.split(",")]
        e, u = kinetic_energy(snap, c["massfluid"])
        print(f"{v[0]:.2f},{v[1]:.4f},{v[2]:.4f},{v[3]:.4f},{v[6]:.4f},{100 * (v[1] / r_rc - 1):+.2f},{e:.3e},{u:.3f}")


def kinetic_energy(snapshot, mass):
    """The fluid's kinetic energy (J) and mean speed (mm/s) in one snapshot."""
    s = read_snapshot(snapshot)
    v = s.fields["vel"][s.fields["kind"] == KIND_FLUID].astype(float)
    v2 = (v * v).sum(axis=1)
    return 0.5 * mass * v2.sum(), 1e3 * (v2 ** 0.5).mean()


if __name__ == "__main__":
    if len(sys.argv) >= 5 and sys.argv[1] == "case":
        case(float(sys.argv[2]), float(sys.argv[3]), sys.argv[4], sys.argv[5] if len(sys.argv) > 5 else "2",
             sys.argv[6] if len(sys.argv) > 6 else "0")
    elif len(sys.argv) == 4 and sys.argv[1] == "measure":
        measure(sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__)
