#!/usr/bin/env bash
# L-box (xml_cases/lbox/lbox_Def.xml, dp 0.01, 7.1 k particles, fibres, gate lifted at 1 m/s) to
# TMAX (default 0.6 s) on one CPU thread: explicit and implicit viscosity at m = 1 s, where both are
# affordable, and implicit at the case's m = 100 s (M100=0 skips it), where the explicit step would
# be 100x shorter. Appends to bench/results/implicit_lbox.csv: steps, CPU seconds, CG iterations, the
# smallest step against the explicit viscous limit of that m, and the front (fibersph-measure) at TMAX.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
W=${W:-/tmp/fsph_implicit_lbox}
TMAX=${TMAX:-0.6}
CSV=bench/results/implicit_lbox.csv
mkdir -p "$W" bench/results
variant() {  # variant NAME M IMPLICIT
  local f="$W/$1_Def.xml"
  sed -e "s#<HBP_m value=\"100\"#<HBP_m value=\"$2\"#" \
      -e "s#<parameter key=\"ViscoImplicit\" value=\"1\"#<parameter key=\"ViscoImplicit\" value=\"$3\"#" \
      xml_cases/lbox/lbox_Def.xml > "$f"
  rm -rf "$W/$1"
  /usr/bin/time -f "%U %S" -o "$W/$1.cpu" "$BIN/fibersph" "$f" "$W/$1" -cpu --threads 1 --tmax "$TMAX" --quiet \
    > "$W/$1.log" 2>&1 || { echo "$1 failed:"; tail -3 "$W/$1.log"; }
}
variant explicit_m1 1 0
variant implicit_m1 1 1
[ "${M100:-1}" = 0 ] || variant implicit_m100 100 1
[ -f "$CSV" ] || echo "date,machine,run,tmax,status,steps,cpu_s,dt_min_over_explicit_limit,cg_iter_per_step_mean,cg_iter_per_step_max,front_m,front_vs_explicit_m1_pct" > "$CSV"
front() { "$BIN/fibersph-measure" front "$1" | tail -1 | cut -d, -f2; }
ref=$(front "$W/explicit_m1")
for r in explicit_m1 implicit_m1 implicit_m100; do
  [ -f "$W/$r/run.json" ] || continue
  m=${r##*_m}
  python3 - "$W/$r/run.json" "$r" "$TMAX" "$(awk '{print $1 + $2}' "$W/$r.cpu")" "$(front "$W/$r")" "$ref" "$m" <<'PY' | tee -a "$CSV"
import datetime, json, sys
j = json.load(open(sys.argv[1]))
x = j.get("implicit_viscosity")
f, ref, m = float(sys.argv[5]), float(sys.argv[6]), float(sys.argv[7])
c = j["constants"]
ph = j["rheology"]["phases"][0]
mu0 = ph["consistency_pa_s"] + ph["yield_stress_pa"] * m
dt_visc = 0.125 * c["h"] ** 2 * c["rho0"] / mu0
it = f"{x['iterations_per_step']['mean']:.2f},{x['iterations_per_step']['max']}" if x else "0,0"
print(f"{datetime.date.today()},{j['device']},{sys.argv[2]},{sys.argv[3]},{j['status'].split(':')[0]},{j['steps']},"
      f"{float(sys.argv[4]):.1f},{j['dt']['min'] / dt_visc:.2f},{it},{f:.4f},{100 * (f / ref - 1):+.2f}")
PY
done
