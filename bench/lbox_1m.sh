#!/usr/bin/env bash
# The L-box at about 1 M particles on the GPU (issues 6, 7), across device calls of 10 minutes.
#   bench/lbox_1m.sh start   probes the CG preconditioners PCS for 100 steps at DP, picks the fastest
#                            (same tolerance, so the same answer; TOL2 if TOL's estimate is over
#                            BUDGET s) and starts the whole run with nohup
#   bench/lbox_1m.sh wait S  waits up to S seconds; once the run is done, measures it
#                            (bench/lbox_resolution.sh REUSE=1) and copies the results to $OUT
# Everything runs from copies in $W, because the next call replaces the working tree.
set -uo pipefail
cd "$(dirname "$0")/.."
W=${W:-/tmp/fsph_lbox_1m}
DP=${DP:-0.0016}
TOL=${TOL:-1e-4}
TOL2=${TOL2:-1e-3}
BUDGET=${BUDGET:-600}
ENGINE=${ENGINE:-gpu}  # cpu for a local try of the script
case "${1:-}" in
start)
  rm -rf "$W" && mkdir -p "$W/bin" "$W/repo"
  cp -r .devbin/* "$W/bin/" && cp -r bench xml_cases "$W/repo/"
  cd "$W/repo"
  export LD_LIBRARY_PATH="$W/bin/lib"
  nvidia-smi --query-gpu=name,memory.total --format=csv,noheader 2>/dev/null
  # The fastest preconditioner at the case's tolerance TOL; if its estimate exceeds BUDGET seconds,
  # the fastest at the looser TOL2 (the tolerance study: 1e-3 moves the front by 0.1 mm).
  best=""
  for tol in $TOL $TOL2; do
    best_ns=1e9
    for pc in ${PCS:-jacobi:2 chebyshev:2}; do
      f="$W/lbox_${pc/:/}_${tol}_Def.xml"
      sed -e "s#<parameter key=\"ViscoImplicitTolerance\" value=\"1e-4\"#<parameter key=\"ViscoImplicitPrecond\" value=\"${pc%:*}\" /><parameter key=\"ViscoImplicitPrecondDegree\" value=\"${pc#*:}\" /><parameter key=\"ViscoImplicitTolerance\" value=\"$tol\"#" \
        xml_cases/lbox/lbox_Def.xml > "$f"
      grep -q "ViscoImplicitPrecondDegree\" value=\"${pc#*:}\"" "$f" || { echo "sed did not match"; exit 1; }
      [ "${PROBE:-1}" = 0 ] && { best="$f"; best_ns=untimed; best_est=0; break; }  # no probe: the first of PCS
      row=$(CASE="$f" BIN="$W/bin" ENGINE=$ENGINE W="$W/probe_${pc/:/}_$tol" DPS=$DP STEPS=100 bench/lbox_gpu_rate.sh | tail -1)
      echo "$pc tol $tol: $row" | tee -a "$W/probe.txt"
      ns=$(echo "$row" | cut -d, -f6); est=$(echo "$row" | cut -d, -f10)
      [[ "$ns" =~ ^[0-9.]+$ ]] && python3 -c "import sys; sys.exit(0 if $ns < $best_ns else 1)" && { best="$f"; best_ns=$ns; best_est=$est; }
    done
    [ -n "$best" ] && [ "${best_est:-1e9}" -le "$BUDGET" ] && break
  done
  [ -n "$best" ] || { echo "no probe ran"; exit 1; }
  echo "chosen: $best ($best_ns ns/particle/step, about $best_est s)" | tee -a "$W/probe.txt"
  cp "$best" "$W/chosen_Def.xml"
  nohup env CASE="$W/chosen_Def.xml" BIN="$W/bin" ENGINE=$ENGINE THREADS=1 W="$W/run" DPS=$DP CSV="$W/row.csv" \
    bash -c 'bench/lbox_resolution.sh; echo done > '"$W"'/finished' > "$W/run.log" 2>&1 &
  echo "started, pid $!"
  ;;
wait)
  end=$(( $(date +%s) + ${2:-580} ))
  while [ ! -f "$W/finished" ] && [ "$(date +%s)" -lt "$end" ]; do sleep 5; done
  ls "$W/run" 2>/dev/null | tail -3
  cd "$W/repo" && export LD_LIBRARY_PATH="$W/bin/lib"
  out=$(ls -d "$W"/run/*_dp"$DP")
  mkdir -p "${OUT:-$W/out}"
  if [ ! -f "$W/finished" ]; then  # the front so far, in case this is the last call
    echo "still running"; "$W/bin/fibersph-measure" front "$out" --out "${OUT:-$W/out}/front_partial.csv"
    cp "$W/probe.txt" "${OUT:-$W/out}/" 2>/dev/null; exit 0
  fi
  cp "$W/probe.txt" "$W/run.log" "$W/row.csv" "$out/run.json" "$W/chosen_Def.xml" "${OUT:-$W/out}/" 2>/dev/null
  "$W/bin/fibersph-measure" front "$out" --out "${OUT:-$W/out}/front.csv"
  "$W/bin/fibersph-measure" summary "$out" --time 0.6 --xmin 0.16 > "${OUT:-$W/out}/summary.txt" 2>&1
  cat "$W/probe.txt" "$W/run.log" "$W/row.csv" "${OUT:-$W/out}/summary.txt"
  ;;
*) echo "usage: $0 start | wait SECONDS"; exit 2;;
esac
