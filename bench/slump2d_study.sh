#!/usr/bin/env bash
# Plane-strain slump (bench/slump2d/slump2d_Def.xml) to rest against the 2-D thin-layer stoppage
# (bench/slump2d_profile.py), CPU engine, double, one thread per run, JOBS (default 2) runs at once.
# RUNS: SET:DP:VBF[:VGC] items. SET A: the case (h0/L 0.10); B: tau_y 12.5 Pa, mu_pl 5 Pa s, column half
# as high (h0/L 0.05; the same rho U^2 / tau_y and Bingham number as A); T: A's area as a tall column
# (0.13 x 0.2 m) at mu_pl 100 Pa s, an inertial release like the 3-D cone's. VBF: ViscoBoundFactor
# (1 no slip, 0 free slip); a trailing c (Ac, Bc, Tc): the fluid on the centred lattice; then m (Tm, Acm): walls beside the column
# lifted at 0.3 m/s, as the 3-D cone's mould. VGC 1: VelocityGradientCorrection 1. The plate is rewritten to 3 layers at
# each dp. Rows go to $CSV; MEASURE=1 only measures the runs already in $W (e.g. after a change of the
# measure).
#   RUNS="A:0.01:1 A:0.007:1 B:0.007:1:1" bench/slump2d_study.sh
set -uo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
W=${W:-/tmp/fsph_slump2d}
CSV=${CSV:-bench/results/slump2d_study.csv}
PY=/usr/bin/python3  # has numpy
DATE=${DATE:-2026-12-20}
MACHINE=${MACHINE:-$(grep -m1 "model name" /proc/cpuinfo | sed "s/.*: //"), $(nproc) cores}
mkdir -p "$W" "$(dirname "$CSV")"
[ -f "$CSV" ] || echo "date,machine,set,vbf,vgc,$($PY bench/slump2d_profile.py --header)" > "$CSV"

