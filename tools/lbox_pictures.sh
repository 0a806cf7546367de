#!/usr/bin/env bash
# Pictures of an L-box run (issue 6; the paper's Figure 2 a, c, d) from its snapshots, with
# ParaView's pvpython: OUTDIR/pictures/velocity_side.png (speed, side view), orient_side.png and
# orient_top.png (fibre orientation ellipsoids) at time T (default 0.6 s), and front.png (the
# front against time with the experiment's 32 cm at about 0.6 s as a dashed line). Converts the
# snapshots to VTK first (fibersph-vtk) and measures the front (fibersph-measure front).
#   tools/lbox_pictures.sh OUTDIR [T]
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:?usage: tools/lbox_pictures.sh OUTDIR [T]}
T=${2:-0.6}
BIN=${BIN:-build/bin}
PV=${PVPYTHON:-pvpython}
mkdir -p "$OUT/pictures"
[ -f "$OUT/vtk/series.pvd" ] || "$BIN/fibersph-vtk" "$OUT" > /dev/null
"$BIN/fibersph-measure" front "$OUT" --out "$OUT/front.csv" > /dev/null
render() { "$PV" tools/fibersph_render_orient.py "$OUT/vtk/series.pvd" "$OUT/pictures/$1" --time "$T" "${@:2}"; }
render velocity_side.png --view side --glyph none --color vel --fluid-only
render orient_side.png --view side --fluid-only
render orient_top.png --view top --fluid-only
"$PV" tools/fibersph_plot_front.py "$OUT/front.csv" "$OUT/pictures/front.png" --label "FiberSPH front" \
  --mark 0.6 0.32 "experiment" --title "L-box flow front"
ls "$OUT/pictures"
