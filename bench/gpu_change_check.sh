#!/usr/bin/env bash
# On the device machine, for a change to the GPU engine, in one call: the CPU/GPU parity of every
# case of xml_cases/ and of the explicit plastic-wall dam break (bench/plastic_wall_parity.sh) for
# each FIBERSPH_CELL_REACH of REACHES ("default": the engines' own choice), then the 3-D dam break
# timings of SPECS (label:bin_dir:reach, bench/gpu_time_builds.sh) at TIME_DPS. SAME_BITS (label:bin_dir ...,
# the first the reference) first checks that the builds' dam-break snapshots are byte-identical
# (bench/gpu_same_bits.sh); NCU_BINS (label:bin_dir ...) adds Nsight Compute on the Verlet interaction
# kernel (bench/gpu_ncu.sh) and PROFILE_BIN the synchronised per-part profile at 1 M (bench/gpu_check.sh).
# REACHES="" skips the parity; SORT1_CASES adds cases run with SymplecticSorts 1 (PARITY_DEFAULTS=0: those alone). STAGES orders the stages (default "same_bits parity timings ncu profile"):
# where device time is short, put the cheap ones first (what a stopped call wrote under $OUT comes back).
# A short table at the end.
#   SAME_BITS="old:.devbin_old new:.devbin" REACHES="default" SPECS="old:.devbin_old:3 new:.devbin:3" \
#     bench/gpu_change_check.sh   (carry .devbin and every bin_dir of SPECS and SAME_BITS)
set -uo pipefail
cd "$(dirname "$0")/.."
export LD_LIBRARY_PATH=$PWD/.devbin/lib
O=${OUT:-/tmp/fsph_out} && mkdir -p "$O"
nvidia-smi --query-gpu=name --format=csv,noheader | tee "$O/gpu.txt"
same_bits() {
  # shellcheck disable=SC2086
  [ -z "${SAME_BITS-}" ] || { OUT=$O bench/gpu_same_bits.sh $SAME_BITS; echo "same bits done (t=$SECONDS s)"; }
}
# SORT1_CASES (names of xml_cases/): copies with SymplecticSorts 1 join the parity (the predictor's kept cells).
sort1_cases() {
  mkdir -p /tmp/sort1
  for c in ${SORT1_CASES-}; do
    sed 's#<parameter key="StepAlgorithm" value="2"#<parameter key="SymplecticSorts" value="1" /><parameter key="StepAlgorithm" value="2"#' \
      "xml_cases/${c}_Def.xml" > "/tmp/sort1/${c}_sort1_Def.xml"
    grep -q SymplecticSorts "/tmp/sort1/${c}_sort1_Def.xml" && echo "/tmp/sort1/${c}_sort1_Def.xml"
  done
}
# The device's own arithmetic checks (tests/gpu: fsph_gpu_tests, copied by bench/prepare_device.sh).
math() {
  for b in ${MATH_BINS:-.devbin}; do
    echo "math $b: $("$b/fsph_gpu_tests" --gtest_brief=1 > "$O/math_$(basename "$b").txt" 2>&1 && echo pass || echo FAIL) (t=$SECONDS s)"
    grep -E "Failure|first failing|Expected|Which is" "$O/math_$(basename "$b").txt" | head
  done
}
parity() {
  for r in ${REACHES-default}; do
    env=() && [ "$r" = default ] || env=(FIBERSPH_CELL_REACH="$r")
    env "${env[@]}" OMP_NUM_THREADS="${PARITY_THREADS:-16}" CASES="$([ "${PARITY_DEFAULTS:-1}" = 0 ] || ls xml_cases/*_Def.xml) $(sort1_cases)" OUT="/tmp/fsph_parity_$r" \
      bench/plastic_wall_parity.sh > "$O/parity_reach_$r.txt" 2>&1
    echo "reach $r: parity $(grep -c ',PASS$' "$O/parity_reach_$r.txt") pass, $(grep -c ',FAIL' "$O/parity_reach_$r.txt") fail (t=$SECONDS s)"
    grep ',FAIL' "$O/parity_reach_$r.txt" | head
    cp "/tmp/fsph_parity_$r/parity.csv" "$O/parity_reach_$r.csv" 2> /dev/null
  done
  # the reach each engine took by default, from the parity runs' run.json
  grep -h '"cell_reach"' /tmp/fsph_work/*/gpu_single/run.json 2> /dev/null | sort | uniq -c | sed 's/^/gpu default /'
  grep -h '"cell_reach"' /tmp/fsph_work/*/cpu_single/run.json 2> /dev/null | sort | uniq -c | sed 's/^/cpu default /'
}
timings() {
  [ -z "${SPECS-}" ] || OUT=$O ROUNDS="${ROUNDS:-1}" TIME_DPS="${TIME_DPS:-0.0045 0.00283}" bench/gpu_time_builds.sh | tail -20
}
ncu() {
  for spec in ${NCU_BINS-}; do
    IFS=: read -r label bin <<< "$spec"
    mkdir -p "$O/ncu_$label"
    echo "ncu $label:"
    OUT=$O/ncu_$label BIN=$bin FORMS=verlet_cubic NCU_LIMIT_S=100 bench/gpu_ncu.sh > /dev/null
    grep -E "Duration|Executed Instructions  |Active Threads|Spilling Requests  |L1/TEX Hit|Issue Slots Busy" \
      "$O/ncu_$label/ncu_verlet_cubic.txt"
  done
}
profile() {
  [ -z "${PROFILE_BIN-}" ] || BIN=$PROFILE_BIN OUT=$O/profile PARITY_CASES= IMPLICIT_DPS= LBOX_DP= TIME_DPS=0.0045 \
    PROFILE_DP=0.0045 bench/gpu_check.sh 2>&1 | grep -A30 "^profile" | head -40
}
for stage in ${STAGES:-same_bits parity timings ncu profile}; do "$stage"; done
echo "t=$SECONDS s"
