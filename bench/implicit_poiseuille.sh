#!/usr/bin/env bash
# Implicit against explicit viscosity on Bingham Poiseuille at m = 100 s (issue 7): the explicit run
# of xml_cases/bingham_poiseuille2d_Def.xml with HBP_m = 100 (2.4e6 steps, about an hour on one
# core of the 2-core CI Xeon) and xml_cases/bingham_poiseuille2d_implicit_Def.xml (lagged viscosity,
# Jacobi), plus the implicit variants Picard 2 and Chebyshev 2, all on one CPU thread, to TimeMax
# 0.06 s with DtFixed 1e-4 (implicit) so that snapshots land on the same times as the explicit ones.
# Appends to bench/results/implicit_poiseuille.csv: steps, wall seconds, CG iterations, plug
# velocity and RMS profile difference against the explicit run (at 0.01 s, mid start-up, and at
# 0.06 s, steady), and against the analytic Bingham plug.
#   BIN=build/bin/fibersph  EXPLICIT_DIR=DIR (reuse a finished explicit run)  W=/tmp/fsph_implicit_bench
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin/fibersph}
W=${W:-/tmp/fsph_implicit_bench}
PY=${PY:-$(for p in python3 /usr/bin/python3; do $p -c 'import numpy' 2>/dev/null && echo $p && break; done)}
CSV=bench/results/implicit_poiseuille.csv
mkdir -p "$W" bench/results
exp_case="$W/pois_explicit_Def.xml"
sed 's/<HBP_m value="20"/<HBP_m value="100"/' xml_cases/bingham_poiseuille2d_Def.xml > "$exp_case"
EXP=${EXPLICIT_DIR:-$W/explicit}
# CPU seconds of each run (/usr/bin/time): the machine is shared, wall time alone can mislead.
timed() { local name=$1; shift; /usr/bin/time -f "%U %S" -o "$W/$name.cpu" "$@"; }
if [ -z "${EXPLICIT_DIR:-}" ]; then
  rm -rf "$EXP"
  timed explicit "$BIN" "$exp_case" "$EXP" -cpu --threads 1 --quiet > "$W/explicit.log" 2>&1
fi
variant() {  # variant NAME SED-EXPRESSION: an implicit case edited by SED-EXPRESSION
  local f="$W/pois_$1_Def.xml"
  sed -e 's#<parameter key="DtFixed" value="0" />#<parameter key="DtFixed" value="1e-4" />#' -e "$2" \
    xml_cases/bingham_poiseuille2d_implicit_Def.xml > "$f"
  rm -rf "$W/$1"
  timed "$1" "$BIN" "$f" "$W/$1" -cpu --threads 1 --quiet > "$W/$1.log" 2>&1
}
variant lagged_jacobi ""
variant picard2_jacobi 's#key="ViscoImplicitPicard" value="0"#key="ViscoImplicitPicard" value="2"#'
variant lagged_chebyshev2 's#key="ViscoImplicitPrecond" value="jacobi"#key="ViscoImplicitPrecond" value="chebyshev" /><parameter key="ViscoImplicitPrecondDegree" value="2"#'
variant lagged_jacobi_courant 's#key="DtFixed" value="1e-4"#key="DtFixed" value="0"#'
[ -f "$CSV" ] || echo "date,machine,run,steps,wall_s,step_s,cpu_s,cg_iter_per_step_mean,cg_iter_per_step_max,residual_max,t,plug_mm_s,plug_vs_explicit_pct,rms_vs_explicit_pct,plug_vs_analytic_pct" > "$CSV"
row() {  # row NAME DIR
  for t in 0.01 0.06; do
    local cmp
    cmp=$($PY bench/poiseuille_profile.py "$2" "$EXP" --time $t | awk -F, '/^CSV/ {print $2","$4","$5","$6}')
    local cpu
    cpu=$(awk '{print $1 + $2}' "$W/$1.cpu" 2>/dev/null || echo nan)
    $PY - "$2/run.json" "$1" "$t" "$cmp" "$cpu" <<'PY' | tee -a "$CSV"
import datetime, json, sys
j = json.load(open(sys.argv[1]))
x = j.get("implicit_viscosity", {})
it = x.get("iterations_per_step", {"mean": 0, "max": 0})
uc, dexp, rms, dan = sys.argv[4].split(",")
print(f"{datetime.date.today()},{j['device']},{sys.argv[2]},{j['steps']},{j['wall_seconds']:.2f},{j['step_seconds']:.2f},"
      f"{sys.argv[5]},"
      f"{it['mean']:.1f},{it['max']},{x.get('residual_reached', {}).get('max', 0):.2e},{sys.argv[3]},{1e3 * float(uc):.4f},"
      f"{float(dexp):+.3f},{float(rms):.3f},{float(dan):+.2f}")
PY
  done
}
row explicit "$EXP"
for v in lagged_jacobi lagged_jacobi_courant picard2_jacobi lagged_chebyshev2; do row "$v" "$W/$v"; done
