#!/usr/bin/env bash
# The one device call for what is owed (the last section of bench/results/gpu_register_cap.md), most
# needed first; every stage writes under $OUT as it goes, so a call cut short returns what ran.
# Here first: bench/prepare_all_devbins.sh; carry .devpack.tgz (this script unpacks it).
#  a. the device arithmetic tests (tests/gpu), the dam-break snapshots of .devbin and .devbin_rows2 (two rows a
#     pair-buffer handover) byte for byte against .devbin_gather's (the last build whose parity passed on a card),
#     and 1 M timings of the three (and .devbin_ddt_series's, when packed);
#  b. CPU/GPU parity of the SymplecticSorts 1 copies of SORT1_CASES (PARITY_DEFAULTS=1: every case too);
#  c. timings at 3.9 M and 15.9 M against .devbin_base (a3b03e8, timed on both kinds of card), and the
#     synchronised per-part profile of .devbin at 1 M.
#   bench/gpu_call.sh          (stages: bench/gpu_change_check.sh)
set -u
cd "$(dirname "$0")/.."
[ -f .devpack.tgz ] && tar xzf .devpack.tgz
O=${OUT:-/tmp/fsph_out} && mkdir -p "$O"
F="verlet_cubic symplectic_wendland symplectic_wendland_sort1"
# ddt_series (when packed): the density diffusion's series without its |x| < 1e-2 test (bench/diag_variants.txt)
ds=() && [ -x .devbin_ddt_series/fibersph ] && ds=(ddt_series:.devbin_ddt_series)
STAGES="math same_bits timings" SAME_BITS="gather:.devbin_gather new:.devbin rows2:.devbin_rows2 ${ds[*]}" \
  SPECS="gather:.devbin_gather:3 new:.devbin:3 rows2:.devbin_rows2:3 ${ds[*]/%/:3}" \
  TIME_DPS=0.0045 FORMS="$F" OUT=$O/a bench/gpu_change_check.sh
STAGES=parity REACHES=default PARITY_DEFAULTS=${PARITY_DEFAULTS:-0} \
  SORT1_CASES="${SORT1_CASES-dambreak3d dambreak2d_koshizuka poiseuille2d couette_fibres2d tank_at_rest2d}" OUT=$O/b bench/gpu_change_check.sh
STAGES="timings profile" SPECS="base:.devbin_base:3 new:.devbin:3" TIME_DPS="0.00283 0.00175" FORMS="$F" PROFILE_BIN=.devbin \
  OUT=$O/c bench/gpu_change_check.sh
