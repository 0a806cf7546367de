#!/usr/bin/env bash
# On the device machine (.devbin carried): the thin-layer piles of bench/slump_equilibrium.py on the GPU,
# all at once, each to rest (kinetic energy below STOP of its peak) or TMAX, then R(t) against Roussel &
# Coussot and the shape at rest (bench/slump_profile.py) to $OUT/eq_<S>_<dp>.txt. LIMIT_S stops every run
# (each keeps its snapshots: the measures still come).
# ENGINE="-cpu --threads 1" runs them here.
#   SPECS="3:0.01 3:0.007 1.5:0.007" TMAX=10 bench/slump_equilibrium_device.sh
set -uo pipefail
cd "$(dirname "$0")/.."
export LD_LIBRARY_PATH=$PWD/.devbin/lib
OUT=${OUT:-/tmp/fsph_out}
W=/tmp/slump_eq && rm -rf "$W" && mkdir -p "$W" "$OUT"
py=${PY:-python3}  # the device's python3 has numpy
for spec in ${SPECS:?S:dp ...}; do
  IFS=: read -r s dp <<< "$spec"
  n="${s}_${dp}"
  $py bench/slump_equilibrium.py case "$dp" "$s" "$W/eq_${n}_Def.xml" "${TMAX:-10}" "${STOP:-1e-5}" > "$W/$n.log"
  (timeout -s INT "${LIMIT_S:-400}" .devbin/fibersph "$W/eq_${n}_Def.xml" "$W/r_$n" ${ENGINE:--gpu} --tout "${TOUT:-0.5}" --quiet \
     >> "$W/$n.log" 2>&1) &
done
wait
for spec in $SPECS; do
  IFS=: read -r s dp <<< "$spec"
  n="${s}_${dp}"
  { cat "$W/$n.log"
    $py bench/slump_equilibrium.py measure "$W/r_$n" .devbin/fibersph-measure
    $py bench/slump_profile.py "$W/r_$n" | tail -6; } > "$OUT/eq_$n.txt" 2>&1
  tail -4 "$OUT/eq_$n.txt"
done
