#!/usr/bin/env python3
"""One CSV row for a finished slump run: the spread radius at rest (fibersph-measure spread, last
snapshot: the outermost particle per sector, radius_m, and the layer's edge, edge_m) against
Roussel & Coussot's thin-layer stoppage relation tau_y = 225 rho g Omega^2 / (128 pi^2 R^5), Omega = mass of the fluid on the plate / rho0.
usage: slump_spread.py OUTDIR MEASURE_BIN LABEL   (prints the header with --header)"""
import json, subprocess, sys

import slump_relation as relation

HEADER = ("label,engine,precision,dp,m_s,particles,fluid,steps,t_end_s,stopped,ke_last_to_peak,"
          "radius_m,radius_min_m,radius_max_m,diameter_x_m,diameter_y_m,height_m,radius_rc_m,error_pct,"
          "h0_rc_m,step_seconds,cg_iter_per_step,on_mould,edge_m,edge_min_m,edge_max_m,edge_error_pct")

def main():
    if sys.argv[1:] == ["--header"]:
        print(HEADER)
        return
    out, measure, label = sys.argv[1:4]
    j = json.load(open(f"{out}/run.json"))
    ph = j["rheology"]["phases"][0]
    rho, tau, dp = j["constants"]["rho0"], ph["yield_stress_pa"], j["constants"]["dp"]
    # The volume on the plate: mass / rho0 of the particles kept (any lattice: a body-centred one
    # holds dp^3 / 2 per particle); those that fell off (excluded) or stay on the lifted mould
    # (on_mould) do not count.
    rows = subprocess.run([measure, "spread", out], check=True, capture_output=True, text=True).stdout.split()
    last = [float(x) for x in rows[-1].split(",")]
    on_mould = int(last[7])
    r_rc = relation.radius(rho, tau, relation.plate_volume(j, on_mould))
    radius = last[1]
    ke = j["kinetic_energy"]
    steps = j["steps"] + j.get("resumed_from", {}).get("step", 0)  # a resumed run counts its own
    imp = j.get("implicit_viscosity", {}).get("iterations_per_step", {}).get("mean", 0)
    print(f"{label},{j['engine']},{j['precision']},{dp},{ph['papanastasiou_m_s']},{j['particles']['total']},"
          f"{j['particles']['fluid']},{steps},{j['simulated_time']:.4f},"
          f"{int(j['status'].startswith('completed: the flow stopped'))},{ke['last_to_peak']:.3g},"
          f"{radius:.4f},{last[2]:.4f},{last[3]:.4f},{last[4]:.4f},{last[5]:.4f},{last[6]:.4f},{r_rc:.4f},"
          f"{100 * (radius / r_rc - 1):.2f},{relation.centre_height(rho, tau, r_rc):.4f},{j['step_seconds']:.1f},{imp:.2f},{on_mould},"
          f"{last[8]:.4f},{last[9]:.4f},{last[10]:.4f},{100 * (last[8] / r_rc - 1):.2f}")

main()
