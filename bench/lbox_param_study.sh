#!/usr/bin/env bash
# L-box parameter study (issue 6): reruns the runs of bench/results/lbox_param_study.csv.
#
# Each run is a copy of xml_cases/lbox/lbox_Def.xml with these parameters set (the others as in
# the file): ViscoBoundFactor, HBP_m, visco_max (none = no cap), reservoir length L (gate at x = L),
# fill height H, gate speed V (lifted 10 cm, i.e. for 0.1/V s), dp. It runs on the CPU with
# --threads 1 (so that two runs can share a 2-core machine), then measures the front (from the
# back wall, x = 0) and the orientation bands at t = 0.6 s downstream of the gate (x >= L + 2 cm)
# with build/bin/fibersph-measure, and appends one CSV row.
#
# Usage:
#   bench/lbox_param_study.sh [--jobs N] [--out CSV] [--tmax T] [--threads N] [--bin DIR] [--work DIR] [--reuse] [RUN ...]
#   --reuse: a run whose WORK/NAME/run.json says completed is measured again, not rerun.
#   RUN = name:vbf:m:cap:L:H:V:dp[:ci]   e.g. base:0:1:0.05:0.15:0.29:1:0.01 (ci: C_I, default: the file's)
#   Without RUN arguments the study's runs (the list below) are run.
# Columns: run,vbf,hbp_m,visco_max,res_length,fill_height,gate_speed,dp,c_i,tmax,particles,fluid,
#   front_06,speed_peak,t_peak,speed_06,speed_ratio,wall_a_xx,wall_a_yy,centre_a_xx,centre_a_yy,
#   centre_lambda_max,steps,dt_viscous_steps,mu_app_max,excluded,wall_seconds,threads,status,machine,date
# speed_ratio = speed_06 / speed_peak; wall_* = mean of the wall_ymin and wall_ymax bands (1 cm).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="$ROOT/build/bin"
OUT="$ROOT/bench/results/lbox_param_study.csv"
WORK="${TMPDIR:-/tmp}/lbox_param_study"
JOBS=2
TMAX=0.8
THREADS=1
REUSE=0
RUNS=()
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) JOBS="$2"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    --tmax) TMAX="$2"; shift 2 ;;
    --threads) THREADS="$2"; shift 2 ;;
    --bin) BIN="$2"; shift 2 ;;
    --reuse) REUSE=1; shift ;;
    --work) WORK="$2"; shift 2 ;;
    -h|--help) sed -n 2,20p "$0"; exit 0 ;;
    *) RUNS+=("$1"); shift ;;
  esac
