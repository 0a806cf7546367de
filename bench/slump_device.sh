#!/usr/bin/env bash
# One device call for the slump flow (issue 4), all runs at once on the GPU (wall times indicative):
# at dp 0.01 the mould lifted at 0.3, 0.1 and 0.05 m/s with no-slip walls and at 0.3 m/s with
# free slip (COARSE_SLIPS: the wall factors of that run; SPEEDS_A=none: only it); at dp 0.007 (FINE=0 leaves it out) the case (0.3 m/s) with no-slip and free-slip walls (FINE_SLIPS)
# and REST s after the lift to come to rest. COARSE=0 leaves out the dp 0.01 runs.
# Rows (bench/slump_study.sh's columns) land in $OUT/slump_device.tgz.
set -uo pipefail
cd "$(dirname "$0")/.."
export LD_LIBRARY_PATH=$PWD/.devbin/lib
R=/tmp/slump_device && rm -rf "$R" && mkdir -p "$R"
nvidia-smi --query-gpu=name --format=csv,noheader | tee "$R/gpu.txt"
echo "date,machine,config,$(python3 bench/slump_spread.py --header)" > "$R/slump.csv"  # before the runs race to write it
run() { ENGINE=gpu BIN=.devbin CSV="$R/slump.csv" W="/tmp/sl_$1" timeout "${LIMIT_S:-560}" bench/slump_lift.sh > "$R/$1.log" 2>&1; }
if [ "${COARSE:-1}" = 1 ]; then
  [ "${SPEEDS_A-}" = none ] || { DPS=0.01 SPEEDS="${SPEEDS_A:-0.3 0.1 0.05}" SLIPS=1 run a & }
  DPS=0.01 SPEEDS=0.3 SLIPS="${COARSE_SLIPS:-0}" run b &
fi
[ "${FINE:-1}" = 1 ] && { DPS=0.007 SPEEDS=0.3 SLIPS="${FINE_SLIPS:-1 0}" REST=${REST:-10} run c & }
wait
cat "$R/slump.csv" | cut -d, -f3,7,10-19,22
tar czf "${OUT:-/tmp}/slump_device.tgz" -C /tmp slump_device
