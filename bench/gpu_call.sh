#!/usr/bin/env bash
# The one device call for what is owed (the last section of bench/results/gpu_register_cap.md), most
# needed first; every stage writes under $OUT as it goes, so a call cut short returns what ran.
# Here first: bench/prepare_all_devbins.sh; carry .devpack.tgz (this script unpacks it).
#  0. bench/gpu_implicit_probe.sh: the implicit Poiseuille's CG iterations step by step, GPU single against the CPU,
#     on .devbin and on .devbin_cubic_fac_branch (bench/patches/cubic_fac_branch.patch: the cubic fac before bd6514c),
#     then that case's parity on the patched build (session 27's one failure, gpu_register_cap.md);
#  a. the device arithmetic tests (tests/gpu) and the parity of every case of xml_cases/ on the defaults
#     (SymplecticSorts 1 since session 27), with the plastic-wall pair;
#  b. timings of the three dam-break forms at 0.24, 1, 3.9 and 15.9 M particles against .devbin_base (a3b03e8),
#     and the synchronised per-part profile of .devbin at 1 M.
# 0 and a take about 5 minutes of card time and b about 5 more, so they are two calls (one call may last 10):
#   bench/gpu_call.sh 1; bench/gpu_call.sh 2          (stages: bench/gpu_change_check.sh)
set -u
cd "$(dirname "$0")/.."
[ -f .devpack.tgz ] && tar xzf .devpack.tgz
O=${OUT:-/tmp/fsph_out} && mkdir -p "$O"
part=${1:-1}
if [ "$part" = 1 ]; then
BINS="new:.devbin cfb:.devbin_cubic_fac_branch" STEPS=12 OUT=$O/probe bench/gpu_implicit_probe.sh
BIN=.devbin_cubic_fac_branch OUT=$O/cfb CASES=xml_cases/bingham_poiseuille2d_implicit_Def.xml bench/plastic_wall_parity.sh \
  > "$O/cfb_parity.txt" 2>&1; grep -E "poiseuille2d_implicit" "$O/cfb_parity.txt"
STAGES="math parity" REACHES=default PARITY_DEFAULTS=1 SORT1_CASES= OUT=$O/a bench/gpu_change_check.sh
else
STAGES="timings profile" SPECS="base:.devbin_base:3 new:.devbin:3" TIME_DPS="0.0075 0.0045 0.00283 0.00175" \
  FORMS="verlet_cubic symplectic_wendland symplectic_wendland_sort1" PROFILE_BIN=.devbin OUT=$O/b bench/gpu_change_check.sh
fi
