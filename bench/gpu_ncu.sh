#!/usr/bin/env bash
# On the device machine: Nsight Compute on the interaction kernel of the 3-D dam break (1 M
# particles, single), one launch per formulation, to see what bounds it (occupancy, warp stalls,
# L1/L2 traffic, local memory). BIN (default .devbin), FORMS, DP, SETS (ncu sections). Reports to $OUT.
set -uo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-.devbin}
export LD_LIBRARY_PATH="$PWD/$BIN/lib:${LD_LIBRARY_PATH:-}"
OUT=${OUT:-/tmp/fsph_out}
W=/tmp/fsph_ncu
mkdir -p "$OUT" "$W"
NCU=$(command -v ncu || ls /opt/nvidia/nsight-compute/*/ncu /usr/local/cuda/bin/ncu 2>/dev/null | head -1)
[ -n "$NCU" ] || { echo "gpu_ncu.sh: no ncu on this machine"; exit 1; }
sections=""
for s in ${SETS:-SpeedOfLight Occupancy LaunchStats WarpStateStats MemoryWorkloadAnalysis SchedulerStats InstructionStats}; do
  sections="$sections --section $s"
done
for form in ${FORMS:-verlet_cubic symplectic_wendland}; do
  c=$(bench/form_case.sh "$form" "$W")
  # The interaction runs in the generic for_each_kernel: match the functor in its demangled name.
  # Skip the first launches (start-up, first sort) and profile one interaction launch mid-run.
  timeout "${NCU_LIMIT_S:-150}" "$NCU" --clock-control none --kernel-name-base demangled -k regex:InteractionBody --launch-skip 10 --launch-count 1 $sections \
    $BIN/fibersph "$c" "$W/run_$form" -gpu --precision single --dp "${DP:-0.0045}" --max-steps 20 --tout 1e9 --quiet \
    > "$OUT/ncu_$form.txt" 2>&1
  echo "$form: ncu exit status $?"
  grep -E "Duration|Registers Per|Achieved Occupancy|Theoretical Occupancy|Memory Throughput|Compute \(SM\) Throughput|L1/TEX Hit|L2 Hit|Local|Stall|Issued Ipc|Warp Cycles Per Issued" "$OUT/ncu_$form.txt" | head -30
done
