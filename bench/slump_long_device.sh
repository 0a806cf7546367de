#!/usr/bin/env bash
# On the device machine: one released-cone slump run (issue 4; bench/slump_lift.sh's case: body-centred
# lattice, the mould lifted at SPEED m/s, wall factor VBF, REST s after the lift) at DP, run to rest over
# as many device calls as it needs: each call runs LIMIT_S s, resuming (fibersph --resume) from the
# newest snapshot in .slump_resume/ when one was carried, and returns in $OUT the run's newest snapshot
# and run.json (put them in .slump_resume/ here and carry it to the next call), its log, its shape so
# far (bench/slump_profile.py) and, once it has stopped, its CSV row (bench/slump_spread.py's columns).
#   DP=0.007 LIMIT_S=540 bench/slump_long_device.sh       (carry [".devpack.tgz", ".slump_resume"])
set -uo pipefail
cd "$(dirname "$0")/.."
[ .devpack.tgz -nt .devbin/fibersph ] && tar xzf .devpack.tgz .devbin  # the carried build, unless a newer one is here
export LD_LIBRARY_PATH=$PWD/.devbin/lib
OUT=${OUT:-/tmp/fsph_out} && mkdir -p "$OUT"
DP=${DP:-0.007} V=${SPEED:-0.3} F=${VBF:-1} E=${ENGINE:-gpu}  # ENGINE=cpu: a dry run here
W=/tmp/slump_long && rm -rf "$W" && mkdir -p "$W"
run=$W/lift${V}_vbf$F/slump_lift${V}_vbf${F}_${E}_double_dp${DP}_m1000
resume=""
last=$(ls .slump_resume/part_*.fsph 2> /dev/null | sort | tail -1)
if [ -n "$last" ]; then
  mkdir -p "$run" && cp "$last" "$run/" && resume="$run/$(basename "$last")"
  echo "resuming from $last"
fi
echo "date,machine,config,$(python3 bench/slump_spread.py --header)" > "$W/slump.csv"
ENGINE=$E BIN=.devbin CSV="$W/slump.csv" W="$W" DPS="$DP" SPEEDS="$V" SLIPS="$F" REST="${REST:-10}" RESUME="$resume" \
  timeout "${LIMIT_S:-540}" bench/slump_lift.sh > "$W/lift.log" 2>&1
echo "slump_lift exit $?"
# timeout signals the whole group and returns when slump_lift.sh ends; fibersph may still be writing its
# last snapshot and run.json: wait for it (at most a minute).
for _ in $(seq 60); do pgrep -f "fibersph .*$run" > /dev/null || break; sleep 1; done
newest=$(ls "$run"/part_*.fsph 2> /dev/null | sort | tail -1)
[ -n "$newest" ] || { echo "no snapshot written"; cat "$W/lift.log"; exit 1; }
cp "$newest" "$run/run.json" "$OUT/"
cp "$run.log" "$OUT/fibersph.log" 2> /dev/null
${PYTHON:-python3} -c "import json, sys; j = json.load(open(sys.argv[1])); k = j['kinetic_energy']; print(j['status'], '| t', j['simulated_time'], 's | KE/peak', k['last_to_peak'])" "$run/run.json"
${PYTHON:-python3} bench/slump_profile.py "$run" --bin 1.5 | grep '^#' | tee "$OUT/shape.txt"
[ "$(wc -l < "$W/slump.csv")" -gt 1 ] && cp "$W/slump.csv" "$OUT/" && cut -d, -f3,7,10-19,22 "$W/slump.csv"
exit 0