one() {  # one SET DP VBF VGC
  local set=$1 dp=$2 f=$3 g=$4 name="slump2d_${1}_dp${2}_vbf${3}"
  [ "$g" = 1 ] && name="${name}_vgc1"
  local two=$($PY -c "print(f'{2 * $dp:.6g}')")
  local edit="s|<point x=\"-0.65\" y=\"0\" z=\"-0.01\"|<point x=\"-0.65\" y=\"0\" z=\"-$two\"|;s|<size x=\"1.3\" y=\"0\" z=\"0.01\" />|<size x=\"1.3\" y=\"0\" z=\"$two\" />|;s|key=\"ViscoBoundFactor\" value=\"1\"|key=\"ViscoBoundFactor\" value=\"$f\"|"
  local want=("z=\"-$two\"" "<size x=\"1.3\" y=\"0\" z=\"$two\" />" "\"ViscoBoundFactor\" value=\"$f\"")
  local mould=0
  [ "${set%m}" != "$set" ] && { mould=1; set=${set%m}; }
  if [ "${set%c}" != "$set" ]; then  # SET with a trailing c: the fluid on the centred lattice (the 3-D case's start)
    edit="$edit;s|<lattice bound=\"1\" fluid=\"1\" />|<lattice bound=\"1\" fluid=\"2\" />|"
    want+=("<lattice bound=\"1\" fluid=\"2\" />")
    set=${set%c}
  fi
  if [ "$set" = B ]; then
    edit="$edit;s|<tau_yield value=\"0.021739\"|<tau_yield value=\"0.0054348\"|;s|<visco value=\"0.0086957\"|<visco value=\"0.0021739\"|;s|<size x=\"0.4\" y=\"0\" z=\"0.0649\" />|<size x=\"0.4\" y=\"0\" z=\"0.0324\" />|"
    want+=("<tau_yield value=\"0.0054348\"" "<visco value=\"0.0021739\"" "z=\"0.0324\"")
  elif [ "$set" = T ]; then
    edit="$edit;s|<point x=\"-0.2\" y=\"0\" z=\"0.0001\"|<point x=\"-0.065\" y=\"0\" z=\"0.0001\"|;s|<size x=\"0.4\" y=\"0\" z=\"0.0649\" />|<size x=\"0.13\" y=\"0\" z=\"0.1999\" />|;s|<visco value=\"0.0086957\"|<visco value=\"0.043478\"|"
    want+=("<point x=\"-0.065\"" "z=\"0.1999\"" "<visco value=\"0.043478\"")
  fi
  if [ "$mould" = 1 ]; then  # walls 3 dp thick beside the column (mk 1), lifted at 0.3 m/s from 0.05 s, as the 3-D cone's mould
    local w=0.2; [ "$set" = T ] && w=0.065
    local xi xo box
    xi=$($PY -c "import math; print(f'{(math.floor($w / $dp + 1e-9) + 0.5) * $dp:.6g}')")
    xo=$($PY -c "print(f'{$xi + 3 * $dp:.6g}')")
    box="<drawbox><boxfill>solid</boxfill><point x=\"X\" y=\"0\" z=\"0.0001\" /><size x=\"$($PY -c "print(f'{3 * $dp:.6g}')")\" y=\"0\" z=\"0.25\" /></drawbox>"
    edit="$edit;s|<setmkfluid mk=\"0\" />|<setmkbound mk=\"1\" />${box/X/-$xo}${box/X/$xi}<setmkfluid mk=\"0\" />|"
    edit="$edit;s|</casedef>|<motion><objreal ref=\"1\"><begin mov=\"1\" start=\"0\" /><wait id=\"1\" duration=\"0.05\" next=\"2\" /><mvrect id=\"2\" duration=\"1\"><vel x=\"0\" y=\"0\" z=\"0.3\" /></mvrect></objreal></motion></casedef>|"
    edit="$edit;s|z=\"default + 100%\"|z=\"default + 300%\"|;s|\"StopKineticAfter\" value=\"0.5\"|\"StopKineticAfter\" value=\"1.05\"|"
    want+=("<setmkbound mk=\"1\" />" "<mvrect id=\"2\"" "default + 300%" "\"StopKineticAfter\" value=\"1.05\"")
  fi
  if [ "$g" = 1 ]; then
    edit="$edit;s|<parameter key=\"ViscoImplicit\" value=\"1\"|<parameter key=\"VelocityGradientCorrection\" value=\"1\" /><parameter key=\"ViscoImplicit\" value=\"1\"|"
    want+=("\"VelocityGradientCorrection\" value=\"1\"")
  fi
  local rc=0
  if [ "${MEASURE:-0}" != 1 ]; then
    sed -e "$edit" bench/slump2d/slump2d_Def.xml > "$W/$name.xml"
    for w in "${want[@]}"; do grep -qF "$w" "$W/$name.xml" || { echo "$name: the case edit for $w did not match"; return 1; }; done
    rm -rf "$W/$name"
    timeout "${TIMEOUT:-3600}" "$BIN/fibersph" "$W/$name.xml" "$W/$name" -cpu --precision double --threads 1 --dp "$dp" \
      --tout "${TOUT:-0.5}" --quiet > "$W/$name.log" 2>&1
    rc=$?
  fi
  if [ $rc = 0 ] || [ $rc = 124 ]; then  # timed out: measured all the same, its row says stopped 0
    local row
    row=$($PY bench/slump2d_profile.py "$W/$name" "$name") || { echo "$name: measure failed"; return 1; }
    echo "$row"
    echo "$DATE,\"$MACHINE\",$1,$f,$g,$row" >> "$CSV"
  else
    echo "$name failed:"; tail -3 "$W/$name.log"
  fi
}

for r in ${RUNS:-A:0.014:1 A:0.01:1 A:0.007:1 A:0.005:1 A:0.0035:1}; do
  while [ "$(jobs -rp | wc -l)" -ge "${JOBS:-2}" ]; do wait -n; done
  IFS=: read -r s d f g <<< "$r"
  one "$s" "$d" "$f" "${g:-0}" &
done
wait
