#!/usr/bin/env bash
# Configures and builds FiberSPH in build/ (the CUDA engine too where nvcc exists).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d /usr/local/cuda/bin ] && export PATH="$PATH:/usr/local/cuda/bin"
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build build -j"${FIBERSPH_JOBS:-2}"
