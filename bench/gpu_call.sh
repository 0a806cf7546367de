#!/usr/bin/env bash
# The one device call for what is owed (the last section of bench/results/gpu_register_cap.md), most
# needed first; every stage writes under $OUT as it goes, so a call cut short returns what ran.
# Here first: bench/prepare_all_devbins.sh; carry .devpack.tgz (unpacked here).
#  a. the device arithmetic tests (tests/gpu) and the parity of every case of xml_cases/ on the defaults,
#     with the plastic-wall pair (implicit cases at ViscoImplicitTolerance 1e-10: bench/gpu_check.sh);
#  b. timings of the three dam-break forms at 0.24, 1, 3.9 and 15.9 M particles against .devbin_base (a3b03e8),
#     and the synchronised per-part profile of .devbin at 1 M.
# a takes about 4 minutes of card time and b about 5, so they are two calls (one call may last 10):
#   bench/gpu_call.sh 1; bench/gpu_call.sh 2          (stages: bench/gpu_change_check.sh)
#   bench/gpu_call.sh small: b at 0.24 M only, on .devbin alone
# Session 28 also ran, in part 1, bench/gpu_implicit_probe.sh (the implicit Poiseuille's CG iterations step by
# step) and bench/gpu_implicit_cost.sh (the implicit L-box at 1.1 M), on .devbin against .devbin_prev (56e2900).
set -u
cd "$(dirname "$0")/.."
[ -f .devpack.tgz ] && tar xzf .devpack.tgz
O=${OUT:-/tmp/fsph_out} && mkdir -p "$O"
part=${1:-1}
if [ "$part" = 1 ]; then
STAGES="math parity" REACHES=default PARITY_DEFAULTS=1 SORT1_CASES= OUT=$O/a bench/gpu_change_check.sh
elif [ "$part" = small ]; then  # b at 0.24 M alone, this build alone (a minute)
STAGES="timings" SPECS="new:.devbin:3" TIME_DPS="0.0075" FORMS="verlet_cubic symplectic_wendland symplectic_wendland_sort1" \
  OUT=$O/b bench/gpu_change_check.sh
else
STAGES="timings profile" SPECS="base:.devbin_base:3 new:.devbin:3" TIME_DPS="0.0075 0.0045 0.00283 0.00175" \
  FORMS="verlet_cubic symplectic_wendland symplectic_wendland_sort1" PROFILE_BIN=.devbin OUT=$O/b bench/gpu_change_check.sh
fi
