#!/usr/bin/env bash
# Quick start: install what is missing, build, run the main example and convert it to VTK.
set -euo pipefail
cd "$(dirname "$0")"
scripts/install_deps.sh
scripts/build.sh
CASE=${FIBERSPH_MAIN_CASE:-xml_cases/dambreak3d_Def.xml}
OUT=${FIBERSPH_MAIN_OUT:-output/dambreak3d}
./build/bin/fibersph "$CASE" "$OUT" -cpu --tmax "${FIBERSPH_MAIN_TMAX:-0.4}" --tout 0.02
./build/bin/fibersph-vtk "$OUT"
echo "Open $OUT/vtk/series.pvd in ParaView."
