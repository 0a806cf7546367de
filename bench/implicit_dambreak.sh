#!/usr/bin/env bash
# Implicit viscosity on the Bingham dam break (xml_cases/bingham_dambreak2d_implicit_Def.xml, m = 100 s)
# at dp = 0.01 to TMAX (default 0.3 s), one CPU thread: preconditioners (Jacobi, Chebyshev 2 and 4) and
# viscosity treatment (lagged, Picard 1 and 2), against the explicit run of the same gel
# (xml_cases/bingham_dambreak2d_Def.xml with HBP_m = 100: 3.4e5 steps, about 15 minutes; EXPLICIT=0
# skips it). Appends to bench/results/implicit_dambreak.csv: steps, CPU seconds, CG iterations and
# operator applications per step, and the front (fibersph-measure) at TMAX against the explicit one.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
W=${W:-/tmp/fsph_implicit_dambreak}
TMAX=${TMAX:-0.3}
PY=${PY:-$(for p in python3 /usr/bin/python3; do $p -c 'import json' 2>/dev/null && echo $p && break; done)}
CSV=bench/results/implicit_dambreak.csv
mkdir -p "$W" bench/results
run() {  # run NAME CASE_FILE
  rm -rf "$W/$1"
  /usr/bin/time -f "%U %S" -o "$W/$1.cpu" "$BIN/fibersph" "$2" "$W/$1" -cpu --threads 1 --dp 0.01 --tmax "$TMAX" \
    --tout 0.05 --quiet > "$W/$1.log" 2>&1
}
variant() {  # variant NAME PRECOND DEGREE PICARD
  local f="$W/$1_Def.xml"
  sed "s#<parameter key=\"ViscoImplicitPicard\" value=\"0\"#<parameter key=\"ViscoImplicitPrecond\" value=\"$2\" /><parameter key=\"ViscoImplicitPrecondDegree\" value=\"$3\" /><parameter key=\"ViscoImplicitPicard\" value=\"$4\"#" \
    xml_cases/bingham_dambreak2d_implicit_Def.xml > "$f"
  run "$1" "$f"
}
if [ "${EXPLICIT:-1}" != 0 ]; then
  sed 's/<HBP_m value="1"/<HBP_m value="100"/' xml_cases/bingham_dambreak2d_Def.xml > "$W/explicit_Def.xml"
  run explicit "$W/explicit_Def.xml"
fi
variant lagged_jacobi jacobi 1 0
variant lagged_chebyshev2 chebyshev 2 0
variant lagged_chebyshev4 chebyshev 4 0
variant picard1_jacobi jacobi 1 1
variant picard2_jacobi jacobi 1 2
[ -f "$CSV" ] || echo "date,machine,run,tmax,steps,cpu_s,cg_iter_per_step_mean,cg_iter_per_step_max,applications_per_step,front_m,front_vs_explicit_pct" > "$CSV"
front() { "$BIN/fibersph-measure" front "$1" | tail -1 | cut -d, -f2; }
ref=$([ -d "$W/explicit" ] && front "$W/explicit" || echo nan)
for r in explicit lagged_jacobi lagged_chebyshev2 lagged_chebyshev4 picard1_jacobi picard2_jacobi; do
  [ -d "$W/$r" ] || continue
  $PY - "$W/$r/run.json" "$r" "$TMAX" "$(awk '{print $1 + $2}' "$W/$r.cpu")" "$(front "$W/$r")" "$ref" <<'PY' | tee -a "$CSV"
import datetime, json, sys
j = json.load(open(sys.argv[1]))
x = j.get("implicit_viscosity")
f, ref = float(sys.argv[5]), float(sys.argv[6])
it = f"{x['iterations_per_step']['mean']:.2f},{x['iterations_per_step']['max']},{x['operator_applications'] / j['steps']:.2f}" if x else "0,0,0"
print(f"{datetime.date.today()},{j['device']},{sys.argv[2]},{sys.argv[3]},{j['steps']},{float(sys.argv[4]):.1f},{it},"
      f"{f:.4f},{100 * (f / ref - 1):+.2f}")
PY
done
