#!/usr/bin/env bash
# What slip a ViscoBoundFactor f < 1 gives, against dp (issue 6: the L-box's wall slip). Steady
# Newtonian Poiseuille flow (xml_cases/poiseuille2d_Def.xml: gap 1 mm, nu 1e-6, g 1e-4) with walls of
# three particle layers and a periodic length of 16 dp, at each dp in DPS and f in FACTORS, run to
# 2 s (20 viscous times); bench/wall_slip_fit.py fits the parabola of fixed curvature g/nu and prints
# the slip velocity at the wall particles' plane and the Navier slip length b = u_w / |du/dz|_wall.
# KERNEL (1 cubic, 2 Wendland; the case's 1) and COEFH (h = COEFH sqrt(2) dp; the case's 1.0) set the
# kernel. A FACTORS entry bX sets ViscoBoundSlipLength X (m) instead. Rows go to $CSV (default bench/results/wall_slip_study.csv).
#   DPS="4e-5 2e-5 1e-5" FACTORS="1 0.1" KERNEL=2 COEFH=0.919 bench/wall_slip_study.sh
set -uo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
W=${W:-/tmp/fsph_wall_slip}
CSV=${CSV:-bench/results/wall_slip_study.csv}
mkdir -p "$W" "$(dirname "$CSV")"
header="date,machine,kernel,coefh,dp,gap_over_dp,factor,steps,u_centre_m_s,u_wall_m_s,slip_length_m,slip_length_over_dp,fit_rms_rel"
[ -f "$CSV" ] || echo "$header" > "$CSV"
echo "$header"
for dp in ${DPS:-4e-5 2e-5 1e-5}; do
  for f in ${FACTORS:-1 0.1}; do
    name="k${KERNEL:-1}_h${COEFH:-1.0}_dp${dp}_f$f"
    python3 - "$dp" "$f" "${KERNEL:-1}" "${COEFH:-1.0}" > "$W/${name}_Def.xml" <<'PY'
import re, sys
dp, f, kernel, coefh = float(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4]
s = open("xml_cases/poiseuille2d_Def.xml").read()
L, t = 16 * dp, 2 * dp  # periodic length; wall thickness (three layers: 0, -dp, -2dp)
s = s.replace('<definition dp="1e-05"', f'<definition dp="{dp:g}"')
s = s.replace('<point x="0" y="0" z="-2e-05" />', f'<point x="0" y="0" z="{-t:g}" />')
s = s.replace('<size x="0.00015" y="0" z="2e-05" />', f'<size x="{L - dp / 2:g}" y="0" z="{t:g}" />')
s = s.replace('<point x="0" y="0" z="1e-05" />', f'<point x="0" y="0" z="{dp:g}" />')
s = s.replace('<size x="0.00015" y="0" z="0.00098" />', f'<size x="{L - dp / 2:g}" y="0" z="{0.001 - 2 * dp + dp / 2:g}" />')
wall = (f'<parameter key="ViscoBoundSlipLength" value="{f[1:]}" />' if f.startswith("b")
        else f'<parameter key="ViscoBoundFactor" value="{f}" />')
s = s.replace('<parameter key="ViscoBoundFactor" value="1" />', wall)
s = s.replace('<parameter key="Kernel" value="1"', f'<parameter key="Kernel" value="{kernel}"')
s = s.replace('<coefh value="1.0"', f'<coefh value="{coefh}"')
s = s.replace('<parameter key="TimeMax" value="0.5"', '<parameter key="TimeMax" value="2"')
s = s.replace('<parameter key="TimeOut" value="0.05"', '<parameter key="TimeOut" value="0.5"')
for want in [f'"Kernel" value="{kernel}"', f'<coefh value="{coefh}"', f'dp="{dp:g}"', wall, '"TimeMax" value="2"']:
    assert want in s, want
print(s)
PY
    rm -rf "${W:?}/$name"
    if ! "$BIN/fibersph" "$W/${name}_Def.xml" "$W/$name" -cpu --threads "${THREADS:-2}" --quiet > "$W/$name.log" 2>&1; then
      echo "$name failed:"; tail -3 "$W/$name.log"; continue
    fi
    row=$(python3 bench/wall_slip_fit.py "$W/$name" "$f") || continue
    echo "${KERNEL:-1},${COEFH:-1.0},$row"
    echo "$(date +%F),$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'),${KERNEL:-1},${COEFH:-1.0},$row" >> "$CSV"
  done
done
