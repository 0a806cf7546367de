#!/usr/bin/env bash
# On the device machine, one call of under 10 minutes: the GPU measurements still owed (issues 3
# and 4, sessions 9-10), most needed first, results streamed to $OUT (8 files at most come back).
#  1. timings of the builds against each other (bench/gpu_time_builds.sh): MAIN_BIN (built before
#     the neighbour cut 8df4fb0), CUT_BIN (af8cd85: the cut, before the pair-body divisions) and
#     .devbin (this checkout), at reach 2 and 3;
#     and the pair-loop variants of bench/pair_variants.txt that were carried (VARIANTS overrides the
#     labels; built by bench/build_variants.sh);
#  1b. (NCU=1, the default) Nsight Compute on the interaction kernel (bench/gpu_ncu.sh), to $OUT/ncu.txt;
#  1c. the variants' snapshots against .devbin's, byte for byte (bench/gpu_same_bits.sh; SAME_BITS overrides);
#  2. CPU/GPU parity of every case in xml_cases/ and of the explicit Bingham dam break with the
#     plastic wall, through bench/plastic_wall_parity.sh, on .devbin;
#  3. meanwhile (after the timings, which it would disturb), the slump runs of bench/slump_device.sh,
#     then each run's shape at rest (bench/slump_profile.py) and its fluid positions.
# Here, first: BASELINES="old:10252e6 cut:af8cd85" LABELS="row48 r56" bench/prepare_all_devbins.sh (this checkout,
# .devbin_old, .devbin_cut and the variants, packed into .devpack.tgz); carry .devpack.tgz, this script unpacks it. END (s, default 560): when the slump runs are stopped. PARITY=0: no parity stage. COARSE=0 FINE=0: no slump runs.
set -u
cd "$(dirname "$0")/.."
[ -f .devpack.tgz ] && tar xzf .devpack.tgz
OUT=${OUT:-/tmp/fsph_out}
export OUT
mkdir -p "$OUT"
T0=$(date +%s)
R=/tmp/gpu_pending && rm -rf "$R" && mkdir -p "$R"
elapsed() { echo "t=$(( $(date +%s) - T0 )) s"; }
nvidia-smi --query-gpu=name --format=csv,noheader
# The pair-loop variants of bench/build_variants.sh that were carried (.devbin_<label>) join the
# timings and must give .devbin's snapshots byte for byte.
variants=""
for v in ${VARIANTS:-$(grep -v '^#' bench/pair_variants.txt | cut -d: -f1)}; do [ -x ".devbin_$v/fibersph" ] && variants="$variants $v"; done
ROUNDS=1 SPECS="${SPECS:-main:${MAIN_BIN:-.devbin_old}:2 cut:${CUT_BIN:-.devbin_cut}:2 new:.devbin:2 new_r3:.devbin:3$(for v in $variants; do printf ' %s:.devbin_%s:2' "$v" "$v"; done)}" \
  bench/gpu_time_builds.sh 2>&1 | tail -20
elapsed
# 1b. Nsight Compute on one interaction launch per formulation of .devbin (NCU=0 skips), one file back.
if [ "${NCU:-1}" = 1 ]; then
  OUT=$R/ncu bench/gpu_ncu.sh 2>&1 | tail -40
  cat "$R"/ncu/ncu_*.txt > "$OUT/ncu.txt" 2>/dev/null
  elapsed
fi
SAME_BITS=${SAME_BITS-$(for v in $variants; do printf '%s:.devbin_%s ' "$v" "$v"; done)}
[ -n "$SAME_BITS" ] && { bench/gpu_same_bits.sh new:.devbin $SAME_BITS | tail -20; elapsed; }
slumps=$([ "${COARSE:-1}${FINE:-1}" = 00 ] && echo 0 || echo 1)  # COARSE=0 FINE=0: no slump stage, no files for it
if [ "$slumps" = 1 ]; then
  (OUT=$R SPEEDS_A="${SPEEDS_A:-0.3 0.1}" COARSE=${COARSE:-1} FINE=${FINE:-1} REST=${REST:-6} LIMIT_S=$(( ${END:-560} - $(date +%s) + T0 )) \
    bench/slump_device.sh > "$R/slump.out" 2>&1) &
  slump=$!
  (while sleep 10; do cp /tmp/slump_device/slump.csv "$OUT/" 2>/dev/null; done) > /dev/null 2>&1 &
  copier=$!
fi
if [ "${PARITY:-1}" = 1 ]; then
  CASES="$(ls xml_cases/*_Def.xml)" OUT=$R/parity bench/plastic_wall_parity.sh > "$OUT/parity.txt" 2>&1
  echo "parity exit status $?"
  grep -i "fail" "$OUT/parity.txt" | head
  elapsed
fi
if [ "$slumps" = 1 ]; then
  wait $slump
  kill $copier
  tail -12 "$R/slump.out"
  cp /tmp/slump_device/slump.csv "$R/slump_device.tgz" "$OUT/" 2>/dev/null
  mkdir -p "$R/shapes"
  for d in /tmp/sl_*/*/slump_*/; do
    n=$(basename "$d")
    cp "$d/run.json" "$R/shapes/$n.json"
    python3 bench/slump_profile.py "$d" --bin 1.5 --save "$R/shapes/$n.npz" | grep "^#"
  done 2>&1 | tee "$OUT/slump_profiles.txt"
  tar czf "$OUT/slump_shapes.tgz" -C "$R" shapes
fi
elapsed
ls "$OUT"
