#!/usr/bin/env bash
# Builds here (nvcc, sm_90) and gathers what the device machine needs into .devbin/:
# the solver and the shared libraries the bare device image lacks.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
rm -rf .devbin && mkdir -p .devbin/lib
cp build/bin/fibersph build/bin/fibersph-measure build/bin/fsph_gpu_tests .devbin/
for lib in libpugixml.so.1 libgomp.so.1; do
  cp -L "$(ldconfig -p | awk -v l="$lib" '$1 == l {print $NF; exit}')" .devbin/lib/
done
ls -la .devbin .devbin/lib
