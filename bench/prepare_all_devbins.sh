#!/usr/bin/env bash
# Everything bench/gpu_call.sh needs, built here and packed in one go (a new checkout has none of it;
# a few minutes a build on 2 cores): .devbin (this checkout, bench/prepare_device.sh), the baselines
# of BASELINES (label:commit[:patch], the patch a path inside that commit, applied before building),
# the patched variants of bench/patches/ on HEAD, the flag variants of bench/pair_variants.txt and
# bench/diag_variants.txt named in LABELS (default none; bench/build_variants.sh), then .devpack.tgz
# (bench/pack_devbins.sh, about 4.4 MB a build).
# Baselines, fixed commits, are kept once built (FORCE=1 rebuilds them); the rest is rebuilt every time
# (incremental: seconds when nothing changed), so none is stale.
# Default baseline: base = a3b03e8 (session 21's build, timed on H100s and an H200). Others as label:commit[:patch],
# e.g. gather:a380481:bench/patches/gather_groups.patch (session 23's same-bits reference).
#   bench/prepare_all_devbins.sh            then carry .devpack.tgz to bench/gpu_call.sh
set -euo pipefail
cd "$(dirname "$0")/.."
force=${FORCE:-0}
bench/prepare_device.sh > /tmp/prepare_device.log
baselines=()
for spec in ${BASELINES:-base:a3b03e8}; do
  IFS=: read -r label commit patch <<< "$spec"
  baselines+=(".devbin_$label")
  [ "$force" = 1 ] || [ ! -x ".devbin_$label/fibersph" ] || continue
  wt=/tmp/fsph_wt_$label
  git worktree remove -f "$wt" 2> /dev/null || rm -rf "$wt"
  git worktree add -f --detach "$wt" "$commit" > /dev/null
  (cd "$wt" && { [ -z "$patch" ] || git apply "$patch"; } && bench/prepare_device.sh > "/tmp/prepare_device_$label.log")
  rm -rf ".devbin_$label" && cp -r "$wt/.devbin" ".devbin_$label"
  git worktree remove -f "$wt"
  echo "$label ($commit${patch:+ + $patch}): .devbin_$label"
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
  grep -qw "$label" <<< "${LABELS-}" || continue
  specs+=("$line")
  packed+=(".devbin_$label")
done < <(grep -hv '^#' bench/pair_variants.txt bench/diag_variants.txt)
[ ${#specs[@]} -eq 0 ] || bench/build_variants.sh "${specs[@]}"
bench/pack_devbins.sh .devbin "${baselines[@]}" "${patched[@]}" "${packed[@]}"
