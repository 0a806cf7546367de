#!/usr/bin/env bash
# Installs the Debian packages FiberSPH builds with, only when one is missing.
set -euo pipefail
pkgs=(build-essential cmake ninja-build libpugixml-dev libeigen3-dev libvtk9-dev libgtest-dev nlohmann-json3-dev
      paraview xvfb python3-numpy)
missing=()
for p in "${pkgs[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# pvpython (tools/fibersph_render_orient.py): Debian's python3-paraview conflicts with
# python3-vtk9, which libvtk9-dev needs, so it is unpacked, not installed, into PV_PREFIX (same
# version as paraview), behind a /usr/local/bin/pvpython wrapper: a symlink would not find
# pvpython's Python modules, which it looks for beside the real executable.
PV_PREFIX=/opt/fibersph-pvpython
pv_ver=$(dpkg-query -W -f='${Version}' paraview)
if [ "$(cat "$PV_PREFIX/VERSION" 2>/dev/null || true)" != "$pv_ver" ]; then
  echo "unpacking python3-paraview $pv_ver into $PV_PREFIX"
  tmp=$(mktemp -d)
  chmod a+rwx "$tmp"  # apt-get download writes as user _apt
  (cd "$tmp" && apt-get download -qq "python3-paraview=$pv_ver") ||
    { $SUDO apt-get update -qq && (cd "$tmp" && apt-get download -qq "python3-paraview=$pv_ver"); }
  $SUDO rm -rf "$PV_PREFIX"
  $SUDO dpkg-deb -x "$tmp"/python3-paraview_*.deb "$PV_PREFIX"
  rm -rf "$tmp"
  exe="$PV_PREFIX/usr/bin/$(readlink "$PV_PREFIX/usr/bin/pvpython")"
  printf '#!/bin/sh\nexec %s "$@"\n' "$exe" | $SUDO tee /usr/local/bin/pvpython >/dev/null
  $SUDO chmod 755 /usr/local/bin/pvpython
  echo "$pv_ver" | $SUDO tee "$PV_PREFIX/VERSION" >/dev/null
fi
