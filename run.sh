#!/usr/bin/env bash
# Quick start: install what is missing, build, run the main example (the paper's L-box,
# xml_cases/lbox/lbox_Def.xml, on the CPU), convert it to VTK and draw its pictures.
set -euo pipefail
cd "$(dirname "$0")"
scripts/install_deps.sh
scripts/build.sh
CASE=${FIBERSPH_MAIN_CASE:-xml_cases/lbox/lbox_Def.xml}
OUT=${FIBERSPH_MAIN_OUT:-output/lbox}
./build/bin/fibersph "$CASE" "$OUT" -cpu ${FIBERSPH_MAIN_TMAX:+--tmax "$FIBERSPH_MAIN_TMAX"}
./build/bin/fibersph-vtk "$OUT"
./build/bin/fibersph-measure summary "$OUT" --time 0.6 --xmin 0.16  # beyond the gate
tools/lbox_pictures.sh "$OUT" 0.6
echo "Open $OUT/vtk/series.pvd in ParaView; pictures in $OUT/pictures."
