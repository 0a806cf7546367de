#!/usr/bin/env bash
# On the device machine: the builds given as label:bin_dir (first: the reference) run the 3-D dam
# break (both formulations of issue 3, dp DP, STEPS steps, single) on the GPU, and each snapshot
# must be byte-identical to the reference's: a change that moves no arithmetic (where a buffer
# lives, register caps, load order) then inherits the reference's CPU/GPU parity. Table to $OUT/same_bits.txt. SAME_BITS_FORMS: the forms (bench/form_case.sh).
set -uo pipefail
cd "$(dirname "$0")/.."
OUT=${OUT:-/tmp/fsph_out}
W=/tmp/fsph_same_bits && rm -rf "$W" && mkdir -p "$W" "$OUT"
compare() {
status=0
for form in ${SAME_BITS_FORMS:-verlet_cubic symplectic_wendland}; do
  c=$(bench/form_case.sh "$form" "$W")
  ref=""
  for spec in "$@"; do
    IFS=: read -r label bin <<< "$spec"
    d="$W/$form.$label"
    LD_LIBRARY_PATH="$PWD/$bin/lib" "$bin/fibersph" "$c" "$d" -"${ENGINE:-gpu}" --precision single \
      --dp "${DP:-0.01}" --max-steps "${STEPS:-300}" --tout 0.05 --quiet > "$d.log" 2>&1 \
      || { echo "$form $label: run failed: $(tail -1 "$d.log")"; status=1; continue; }
    n=$(ls "$d"/part_*.fsph | wc -l)
    if [ -z "$ref" ]; then ref=$d; echo "$form $label: reference, $n snapshots"; continue; fi
    diff_files=0
    for f in "$ref"/part_*.fsph; do cmp -s "$f" "$d/$(basename "$f")" || diff_files=$((diff_files + 1)); done
    [ "$(ls "$ref"/part_*.fsph | wc -l)" = "$n" ] || diff_files=$((diff_files + 1))
    if [ "$diff_files" = 0 ]; then echo "$form $label: $n snapshots byte-identical to the reference"
    else echo "$form $label: $diff_files snapshots DIFFER from the reference"; status=1; fi
  done
done
return $status
}
compare "$@" > "$OUT/same_bits.txt" 2>&1
rc=$?
cat "$OUT/same_bits.txt"
exit $rc
