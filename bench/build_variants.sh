#!/usr/bin/env bash
# Builds the device variants of the pair loop (cell_grid.h's compile-time knobs, none of which changes
# a result bit) into .devbin_<label>, each in build_<label>/ (fibersph and fibersph-measure only, about
# 2 minutes each here), for bench/gpu_time_builds.sh and bench/gpu_same_bits.sh on the device:
#   bench/build_variants.sh ["label:CMAKE_CUDA_FLAGS" ...]   (none given: those of bench/pair_variants.txt)
# then bench/pack_devbins.sh .devbin .devbin_<label>... and carry .devpack.tgz.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d /usr/local/cuda/bin ] && export PATH="$PATH:/usr/local/cuda/bin"
[ -x .devbin/fibersph ] || bench/prepare_device.sh
[ $# -gt 0 ] || mapfile -t specs < <(grep -v '^#' bench/pair_variants.txt)
for spec in "${@:-${specs[@]}}"; do
  label=${spec%%:*} flags=${spec#*:}
  b=build_$label
  cmake -S . -B "$b" -G Ninja -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CUDA_FLAGS=$flags" > /dev/null
  cmake --build "$b" -j"${FIBERSPH_JOBS:-2}" --target fibersph fibersph-measure > "$b/variant_build.log" 2>&1 \
    || { tail -20 "$b/variant_build.log"; exit 1; }
  rm -rf ".devbin_$label" && mkdir -p ".devbin_$label"
  cp -r .devbin/lib ".devbin_$label/"
  cp "$b/bin/fibersph" "$b/bin/fibersph-measure" ".devbin_$label/"
  echo "$label ($flags): .devbin_$label"
done
