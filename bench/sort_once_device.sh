#!/usr/bin/env bash
# On the device machine: SymplecticSorts 1 (one cell sort a Symplectic step, as DualSPHysics) on
# .devbin: CPU/GPU parity of the 2-D dam break and of periodic Poiseuille flow with it (the wrap
# deferred to the next sort), and the 3-D dam break's GPU timing in that form
# (bench/form_case.sh symplectic_wendland_sort1), all through bench/gpu_check.sh, to $OUT.
set -uo pipefail
cd "$(dirname "$0")/.."
W=/tmp/sort_once && mkdir -p "$W"
cases=""
for c in dambreak2d_koshizuka poiseuille2d; do
  f="$W/${c}_sort1_Def.xml"
  sed 's#\(<parameter key="StepAlgorithm" value="2"\)#<parameter key="SymplecticSorts" value="1" />\1#' "xml_cases/${c}_Def.xml" > "$f"
  grep -q SymplecticSorts "$f" || { echo "sort_once_device.sh: the edit of $c did not match"; exit 1; }
  cases="$cases $f"
done
PARITY_CASES="$cases" IMPLICIT_DPS= LBOX_DP= PROFILE_DP= FORMS=symplectic_wendland_sort1 TIME_DPS="${TIME_DPS:-0.0045}" \
  bench/gpu_check.sh
