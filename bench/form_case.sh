#!/usr/bin/env bash
# form_case.sh FORM DIR: writes the 3-D dam break in one of the two formulations of issue 3's
# targets (verlet_cubic, symplectic_wendland) to DIR and prints its path. symplectic_wendland sorts
# twice a step as DualSPHysics does (SymplecticSorts 2), symplectic_wendland_sort1 once (the predictor
# keeps its cells within a skin: the same pairs); both named, so neither form rests on the default.
set -euo pipefail
cd "$(dirname "$0")/.."
case $1 in
  verlet_cubic) alg=1 kern=1 ;;
  symplectic_wendland) alg=2 kern=2 sorts=2 ;;
  symplectic_wendland_sort1) alg=2 kern=2 sorts=1 ;;
  *) echo "form_case.sh: unknown form '$1' (verlet_cubic, symplectic_wendland, symplectic_wendland_sort1)" >&2; exit 2 ;;
esac
f="$2/dambreak3d_$1_Def.xml"
mkdir -p "$2"
extra=""  # only where asked: builds older than the parameter warn about it
[ -n "${sorts:-}" ] && extra="s|\(<parameter key=\"StepAlgorithm\"[^>]*>\)|\1<parameter key=\"SymplecticSorts\" value=\"$sorts\" />|"
sed -e "s/key=\"StepAlgorithm\" value=\"[0-9]\"/key=\"StepAlgorithm\" value=\"$alg\"/" \
    -e "s/key=\"Kernel\" value=\"[0-9]\"/key=\"Kernel\" value=\"$kern\"/" -e "$extra" xml_cases/dambreak3d_Def.xml > "$f"
grep -q "key=\"Kernel\" value=\"$kern\"" "$f" && grep -q "key=\"StepAlgorithm\" value=\"$alg\"" "$f" \
  || { echo "form_case.sh: the dam break's Kernel/StepAlgorithm parameters were not found" >&2; exit 1; }
echo "$f"
