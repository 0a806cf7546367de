#!/usr/bin/env bash
# On the device machine: the slump case as it stands (xml_cases/slump3d_Def.xml) on the GPU at each
# dp of DPS, one run after the other so that each has the card (implicit runs sharing it slow each
# other most), all within LIMIT_S s. For each run $OUT/dp<DP>_<PRECISION>/ gets what
# tests/validation/test_slump.cpp checks with FIBERSPH_SLUMP_RUN (run.json, the snapshot at 1 s, the
# last one), and fibersph-measure spread of the last snapshot is printed. A run cut by LIMIT_S comes
# back as it stands; carried back as .slump_val/dp<DP>_<PRECISION>/, the next call resumes it.
#   DPS="0.01 0.007" PRECISION=double LIMIT_S=540 bench/slump_validation_device.sh   (carry [".devbin"])
set -uo pipefail
cd "$(dirname "$0")/.."
export LD_LIBRARY_PATH=$PWD/.devbin/lib
OUT=${OUT:-/tmp/fsph_out} && mkdir -p "$OUT"
P=${PRECISION:-double} end=$((SECONDS + ${LIMIT_S:-540}))
nvidia-smi --query-gpu=name --format=csv,noheader
for dp in ${DPS:-0.01 0.007}; do
  name=dp${dp}_$P run=/tmp/slump_val/$name resume=""
  rm -rf "$run" && mkdir -p "$run"
  if ls .slump_val/"$name"/part_*.fsph > /dev/null 2>&1; then
    cp .slump_val/"$name"/part_*.fsph "$run/" && resume=$(ls "$run"/part_*.fsph | sort | tail -1)
    echo "$name: resuming from $(basename "$resume")"
  fi
  left=$((end - SECONDS))
  [ $left -gt 30 ] || { echo "$name: no time left"; continue; }
  start=$SECONDS
  timeout $left .devbin/fibersph xml_cases/slump3d_Def.xml "$run" -gpu --precision "$P" --dp "$dp" --quiet \
    ${resume:+--resume "$resume"} > "/tmp/slump_val/$name.log" 2>&1
  echo "$name: exit $? after $((SECONDS - start)) s"
  mkdir -p "$OUT/$name"
  # the snapshot at 1 s (TimeOut 0.1: part_0010) for the test's no-recoil check, and the last
  last=$(ls "$run"/part_*.fsph 2> /dev/null | sort | tail -1)
  cp "$run/run.json" $([ -f "$run/part_0010.fsph" ] && echo "$run/part_0010.fsph") $last "$OUT/$name/" 2> /dev/null
  ${PYTHON:-python3} -c "import json, sys; j = json.load(open(sys.argv[1])); print(j['status'], '| t', j['simulated_time'], '| steps', j['steps'], '| wall', j['wall_seconds'])" "$run/run.json" 2> /dev/null
  .devbin/fibersph-measure spread "$run" 2> /dev/null | tail -1
done
ls -R "$OUT"
