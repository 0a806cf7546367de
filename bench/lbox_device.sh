#!/usr/bin/env bash
# One device call for the L-box (issue 6): the ~1 M particle run (bench/lbox_1m.sh, alone on the GPU,
# so its time is clean), then at once, sharing the GPU (their wall times are indicative only): the
# resolution rows DPS (bench/lbox_resolution.sh) and the lag study (bench/lbox_lag.sh: LAG_DPS at CG
# tolerance 1e-3 and with free-slip walls). Everything lands in $OUT/lbox_device.tgz.
#   bench/lbox_device.sh            (on the device machine, .devbin carried)
set -uo pipefail
cd "$(dirname "$0")/.."
export LD_LIBRARY_PATH=$PWD/.devbin/lib
R=/tmp/lbox_device && rm -rf "$R" && mkdir -p "$R/m1"
pack() { tar czf "${OUT:-/tmp}/lbox_device.tgz" -C /tmp lbox_device; }
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader | tee "$R/gpu.txt"
if [ "${SKIP_1M:-0}" != 1 ]; then
  PROBE=0 TOL=1e-3 PCS=jacobi:2 bench/lbox_1m.sh start
  OUT="$R/m1" bench/lbox_1m.sh wait "${WAIT_1M:-430}"
  pack
fi
ENGINE=gpu BIN=.devbin DPS="${DPS:-0.01 0.0075 0.005}" W=/tmp/gres CSV="$R/gres.csv" \
  timeout "${SMALL_S:-140}" bench/lbox_resolution.sh > "$R/gres.log" 2>&1 &
ENGINE=gpu BIN=.devbin DPS="${LAG_DPS:-0.005}" TOLS=1e-3 VBFS=0.1 W=/tmp/glag1 CSV="$R/lag.csv" \
  timeout "${SMALL_S:-140}" bench/lbox_lag.sh > "$R/lag1.log" 2>&1 &
ENGINE=gpu BIN=.devbin DPS="${LAG_DPS:-0.005} 0.01" TOLS=1e-4 VBFS=0 W=/tmp/glag2 CSV="$R/lag_free.csv" \
  timeout "${SMALL_S:-140}" bench/lbox_lag.sh > "$R/lag2.log" 2>&1 &
wait
for d in /tmp/gres/gpu_*dp*; do
  [ -f "$d/run.json" ] && .devbin/fibersph-measure front "$d" --out "$R/front_$(basename "$d").csv" > /dev/null
done
cp /tmp/glag*/front_*.csv "$R/" 2>/dev/null
cat "$R"/*.csv | grep -v "^t," | cut -c1-200
pack
