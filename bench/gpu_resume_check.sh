#!/usr/bin/env bash
# On the device machine: --resume on the GPU engine, as tests/unit/test_resume.cpp on the CPU: the 2-D
# dam break (Symplectic, single) resumed from its snapshot 2 must write the whole run's later snapshots
# byte for byte; the slump (implicit viscosity, double: single cannot reach the CG tolerance; its solver
# guess is not in a snapshot) must stay within 10 x its CG tolerance of the whole run (velocities,
# against the largest speed). .devbin carried; ENGINE=cpu runs the same here.
set -uo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-.devbin}
export LD_LIBRARY_PATH="$PWD/$BIN/lib:${LD_LIBRARY_PATH:-}"
W=/tmp/fsph_resume && rm -rf "$W" && mkdir -p "$W"
status=0
check() {  # name case tmax tout dp precision
  local n=$1 c=$2 args=(-"${ENGINE:-gpu}" --precision "$6" --tmax "$3" --tout "$4" --quiet)
  [ "$5" != 0 ] && args+=(--dp "$5")
  $BIN/fibersph "$c" "$W/$n.whole" "${args[@]}" > "$W/$n.whole.log" 2>&1 || { echo "$n: whole run failed: $(tail -1 "$W/$n.whole.log")"; return 1; }
  $BIN/fibersph "$c" "$W/$n.resumed" "${args[@]}" --resume "$W/$n.whole/part_0002.fsph" > "$W/$n.resumed.log" 2>&1 \
    || { echo "$n: resumed run failed: $(tail -1 "$W/$n.resumed.log")"; return 1; }
}
if check dambreak2d xml_cases/dambreak2d_koshizuka_Def.xml 0.12 0.02 0.02 single; then
  same=0 files=0
  for f in "$W"/dambreak2d.resumed/part_*.fsph; do files=$((files + 1)); cmp -s "$f" "$W/dambreak2d.whole/$(basename "$f")" && same=$((same + 1)); done
  if [ "$files" -gt 0 ] && [ "$same" = "$files" ]; then echo "dambreak2d (Symplectic): $files snapshots after the resume byte-identical to the whole run's: PASS"
  else echo "dambreak2d (Symplectic): $same of $files snapshots identical: FAIL"; status=1; fi
else status=1; fi
if check slump3d xml_cases/slump3d_Def.xml 0.3 0.05 0.02 double; then
  ${PYTHON:-python3} - "$W/slump3d.whole" "$W/slump3d.resumed" <<'PY' || status=1
import sys
sys.path.insert(0, "tools")
import numpy as np
import fibersph_snapshot as f
whole, resumed = (f.list_snapshots(d)[-1] for d in sys.argv[1:])
a, b = f.read_snapshot(whole), f.read_snapshot(resumed)
ia, ib = np.argsort(a.fields["idp"].ravel()), np.argsort(b.fields["idp"].ravel())
va, vb = a.fields["vel"].reshape(-1, 3)[ia], b.fields["vel"].reshape(-1, 3)[ib]
rel = float(np.abs(va - vb).max() / np.abs(va).max())
ok = a.np == b.np and abs(a.time - b.time) < 1e-9 and rel < 10 * 1e-6
print(f"slump3d (implicit, t={b.time:.4f} s): max |dv| / vmax {rel:.2e} (bound 1e-05): {'PASS' if ok else 'FAIL'}")
sys.exit(0 if ok else 1)
PY
else status=1; fi
exit $status
