#!/usr/bin/env bash
# Cost of carrying fibres: the 3-D dam break with and without a fibres element on its fluid
# (IBOF, viscosity factor off so only the orientation work differs). Appends to
# bench/results/fibre_cost.csv with machine and date.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
RES=bench/results/fibre_cost.csv
[ -f "$RES" ] || echo "date,machine,dp,particles,steps,closure,ns_per_particle_step_without,ns_per_particle_step_with,ratio" > "$RES"
machine="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //;s/,/ /g'), $(nproc) cores"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
DP=${DP:-0.0135}; STEPS=${STEPS:-60}
for closure in ${CLOSURES:-ibof linear}; do
  sed "s|        </parameters>|        </parameters>\n        <special><fibres mkfluid=\"0\"><volumefraction value=\"0.005\"/><aspectratio value=\"50\"/><interaction value=\"0.01\"/><closure value=\"$closure\"/><viscosity value=\"none\"/></fibres></special>|" \
    xml_cases/dambreak3d_Def.xml > "$W/fibres_Def.xml"
  ns() { python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print(j['ns_per_particle_step'], j['particles']['total'])" "$1/run.json"; }
  ./build/bin/fibersph xml_cases/dambreak3d_Def.xml "$W/a" --dp "$DP" --max-steps "$STEPS" --tout 1e9 --quiet 2>/dev/null
  ./build/bin/fibersph "$W/fibres_Def.xml" "$W/b" --dp "$DP" --max-steps "$STEPS" --tout 1e9 --quiet 2>/dev/null
  read -r a n <<< "$(ns "$W/a")"; read -r b _ <<< "$(ns "$W/b")"
  row="$(date +%F),$machine,$DP,$n,$STEPS,$closure,$(printf %.1f "$a"),$(printf %.1f "$b"),$(python3 -c "print(f'{$b/$a:.3f}')")"
  echo "$row" | tee -a "$RES"
  rm -rf "$W/a" "$W/b"
done