done
if [ ${#RUNS[@]} -eq 0 ]; then
  # name:vbf:m:cap:L:H:V:dp (the study's runs, in the order of the CSV)
  RUNS=(
    # dp = 0.01 (the case's resolution)
    old_default:1:1:0.05:0.10:0.25:1:0.01
    nocap_L10H25:1:1:none:0.10:0.25:1:0.01
    nocap_L15H29:1:1:none:0.15:0.29:1:0.01
    vbf0_L15H29:0:1:none:0.15:0.29:1:0.01
    vbf0_L15H29_c05:0:1:0.05:0.15:0.29:1:0.01
    vbf0_L15H29_c05_ci015:0:1:0.05:0.15:0.29:1:0.01:0.015
    vbf0_L15H25_c05:0:1:0.05:0.15:0.25:1:0.01
    vbf0_L15H25_c05_ci05:0:1:0.05:0.15:0.25:1:0.01:0.05
    vbf1_L15H25_c05:1:1:0.05:0.15:0.25:1:0.01
    # dp = 0.02 screening (4 fluid rows across the box: trends only)
    s_vbf1_L15H29:1:1:none:0.15:0.29:1:0.02
    s_vbf0_L15H29:0:1:none:0.15:0.29:1:0.02
    s_vbf0_L15H29_m03:0:0.3:none:0.15:0.29:1:0.02
    s_vbf0_L15H29_m03_v2:0:0.3:none:0.15:0.29:2:0.02
    s_vbf0_L15H29_m5:0:5:none:0.15:0.29:1:0.02
    s_vbf0_L20H29:0:1:none:0.20:0.29:1:0.02
    s_vbf1_L10H25_c05:1:1:0.05:0.10:0.25:1:0.02
    s_vbf1_L15H29_c05:1:1:0.05:0.15:0.29:1:0.02
    s_vbf03_L15H29_c05:0.3:1:0.05:0.15:0.29:1:0.02
    s_vbf0_L15H29_c05:0:1:0.05:0.15:0.29:1:0.02
    s_vbf0_L15H29_c1:0:1:0.1:0.15:0.29:1:0.02
    s_vbf0_L15H29_c03:0:1:0.03:0.15:0.29:1:0.02
    s_vbf0_L125H29_c05:0:1:0.05:0.125:0.29:1:0.02
    s_vbf0_L15H25_c05:0:1:0.05:0.15:0.25:1:0.02
    s_vbf0_L15H29_c05_v05:0:1:0.05:0.15:0.29:0.5:0.02
    s_vbf0_L15H29_c05_v2:0:1:0.05:0.15:0.29:2:0.02
    s_vbf0_L15H29_c05_ci02:0:1:0.05:0.15:0.29:1:0.02:0.02
    s_vbf0_L15H29_c05_ci05:0:1:0.05:0.15:0.29:1:0.02:0.05
  )
fi
BASE="$ROOT/xml_cases/lbox/lbox_Def.xml"
mkdir -p "$WORK" "$(dirname "$OUT")"
MACHINE="$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //') ($(nproc) cores)"
HEADER="run,vbf,hbp_m,visco_max,res_length,fill_height,gate_speed,dp,c_i,tmax,particles,fluid,front_06,speed_peak,t_peak,speed_06,speed_ratio,wall_a_xx,wall_a_yy,centre_a_xx,centre_a_yy,centre_lambda_max,steps,dt_viscous_steps,mu_app_max,excluded,wall_seconds,threads,status,machine,date"
[ -s "$OUT" ] || echo "$HEADER" >"$OUT"

make_case() {  # base out vbf m cap L H V dp ci
  python3 - "$@" <<'EOF'
import re, sys
base, out, vbf, m, cap, L, H, V, dp, ci = sys.argv[1:11]
s = open(base).read()
def sub(pat, rep, s, count=1):
    s2, n = re.subn(pat, rep, s, count=count, flags=re.S)
    if n != count: sys.exit("lbox_param_study: pattern not found: " + pat)
    return s2
L, H, V = float(L), float(H), float(V)
s = sub(r'(<parameter key="ViscoBoundFactor" value=")[^"]*', r'\g<1>' + vbf, s)
s = sub(r'(<HBP_m value=")[^"]*', r'\g<1>' + m, s)
if ci: s = sub(r'(<interaction value=")[^"]*', r'\g<1>' + ci, s)
s = re.sub(r'\s*<visco_max [^>]*/>', '', s)
if cap != "none":
    s = sub(r'(<HBP_n [^>]*/>)', r'\1\n                    <visco_max value="' + cap + '" />', s)
# the fluid box (first drawbox after setmkfluid) and the gate (drawbox comment="the gate")
s = sub(r'(<setmkfluid mk="0" />\s*<drawbox>.*?<size x=")[^"]*(" y="[^"]*" z=")[^"]*', r'\g<1>%g\g<2>%g' % (L, H), s)
s = sub(r'(<drawbox comment="the gate">.*?<point x=")[^"]*', r'\g<1>%g' % L, s)
s = sub(r'(<mvrect id="1" duration=")[^"]*', r'\g<1>%g' % (0.1 / V), s)
s = sub(r'(<mvrect id="1".*?<vel x="0" y="0" z=")[^"]*', r'\g<1>%g' % V, s)
# the lattice origin on a multiple of dp, so that the walls (x, y, z = 0) are particle rows at any dp
import math
k = math.ceil(0.05 / float(dp) - 1e-9)
s = sub(r'(<pointmin x=")[^"]*(" y=")[^"]*(" z=")[^"]*', r'\g<1>%g\g<2>%g\g<3>%g' % ((-k * float(dp),) * 3), s)
open(out, "w").write(s)
EOF
}

one_run() {  # spec
  IFS=: read -r name vbf m cap L H V dp ci <<<"$1"
  local dir="$WORK/$name" case="$WORK/${name}_Def.xml"
  if [ "$REUSE" = 1 ] && grep -q '"status": "completed"' "$dir/run.json" 2>/dev/null; then
    echo "reusing $dir"
  else
    rm -rf "$dir"
    make_case "$BASE" "$case" "$vbf" "$m" "$cap" "$L" "$H" "$V" "$dp" "${ci:-}"
    "$BIN/fibersph" "$case" "$dir" -cpu --threads "$THREADS" --tmax "$TMAX" --dp "$dp" --quiet >"$WORK/$name.log" 2>&1 || true
  fi
  local xmin band
  xmin=$(python3 -c "print($L + 0.02)")
  band=$(python3 -c "print(max(0.01, $dp))")
  "$BIN/fibersph-measure" front "$dir" --out "$WORK/$name.front.csv" || true
  "$BIN/fibersph-measure" orient "$dir" --time 0.6 --xmin "$xmin" --band "$band" --out "$WORK/$name.orient.csv" || true
  python3 - "$dir/run.json" "$WORK/$name.front.csv" "$WORK/$name.orient.csv" "$name" "$vbf" "$m" "$cap" "$L" "$H" "$V" "$dp" "${ci:-file}" "$TMAX" "$MACHINE" <<'EOF' >>"$OUT"
import csv, json, math, sys, datetime
rj, fr, orf, name, vbf, m, cap, L, H, V, dp, ci, tmax, machine = sys.argv[1:15]
def num(x):
    try: return float(x)
    except: return math.nan
try: r = json.load(open(rj))
except Exception: r = {}
rows = []
try: rows = [{k: num(v) for k, v in row.items()} for row in csv.DictReader(open(fr))]
except Exception: pass
f06 = s06 = peak = tpeak = math.nan
if rows:
    near = min(rows, key=lambda q: abs(q["t"] - 0.6))
    if abs(near["t"] - 0.6) < 0.03: f06, s06 = near["front"], near["speed"]
    ok = [q for q in rows if not math.isnan(q["speed"])]
    if ok:
        best = max(ok, key=lambda q: q["speed"]); peak, tpeak = best["speed"], best["t"]
bands = {}
try:
    for row in csv.DictReader(open(orf)): bands[row["band"]] = {k: num(v) for k, v in row.items() if k != "band"}
except Exception: pass
def b(band, key): return bands.get(band, {}).get(key, math.nan)
wxx = (b("wall_ymin", "a_xx") + b("wall_ymax", "a_xx")) / 2
wyy = (b("wall_ymin", "a_yy") + b("wall_ymax", "a_yy")) / 2
parts = r.get("particles", {})
mu = r.get("rheology", {}).get("apparent_viscosity_seen_pa_s", {}).get("max", math.nan)
ratio = s06 / peak if peak and not math.isnan(peak) else math.nan
g = lambda x: "%.4g" % x if isinstance(x, float) else str(x)
if ci == 'file':
    ci = '%g' % r.get('orientation', {}).get('mks', [{}])[0].get('interaction', math.nan)
out = [name, vbf, m, cap, L, H, V, dp, ci, tmax, parts.get("total", ""), parts.get("fluid", ""), g(f06), g(peak), g(tpeak), g(s06), g(ratio),
       g(wxx), g(wyy), g(b("centre_y", "a_xx")), g(b("centre_y", "a_yy")), g(b("centre_y", "lambda_max_of_mean")),
       r.get("steps", ""), r.get("dt", {}).get("limited_by", {}).get("viscous", ""), g(mu), r.get("excluded", {}).get("total", ""),
       g(r.get("wall_seconds", math.nan)), r.get("threads", ""), r.get("status", "missing").split(":")[0].replace(",", ";"),
       '"' + machine + '"', datetime.date.today().isoformat()]
print(",".join(str(x) for x in out))
EOF
  echo "done: $name ($(tail -1 "$OUT" | cut -d, -f12-16))"
}

running=0
for spec in "${RUNS[@]}"; do
  one_run "$spec" &
  running=$((running + 1))
  if [ "$running" -ge "$JOBS" ]; then wait -n; running=$((running - 1)); fi
done
wait
echo "results: $OUT"
