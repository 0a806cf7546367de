#!/usr/bin/env bash
# Slump flow (issue 4): does inertia carry the spread past Roussel & Coussot's static relation?
# Runs the body-centred case with the mould lifted at each speed in SPEEDS (m/s; the case's is 0.3)
# over the same 0.36 m, with the plate's and mould's wall viscosity factor in SLIPS (1 no-slip, 0
# free slip), at each dp in DPS, all variants at once (THREADS each), through bench/slump_study.sh.
# Rows go to $CSV (default bench/results/slump_study.csv), tagged lift<V>_vbf<F>. REST (s, default 6):
# the time after the lift that TimeMax leaves for coming to rest.
#   ENGINE=cpu THREADS=2 DPS="0.02" SPEEDS="0.3 0.1 0.05" SLIPS="1 0" bench/slump_lift.sh
set -uo pipefail
cd "$(dirname "$0")/.."
W=${W:-/tmp/fsph_slump_lift}
mkdir -p "$W"
for dp in ${DPS:-0.02}; do
  for v in ${SPEEDS:-0.3 0.1 0.05}; do
    for f in ${SLIPS:-1}; do
      lift=$(python3 -c "print(f'{0.36 / $v:g}')")
      # TimeMax: the lift plus REST s to come to rest; no stop test before the mould is clear.
      tmax=$(python3 -c "print(f'{0.05 + 0.36 / $v + ${REST:-6}:g}')")
      edit="s|<mvrect id=\"2\" duration=\"1.2\">|<mvrect id=\"2\" duration=\"$lift\">|;s|<vel x=\"0\" y=\"0\" z=\"0.3\" />|<vel x=\"0\" y=\"0\" z=\"$v\" />|;s|<parameter key=\"TimeMax\" value=\"12.0\"|<parameter key=\"TimeMax\" value=\"$tmax\"|;s|<parameter key=\"StopKineticAfter\" value=\"0.5\"|<parameter key=\"StopKineticAfter\" value=\"$lift\"|;s|<parameter key=\"ViscoBoundFactor\" value=\"1\"|<parameter key=\"ViscoBoundFactor\" value=\"$f\"|"
      probe=$(sed -e "$edit" xml_cases/slump3d_Def.xml)
      for want in "fluid=\"2\"" "duration=\"$lift\"" "z=\"$v\"" "value=\"$tmax\"" "\"StopKineticAfter\" value=\"$lift\"" "\"ViscoBoundFactor\" value=\"$f\""; do
        grep -qF "$want" <<< "$probe" || { echo "the case edit for $want did not match"; exit 1; }
      done
      TAG="lift${v}_vbf$f" CONFIG="bcc_lattice_lift${v}m/s_vbf$f" EDIT="$edit" DPS=$dp W="$W/lift${v}_vbf$f" bench/slump_study.sh > "$W/lift${v}_vbf${f}_dp$dp.out" 2>&1 &
    done
  done
done
wait
cat "$W"/*.out
