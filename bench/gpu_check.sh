#!/usr/bin/env bash
# On the device machine: CPU/GPU parity for every case in xml_cases/, then GPU timings of the
# 3-D dam break at about 0.2, 1, 4 and 16 M particles. Needs the binaries in .devbin/ (built
# here with bench/prepare_device.sh). Prints a short table (CSV copies in $OUT; run logs in
# /tmp/fsph_work). PARITY_CASES="", PROFILE_DP="", IMPLICIT_DPS="", LBOX_DP="" or FORMS="" skip those parts. The cases
# with ViscoImplicit 1 (bingham_*_implicit) are the parity check of the implicit viscous solver.
set -uo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-.devbin}  # a second build (e.g. a change to time against this one)
export LD_LIBRARY_PATH="$PWD/$BIN/lib:${LD_LIBRARY_PATH:-}"
OUT=${OUT:-/tmp/fsph_out}
W=/tmp/fsph_work
mkdir -p "$OUT" "$W"
STEPS=${PARITY_STEPS:-300}
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$OUT/gpu.txt"
echo "== parity ($STEPS steps)"
status=0
: > "$OUT/parity.csv"
for c in ${PARITY_CASES-xml_cases/*_Def.xml}; do
  name=$(basename "$c" _Def.xml)
  if grep -q 'key="NNViscousFirstMoment" value="1"' "$c"; then  # CPU only for now: the rest of the case
    sed 's#key="NNViscousFirstMoment" value="1"#key="NNViscousFirstMoment" value="0"#' "$c" > "$W/${name}_Def.xml"
    c="$W/${name}_Def.xml"; echo "$name: parity without NNViscousFirstMoment (the GPU engine refuses it)"
  fi
  # Implicit viscosity at a tight CG tolerance: at the cases' 1e-6 two correct runs part by where their
  # solves stop (the smooth mode's error, carried by the initial guess, builds up over the steps): the
  # CPU engine alone, single, cell reach 3 against 2, parts by 1.9e-6 dp in 300 steps on the implicit
  # Poiseuille, 1.3e-7 at 1e-10 (bench/results/gpu_parity.md, session 28). PARITY_IMPLICIT_TOL= keeps the case's.
  itol=${PARITY_IMPLICIT_TOL-1e-10}
  if [ -n "$itol" ] && grep -q 'key="ViscoImplicit" value="1"' "$c"; then
    sed -e '/key="ViscoImplicitTolerance"/d' \
      -e "s#\(<parameter key=\"ViscoImplicit\" value=\"1\"[^>]*/>\)#\1<parameter key=\"ViscoImplicitTolerance\" value=\"$itol\" />#" \
      "$c" > "$W/${name}_tol_Def.xml"
    c="$W/${name}_tol_Def.xml"
    grep -q "key=\"ViscoImplicitTolerance\" value=\"$itol\"" "$c" || { echo "$name: the tolerance edit did not match"; status=1; continue; }
    echo "$name: parity at ViscoImplicitTolerance $itol"
  fi
  for e in cpu gpu; do
    for p in single double; do
      $BIN/fibersph "$c" "$W/$name/${e}_$p" -$e --precision $p --max-steps "$STEPS" --tout 1e9 --quiet \
        > "$W/$name.${e}_$p.log" 2>&1 || { echo "$name $e $p failed:"; tail -3 "$W/$name.${e}_$p.log"; status=1; }
    done
  done
  python3 bench/parity.py "$name" "$W/$name/cpu_single" "$W/$name/cpu_double" "$W/$name/gpu_single" \
    "$W/$name/gpu_double" | tee -a "$OUT/parity.csv" || status=1
