#!/usr/bin/env bash
# On the device machine: the cost of the implicit viscous solve at production size, build against build:
# the L-box (xml_cases/lbox/lbox_Def.xml, about 1.1 M particles at dp 0.0016) for STEPS steps on the GPU,
# for each build of BINS (label:bin_dir), precision and ViscoImplicitTolerance of TOLS. Prints CG
# iterations per step, ns per particle per step and GPU bytes per particle; table to $OUT/implicit_cost.csv.
#   BINS="prev:.devbin_prev new:.devbin" bench/gpu_implicit_cost.sh   (.devbin_prev: BASELINES="base:a3b03e8 prev:56e2900"
#   bench/prepare_all_devbins.sh)
set -uo pipefail
cd "$(dirname "$0")/.."
OUT=${OUT:-/tmp/fsph_out} && mkdir -p "$OUT"
W=/tmp/fsph_icost && rm -rf "$W" && mkdir -p "$W"
DP=${DP:-0.0016}
echo "build,precision,tolerance,particles,steps,cg_iter_per_step,ns_per_particle_step,gpu_bytes_per_particle,residual_max" \
  | tee "$OUT/implicit_cost.csv"
for tol in ${TOLS:-1e-4 1e-6}; do
  c="$W/lbox_tol$tol.xml"
  sed "s#key=\"ViscoImplicitTolerance\" value=\"[^\"]*\"#key=\"ViscoImplicitTolerance\" value=\"$tol\"#" \
    xml_cases/lbox/lbox_Def.xml > "$c"
  grep -q "ViscoImplicitTolerance\" value=\"$tol\"" "$c" || { echo "the tolerance edit did not match"; exit 1; }
  for spec in ${BINS:-new:.devbin}; do
    IFS=: read -r label bin <<< "$spec"
    for precision in ${PRECISIONS:-single double}; do
      d="$W/$label.$precision.$tol"
      if ! LD_LIBRARY_PATH="$PWD/$bin/lib" "$bin/fibersph" "$c" "$d" -gpu --precision "$precision" --dp "$DP" \
           --max-steps "${STEPS:-100}" --tout 1 --quiet > "$d.log" 2>&1; then
        echo "$label $precision $tol failed: $(tail -1 "$d.log")"; continue
      fi
      python3 - "$d/run.json" "$label" "$precision" "$tol" <<'PY' | tee -a "$OUT/implicit_cost.csv"
import json, sys
j = json.load(open(sys.argv[1]))
x = j["implicit_viscosity"]
print(f"{sys.argv[2]},{sys.argv[3]},{sys.argv[4]},{j['particles']['total']},{j['steps']},"
      f"{x['iterations_per_step']['mean']:.2f},{j['ns_per_particle_step']:.1f},{j['bytes_per_particle']:.0f},"
      f"{x['residual_reached']['max']:.2e}")
PY
    done
  done
done
