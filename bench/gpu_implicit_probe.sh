#!/usr/bin/env bash
# On the device machine: the CG iterations of each of the first STEPS steps of an implicit case (CASE, default
# bingham_poiseuille2d_implicit), GPU single against CPU single and CPU double, for each build of BINS
# (label:bin_dir). The runs start from the same particles, so the first step whose count differs is where the
# engines' solves part (session 27: the GPU single run averaged 28.90 a step after bd6514c, 31.85 before, the CPU
# 31.79). Per step from run.json's totals of runs of 1..STEPS steps. Table to $OUT/implicit_probe.txt.
#   BINS="new:.devbin prev:.devbin_prev" bench/gpu_implicit_probe.sh
set -uo pipefail
cd "$(dirname "$0")/.."
OUT=${OUT:-/tmp/fsph_out} && mkdir -p "$OUT"
CASE=${CASE:-xml_cases/bingham_poiseuille2d_implicit_Def.xml}
W=/tmp/fsph_probe && rm -rf "$W" && mkdir -p "$W"
for spec in ${BINS:-new:.devbin}; do
  IFS=: read -r label bin <<< "$spec"
  for run in gpu:single cpu:single cpu:double; do
    IFS=: read -r engine precision <<< "$run"
    for n in $(seq "${STEPS:-12}"); do
      d="$W/$label.$engine.$precision.$n"
      LD_LIBRARY_PATH="$PWD/$bin/lib" "$bin/fibersph" "$CASE" "$d" -"$engine" --precision "$precision" \
        --max-steps "$n" --tout 1e9 --quiet > "$d.log" 2>&1 || echo "$label $engine $precision $n: run failed: $(tail -1 "$d.log")"
    done
  done
done
python3 - "$W" "${STEPS:-12}" ${BINS:-new:.devbin} <<'PY' | tee "$OUT/implicit_probe.txt"
import json, os, sys
w, steps, specs = sys.argv[1], int(sys.argv[2]), [s.split(":")[0] for s in sys.argv[3:]]
def totals(label, run):
    out = []
    for n in range(1, steps + 1):
        try:
            x = json.load(open(os.path.join(w, f"{label}.{run}.{n}", "run.json")))["implicit_viscosity"]
            out.append((x["iterations_per_step"]["mean"] * n, x["residual_reached"]["max"]))
        except (OSError, KeyError, ValueError):
            out.append((float("nan"), float("nan")))
    return out
for label in specs:
    runs = {r: totals(label, r) for r in ("gpu.single", "cpu.single", "cpu.double")}
    print(f"{label}: CG iterations of each step (the largest true residual so far), GPU single / CPU single / CPU double")
    prev = {r: 0.0 for r in runs}
    first = None
    for n in range(steps):
        cells = []
        for r in runs:
            tot, res = runs[r][n]
            cells.append(f"{tot - prev[r]:5.0f} ({res:.1e})")
            prev[r] = tot
        if first is None and cells[0].split()[0] != cells[1].split()[0]:
            first = n + 1
        print(f"  step {n + 1:3d}: " + " / ".join(cells))
    print(f"  first step where GPU single and CPU single differ: {first}")
PY
