#!/usr/bin/env bash
# Everything bench/gpu_pending.sh times, built here and packed in one go (a new checkout has none
# of it; about 15 minutes on 2 cores): .devbin (this checkout, bench/prepare_device.sh), the two
# baselines .devbin_old (10252e6, before the neighbour cut) and .devbin_cut (af8cd85, the cut before
# the pair-body divisions), every variant of bench/pair_variants.txt and bench/diag_variants.txt
# (bench/build_variants.sh), the patched variants of bench/patches/, then .devpack.tgz
# (bench/pack_devbins.sh, about 4.4 MB a build).
# This checkout and the variants are rebuilt every time (incremental builds: seconds when nothing
# changed), so none is stale; the baselines, fixed commits, are kept once built (FORCE=1 rebuilds them).
# LABELS limits the variants built and packed.
#   bench/prepare_all_devbins.sh            then carry .devpack.tgz to bench/gpu_pending.sh
set -euo pipefail
cd "$(dirname "$0")/.."
force=${FORCE:-0}
bench/prepare_device.sh > /tmp/prepare_device.log
for spec in old:10252e6 cut:af8cd85; do
  label=${spec%%:*} commit=${spec#*:}
  [ "$force" = 1 ] || [ ! -x ".devbin_$label/fibersph" ] || continue
  wt=/tmp/fsph_wt_$label
  git worktree remove -f "$wt" 2> /dev/null || rm -rf "$wt"
  git worktree add -f "$wt" "$commit" > /dev/null
  (cd "$wt" && bench/prepare_device.sh > "/tmp/prepare_device_$label.log")
  rm -rf ".devbin_$label" && cp -r "$wt/.devbin" ".devbin_$label"
  git worktree remove -f "$wt"
  echo "$label ($commit): .devbin_$label"
done
# Variants that change more than flags: bench/patches/NAME.patch on this checkout's HEAD, in a
# temporary worktree, as .devbin_NAME (kept while HEAD is the commit it was built on, .devbin_NAME/head).
patched=() head=$(git rev-parse HEAD)
for patch in bench/patches/*.patch; do
  [ -e "$patch" ] || continue
  label=$(basename "$patch" .patch)
  patched+=(".devbin_$label")
  [ "$force" = 1 ] || [ "$(cat ".devbin_$label/head" 2> /dev/null)" != "$head" ] || continue
  wt=/tmp/fsph_wt_$label
  git worktree remove -f "$wt" 2> /dev/null || rm -rf "$wt"
  git worktree add -f --detach "$wt" HEAD > /dev/null
  (root=$PWD && cd "$wt" && git apply "$root/$patch" && bench/prepare_device.sh > "/tmp/prepare_device_$label.log")
  rm -rf ".devbin_$label" && cp -r "$wt/.devbin" ".devbin_$label" && echo "$head" > ".devbin_$label/head"
  git worktree remove -f "$wt"
  echo "$label ($patch on ${head:0:7}): .devbin_$label"
done
specs=() packed=()
while IFS= read -r line; do
  label=${line%%:*}
  [ -n "${LABELS:-}" ] && ! grep -qw "$label" <<< "$LABELS" && continue
  specs+=("$line")
  packed+=(".devbin_$label")
done < <(grep -hv '^#' bench/pair_variants.txt bench/diag_variants.txt)
[ ${#specs[@]} -eq 0 ] || bench/build_variants.sh "${specs[@]}"  # none given, it would build them all
bench/pack_devbins.sh .devbin .devbin_old .devbin_cut "${packed[@]}" "${patched[@]}"
