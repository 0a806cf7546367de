#!/usr/bin/env bash
# Cost of the L-box at fine dp (issues 6, 7): runs xml_cases/lbox/lbox_Def.xml for STEPS steps at
# each dp in DPS on ENGINE and prints particles, ns per particle per step, CG iterations per
# step, the mean time step, and from them the estimated wall time to 0.6 s of flow.
#   ENGINE=gpu BIN=.devbin DPS="0.0025 0.0018" STEPS=300 bench/lbox_gpu_rate.sh
set -uo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
ENGINE=${ENGINE:-gpu}
CASE=${CASE:-xml_cases/lbox/lbox_Def.xml}  # or a variant of it (bench/lbox_1m.sh)
W=${W:-/tmp/fsph_lbox_rate}
mkdir -p "$W"
echo "dp,particles,fluid,steps,wall_s,ns_per_particle_step,cg_iter_per_step,mean_dt_s,est_steps_0.6s,est_wall_0.6s_s,gpu_bytes_per_particle"
for dp in ${DPS:-0.0018}; do
  out="$W/${ENGINE}_dp$dp"; rm -rf "$out"
  if ! "$BIN/fibersph" "$CASE" "$out" -"$ENGINE" --dp "$dp" --max-steps "${STEPS:-300}" \
       --tout 1 --quiet ${EXTRA:-} > "$out.log" 2>&1; then
    echo "dp $dp failed:"; tail -3 "$out.log"; continue
  fi
  python3 - "$out/run.json" "$dp" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
n, steps, wall = j["particles"]["total"], j["steps"], j["wall_seconds"]
dt = j["simulated_time"] / steps
cg = j.get("implicit_viscosity", {}).get("iterations_per_step", {}).get("mean", 0)
est = 0.6 / dt
print(f"{sys.argv[2]},{n},{j['particles']['fluid']},{steps},{wall:.1f},{j['ns_per_particle_step']:.1f},{cg:.1f},"
      f"{dt:.3g},{est:.0f},{est * j['ns_per_particle_step'] * n * 1e-9:.0f},{j['bytes_per_particle']:.0f}")
PY
done
