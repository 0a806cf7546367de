#!/usr/bin/env bash
# One device call of LIM seconds (carry .devpack.tgz from bench/prepare_all_devbins.sh), most needed first,
# every stage writing under $OUT as it goes so that a call cut short still returns what ran:
#  1. meanwhile on one card: the CPU/GPU parity of every case of xml_cases/ and of the explicit plastic-wall
#     dam break (bench/plastic_wall_parity.sh; PARITY_CASES narrows it) and the thin-layer piles relaxing
#     to rest (bench/slump_equilibrium_device.sh, EQ_SPECS, issue 4);
#  2. alone on the card: the builds' timings and the variants' bits (bench/gpu_pending.sh, TIMING_SPECS);
#  3. SymplecticSorts 1 parity and timing (bench/sort_once_device.sh) in the last SORT_S seconds (0: none).
#   LIM=540 bench/gpu_call.sh
set -u
cd "$(dirname "$0")/.."
[ -f .devpack.tgz ] && tar xzf .devpack.tgz
O=${OUT:-/tmp/fsph_out} && mkdir -p "$O"
LIM=${LIM:-540}
nvidia-smi --query-gpu=name --format=csv,noheader | tee "$O/gpu.txt"
[ "${EQ_SPECS-}" = none ] || (OUT=$O SPECS="${EQ_SPECS:-3:0.007 1.5:0.01}" TMAX=${EQ_TMAX:-30} LIMIT_S=${EQ_LIMIT_S:-300} \
  bench/slump_equilibrium_device.sh > "$O/eq.txt" 2>&1; echo "eq exit $? t=$SECONDS" >> "$O/eq.txt") &
eq=$!  # EQ_SPECS=none: no piles
# The CPU runs of the parity on 8 threads: beside the piles' processes, 16 threads took one 2-D case 322 s instead of 5.
OMP_NUM_THREADS=${PARITY_THREADS:-8} CASES="${PARITY_CASES:-$(ls xml_cases/*_Def.xml)}" OUT=/tmp/gpu_call_pwall bench/plastic_wall_parity.sh > "$O/pwall.txt" 2>&1
echo "pwall exit $? t=$SECONDS" >> "$O/pwall.txt"
echo "parity: $(grep -c ',PASS$' "$O/pwall.txt") pass, $(grep -c ',FAIL' "$O/pwall.txt") fail"; grep ',FAIL' "$O/pwall.txt" | head
wait $eq
cat "$O/eq.txt"
SPECS="${TIMING_SPECS:-new:.devbin:2 main:.devbin_old:2 new_r3:.devbin:3 row48:.devbin_row48:2 r56:.devbin_r56:2}" \
  SAME_BITS="${SAME_BITS-row48:.devbin_row48 r56:.devbin_r56}" NCU=0 PARITY=0 COARSE=0 FINE=0 END=0 \
  OUT=$O timeout $((LIM - ${SORT_S:-140} - 10 - SECONDS)) bash bench/gpu_pending.sh 2>&1 | tail -30
echo "timings t=$SECONDS"
L=$((LIM - 10 - SECONDS))
[ "${SORT_S:-140}" -gt 0 ] && [ $L -gt 60 ] && { OUT=/tmp/gpu_call_sort1 timeout $L bench/sort_once_device.sh > "$O/sort1.txt" 2>&1; echo "sort1 exit $? t=$SECONDS" >> "$O/sort1.txt"; tail -12 "$O/sort1.txt"; }
ls -R "$O" | head -40
