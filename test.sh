#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (unit and validation) through CTest.
set -euo pipefail
cd "$(dirname "$0")"
scripts/install_deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j2 --timeout 1500 "$@"
