#!/usr/bin/env bash
# Which fluid particles the L-box loses, and where (issue 6: the 1.11 M particle GPU run excluded
# 6066 as out of the domain; dp 0.01 on the CPU excludes none). Runs xml_cases/lbox/lbox_Def.xml at
# each dp in DPS and precision in PRECISIONS on ENGINE, prints run.json's exclusion counts and the
# front at 0.6 s; KEEP=1 copies the snapshots to $OUT/<run> for bench/lbox_lost.py.
#   ENGINE=gpu BIN=.devbin DPS="0.006" PRECISIONS="single double" KEEP=1 bench/lbox_exclusions.sh
set -uo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
ENGINE=${ENGINE:-cpu}
W=${W:-/tmp/fsph_lbox_exclusions}
OUT=${OUT:-$W/out}
mkdir -p "$W" "$OUT"
export LD_LIBRARY_PATH="$PWD/$BIN/lib:${LD_LIBRARY_PATH:-}"  # the device image lacks pugixml (bench/prepare_device.sh)
echo "engine,precision,dp,particles,fluid,excluded,out_of_domain,density_out_of_range,not_finite,front_0.6_m,wall_s"
for dp in ${DPS:-0.006}; do
  for p in ${PRECISIONS:-single double}; do
    name="${ENGINE}_${p}_dp$dp"
    rm -rf "${W:?}/$name"
    if ! "$BIN/fibersph" xml_cases/lbox/lbox_Def.xml "$W/$name" -"$ENGINE" --precision "$p" --dp "$dp" \
         --threads "${THREADS:-2}" --quiet > "$W/$name.log" 2>&1; then
      echo "$name failed:"; tail -3 "$W/$name.log"; continue
    fi
    front=$("$BIN/fibersph-measure" front "$W/$name" | awk -F, 'NR > 1 && ($1 - 0.6)^2 < 1e-4 {print $2}')
    python3 - "$W/$name/run.json" "$ENGINE,$p,$dp" "$front" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
e, n = j["excluded"], j["particles"]
print(",".join(str(v) for v in [sys.argv[2], n["total"], n["fluid"], e["total"], e["out_of_domain"],
                                 e["density_out_of_range"], e["not_finite"], sys.argv[3], round(j["wall_seconds"], 1)]))
PY
    [ "${KEEP:-0}" = 1 ] && mkdir -p "$OUT/$name" && cp "$W/$name"/*.fsph "$W/$name/run.json" "$OUT/$name/"
  done
done
