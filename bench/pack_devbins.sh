#!/usr/bin/env bash
# pack_devbins.sh DIR...: the builds to carry to the device machine (.devbin and variants) as one
# stripped, gzip-compressed .devpack.tgz (about 4 MB a build instead of 14; carry holds 64 MiB).
# On the device: tar xzf .devpack.tgz (before any script that runs a build).
set -euo pipefail
cd "$(dirname "$0")/.."
S=/tmp/devpack_stage && rm -rf "$S" && mkdir -p "$S"
for d in "$@"; do
  [ -x "$d/fibersph" ] || { echo "pack_devbins.sh: $d/fibersph missing" >&2; exit 1; }
  cp -r "$d" "$S/$(basename "$d")"
  for b in "$S/$(basename "$d")"/fibersph* "$S/$(basename "$d")"/fsph_gpu_tests; do [ ! -f "$b" ] || strip "$b"; done
done
# Written aside and renamed: a device call made meanwhile carries the previous pack whole.
P=${PACK:-.devpack.tgz}  # PACK=.devpack_NAME.tgz: a second pack beside the full one
tar czf "$P.part" -C "$S" $(for d in "$@"; do basename "$d"; done)
mv "$P.part" "$P"
ls -la "$P"
