#!/usr/bin/env bash
# Slump flow (xml_cases/slump3d_Def.xml) to rest, against Roussel & Coussot's stoppage relation
# (issue 4): for each dp in DPS and Papanastasiou m in MS, runs the case on ENGINE (cpu|gpu) until
# the kinetic energy falls below 1e-6 of its peak, then measures the spread radius at rest
# (bench/slump_spread.py). Prints CSV rows; appends them to $CSV with the date and machine.
# TIMEOUT (seconds) bounds each run.
#   ENGINE=gpu DPS="0.01 0.007" MS="100 1000" bench/slump_study.sh
# EDIT (a sed expression) changes the case for a variant, TAG names it in the run folder, CONFIG
# (default TAG) in the CSV's config column. RESUME (a snapshot in the run's folder): the run goes on
# from it (fibersph --resume) instead of starting afresh.
set -uo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
ENGINE=${ENGINE:-cpu}
PRECISION=${PRECISION:-double}
W=${W:-/tmp/fsph_slump}
CSV=${CSV:-bench/results/slump_study.csv}
THREADS=${THREADS:-2}
mkdir -p "$W" "$(dirname "$CSV")"
machine=$([ "$ENGINE" = gpu ] && nvidia-smi --query-gpu=name --format=csv,noheader | head -1 ||
          grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
[ -f "$CSV" ] || echo "date,machine,config,$(python3 bench/slump_spread.py --header)" > "$CSV"
python3 bench/slump_spread.py --header
status=0
for m in ${MS:-1000}; do
  sed -e "s#<HBP_m value=\"1000\" />#<HBP_m value=\"$m\" />#" -e "${EDIT:-}" xml_cases/slump3d_Def.xml > "$W/slump_m${m}_Def.xml"
  for dp in ${DPS:-0.01}; do
    name="slump${TAG:+_$TAG}_${ENGINE}_${PRECISION}_dp${dp}_m${m}"
    [ -n "${RESUME:-}" ] || rm -rf "$W/$name"
    if ${TIMEOUT:+timeout "$TIMEOUT"} "$BIN/fibersph" "$W/slump_m${m}_Def.xml" "$W/$name" -"$ENGINE" --precision "$PRECISION" --dp "$dp" \
         --threads "$THREADS" --quiet ${RESUME:+--resume "$RESUME"} > "$W/$name.log" 2>&1; then
      row=$(python3 bench/slump_spread.py "$W/$name" "$BIN/fibersph-measure" "$name") || { status=1; continue; }
      echo "$row"
      echo "$(date -u +%F),$machine,${CONFIG:-${TAG:-case}},$row" >> "$CSV"
    else
      echo "$name failed:"; tail -3 "$W/$name.log"; status=1
    fi
  done
done
exit $status
