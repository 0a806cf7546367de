#!/usr/bin/env bash
# On the device machine: times builds against each other in one call (bench/gpu_check.sh's 3-D dam
# break timings, no parity), each given as label:bin_dir:cell_reach, run in turn, twice
# (ROUNDS, default 2: first, last, first, last...) so that drift of the card shows. Rows to $OUT/build_timings.csv.
#   SPECS="main:.devbin_old:2 new:.devbin:2 new_r3:.devbin:3" TIME_DPS=0.0045 bench/gpu_time_builds.sh
set -uo pipefail
cd "$(dirname "$0")/.."
OUT=${OUT:-/tmp/fsph_out}
mkdir -p "$OUT"
csv="$OUT/build_timings.csv"
echo "round,label,bin,reach,form,dp,particles,precision,ns_per_particle_step,bytes_per_particle,step_seconds" > "$csv"
for round in $(seq "${ROUNDS:-2}"); do
  for spec in ${SPECS:?label:bin:reach ...}; do
    IFS=: read -r label bin reach <<< "$spec"
    o="/tmp/fsph_tb/$label.$round" && mkdir -p "$o"
    FIBERSPH_CELL_REACH=$reach OUT="$o" BIN="$bin" PARITY_CASES= IMPLICIT_DPS= LBOX_DP= PROFILE_DP= \
      TIME_DPS="${TIME_DPS:-0.0045}" bench/gpu_check.sh > "$o/log" 2>&1
    tail -n +2 "$o/timings.csv" | sed "s#^#$round,$label,$bin,$reach,#" >> "$csv"
  done
done
if command -v column >/dev/null; then column -s, -t < "$csv" | cut -c1-140; else cat "$csv"; fi  # the device has no column
