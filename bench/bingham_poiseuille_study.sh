#!/usr/bin/env bash
# Bingham Poiseuille (m = 100 s, implicit viscosity) against the analytic solution, by pair
# viscosity mean, velocity-gradient correction and resolution (issue 4). Each run is
# xml_cases/bingham_poiseuille2d_implicit_Def.xml with the fluid box redrawn for dp (first fluid
# layer one dp above the plate). Appends to bench/results/bingham_poiseuille_study.csv: plug
# velocity, plug half-width (the validation test's parabola fit) and RMS, in % of the analytic.
#   BIN=build/bin/fibersph  DPS="0.0005 0.00025"  MEANS="arithmetic harmonic"  CORRS="0 1"
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin/fibersph}
W=${W:-/tmp/fsph_poiseuille_study}
PY=${PY:-$(for p in python3 /usr/bin/python3; do $p -c 'import numpy' 2>/dev/null && echo $p && break; done)}
CSV=bench/results/bingham_poiseuille_study.csv
mkdir -p "$W"
[ -f "$CSV" ] || echo "date,machine,mean,correction,dp,t,wall_s,plug_pct,width_pct,rms_pct,fit_layers" > "$CSV"
machine=$(grep -m1 "model name" /proc/cpuinfo | cut -d: -f2 | xargs)
for dp in ${DPS:-0.0005 0.00025}; do
  for mean in ${MEANS:-arithmetic harmonic}; do
    for corr in ${CORRS:-0 1}; do
      name="${mean}_c${corr}_$dp"
      f="$W/${name}_Def.xml"
      sed -e "s#<definition dp=\"0.0005\"#<definition dp=\"$dp\"#" \
          -e "s#<point x=\"0\" y=\"0\" z=\"0.0005\" />#<point x=\"0\" y=\"0\" z=\"$dp\" />#" \
          -e "s#<size x=\"0.0075\" y=\"0\" z=\"0.009\" />#<size x=\"0.0075\" y=\"0\" z=\"$($PY -c "print(0.01 - 2 * $dp)")\" />#" \
          -e "s#<parameter key=\"DtFixed\" value=\"0\" />#<parameter key=\"DtFixed\" value=\"0\" /><parameter key=\"VelocityGradientCorrection\" value=\"$corr\" /><parameter key=\"NNViscosityMean\" value=\"$mean\" />#" \
          xml_cases/bingham_poiseuille2d_implicit_Def.xml > "$f"
      rm -rf "$W/$name"
      t0=$(date +%s.%N)
      "$BIN" "$f" "$W/$name" -cpu --threads "${THREADS:-2}" --quiet > "$W/$name.log" 2>&1
      wall=$($PY -c "import time; print(f'{time.time() - $t0:.1f}')")
      study=$($PY bench/poiseuille_profile.py "$W/$name" 2>/dev/null | grep '^STUDY')
      echo "$(date +%F),$machine,$mean,$corr,$dp,$(echo "$study" | cut -d, -f3),$wall,$(echo "$study" | cut -d, -f4-)" | tee -a "$CSV"
    done
  done
done