done
# Implicit viscosity (issue 7): the cases with ViscoImplicit on ran above; the CG iterations per step
# must agree between the engines too (same operator, same recurrence, sums in double on both).
echo "== implicit viscosity solver (cases with ViscoImplicit 1)"
for c in ${PARITY_CASES-xml_cases/*_Def.xml}; do
  grep -q 'key="ViscoImplicit" value="1"' "$c" || continue
  name=$(basename "$c" _Def.xml)
  python3 - "$name" "$W/$name" <<'PY' | tee -a "$OUT/implicit_parity.txt"
import json, os, sys
name, d = sys.argv[1], sys.argv[2]
for run in ("cpu_single", "gpu_single", "cpu_double", "gpu_double"):
    j = json.load(open(os.path.join(d, run, "run.json")))
    x = j["implicit_viscosity"]
    print(f"{name} {run}: {j['steps']} steps, CG iterations per step mean {x['iterations_per_step']['mean']:.2f} "
          f"max {x['iterations_per_step']['max']}, residual reached max {x['residual_reached']['max']:.2e}, "
          f"{j['step_seconds']:.2f} s, status {j['status']}")
PY
done
# GPU time per step of the implicit Bingham dam break (2-D, m = 100 s) at growing resolution, with
# each preconditioner: Chebyshev needs fewer CG iterations (fewer global sums, each a host sync)
# but more operator applications; on the CPU Jacobi is faster (bench/results/implicit_precond.md).
if [ -n "${IMPLICIT_DPS-0.0025 0.00125 0.000625}" ]; then
  echo "== implicit timings: bingham_dambreak2d_implicit, ${TIME_STEPS:-200} steps"
  echo "dp,particles,precision,precond,ns_per_particle_step,cg_iterations_per_step,applications_per_step,step_seconds" | tee "$OUT/implicit_timings.csv"
  for pc in jacobi:1 chebyshev:2 chebyshev:4; do
    f="$W/dambreak_implicit_${pc%%:*}${pc##*:}_Def.xml"
    sed "s#<parameter key=\"ViscoImplicitPicard\"#<parameter key=\"ViscoImplicitPrecond\" value=\"${pc%%:*}\" /><parameter key=\"ViscoImplicitPrecondDegree\" value=\"${pc##*:}\" /><parameter key=\"ViscoImplicitPicard\"#" \
      xml_cases/bingham_dambreak2d_implicit_Def.xml > "$f"
    for dp in ${IMPLICIT_DPS-0.0025 0.00125 0.000625}; do
      d="$W/implicit_$dp"
      rm -rf "$d"
      if $BIN/fibersph "$f" "$d" -gpu --precision single --dp $dp --max-steps "${TIME_STEPS:-200}" --tout 1e9 --quiet \
           > "$W/implicit_$dp.log" 2>&1; then
        python3 - "$d/run.json" "$dp" "$pc" <<'PY' | tee -a "$OUT/implicit_timings.csv"
import json, sys
j = json.load(open(sys.argv[1]))
x = j["implicit_viscosity"]
print(f"{sys.argv[2]},{j['particles']['total']},single,{sys.argv[3]},{j['ns_per_particle_step']:.3f},"
      f"{x['iterations_per_step']['mean']:.2f},{x['operator_applications'] / j['steps']:.2f},{j['step_seconds']:.2f}")
PY
      else
        echo "$dp,$pc,failed"; tail -3 "$W/implicit_$dp.log"; status=1
      fi
      rm -rf "$d"
    done
  done
fi
# The L-box (m = 100 s, implicit viscosity) near 1 M particles (issue 7's target: 0.6 s in under
# 10 minutes on one GPU): LBOX_STEPS steps, extrapolated to 0.6 s by bench/lbox_gpu_rate.sh.
if [ -n "${LBOX_DP-0.00168}" ]; then
  echo "== implicit L-box, dp ${LBOX_DP-0.00168}, ${LBOX_STEPS:-300} steps"
  ENGINE=gpu BIN=$BIN DPS="${LBOX_DP-0.00168}" STEPS="${LBOX_STEPS:-300}" W="$W/lbox_rate" bench/lbox_gpu_rate.sh \
    > "$OUT/lbox_implicit.csv"
  cat "$OUT/lbox_implicit.csv"
  grep -q failed "$OUT/lbox_implicit.csv" && status=1
fi
# The two formulations of the issue's targets, made from the case by switching its parameters.
echo "== timings: 3-D dam break, ${TIME_STEPS:-200} steps"
echo "form,dp,particles,precision,ns_per_particle_step,bytes_per_particle,step_seconds" | tee "$OUT/timings.csv"
for form in ${FORMS-verlet_cubic symplectic_wendland}; do
  c=$(bench/form_case.sh $form "$W")
  for dp in ${TIME_DPS:-0.0075 0.0045 0.0028 0.00175}; do
    for p in single ${TIME_DOUBLE:+double}; do
      d="$W/bench_${form}_${dp}_${p}"
      rm -rf "$d"
      if $BIN/fibersph "$c" "$d" -gpu --precision $p --dp $dp --max-steps "${TIME_STEPS:-200}" \
           --tout 1e9 --quiet > "$W/bench_${form}_$dp.$p.log" 2>&1; then
        python3 - "$d/run.json" "$form,$dp" "$p" <<'PY' | tee -a "$OUT/timings.csv"
import json, sys
j = json.load(open(sys.argv[1]))
print(f"{sys.argv[2]},{j['particles']['total']},{sys.argv[3]},{j['ns_per_particle_step']:.3f},{j['bytes_per_particle']:.0f},{j['step_seconds']:.2f}")
PY
      else
        echo "$form,$dp,failed,$p"; tail -3 "$W/bench_${form}_$dp.$p.log"; status=1
      fi
      rm -rf "$d"
    done
  done
  # Where the time goes, at the profile resolution (every launch synchronised and timed).
  if [ -n "${PROFILE_DP-0.0045}" ]; then
    d="$W/profile_$form"
    FIBERSPH_PROFILE=1 $BIN/fibersph "$c" "$d" -gpu --precision single --dp "${PROFILE_DP:-0.0045}" \
      --max-steps "${TIME_STEPS:-200}" --tout 1e9 --quiet > "$W/profile_$form.log" 2>&1 || status=1
    cp "$d/run.json" "$OUT/profile_$form.json" 2>/dev/null
    python3 - "$d/run.json" "$form" <<'PY' | tee -a "$OUT/profile.txt"
import json, sys
j = json.load(open(sys.argv[1]))
n, steps = j['particles']['total'], j['steps']
print(f"profile {sys.argv[2]}: {n} particles, {steps} steps, {j['ns_per_particle_step']:.3f} ns/particle/step (synchronised)")
for e in j['profile']:
    print(f"  {e['what']:<40s} {e['seconds'] * 1e9 / (n * steps):7.3f} ns  {100 * e['share_of_steps']:5.1f} %  {e['calls']} calls")
PY
  fi
done
exit $status
