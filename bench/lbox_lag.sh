#!/usr/bin/env bash
# Why the fine L-box runs behind (issue 6): the case at each dp in DPS, for each CG tolerance in
# TOLS and wall factor (ViscoBoundFactor) in VBFS, through bench/lbox_resolution.sh on ENGINE.
# Rows go to $CSV with the variant in the first column; front curves to $W/front_<variant>_dp<dp>.csv.
#   ENGINE=gpu BIN=.devbin DPS="0.01 0.005" TOLS="1e-4 1e-3" VBFS="0.1 0" bench/lbox_lag.sh
set -uo pipefail
cd "$(dirname "$0")/.."
W=${W:-/tmp/fsph_lbox_lag}
CSV=${CSV:-bench/results/lbox_lag.csv}
BIN=${BIN:-build/bin}
mkdir -p "$W" "$(dirname "$CSV")"
status=0
for tol in ${TOLS:-1e-4}; do
  for vbf in ${VBFS:-0.1}; do
    v="tol${tol}_vbf$vbf"
    sed -e "s#\"ViscoImplicitTolerance\" value=\"1e-4\"#\"ViscoImplicitTolerance\" value=\"$tol\"#" \
        -e "s#\"ViscoBoundFactor\" value=\"0.1\"#\"ViscoBoundFactor\" value=\"$vbf\"#" \
        xml_cases/lbox/lbox_Def.xml > "$W/lbox_${v}_Def.xml"
    for want in "\"ViscoImplicitTolerance\" value=\"$tol\"" "\"ViscoBoundFactor\" value=\"$vbf\""; do
      grep -qF "$want" "$W/lbox_${v}_Def.xml" || { echo "the case edit for $want did not match"; exit 1; }
    done
    rows="$W/$v.csv"  # (prefix assignments expand in order: W must be set last)
    CASE="$W/lbox_${v}_Def.xml" CSV="$rows" BIN="$BIN" W="$W/$v" bench/lbox_resolution.sh || status=1
    for d in "$W/$v"/*_dp*; do
      [ -f "$d/run.json" ] && "$BIN/fibersph-measure" front "$d" --out "$W/front_${v}_dp${d##*_dp}.csv" > /dev/null
    done
    [ -f "$CSV" ] || echo "variant,$(head -1 "$rows")" > "$CSV"
    tail -n +2 "$rows" | sed "s#^#$v,#" >> "$CSV"
    rm -f "$rows"
  done
done
exit $status
