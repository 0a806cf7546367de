#!/usr/bin/env bash
# On the device machine: CPU/GPU parity of the plastic wall model (ViscoBoundPlasticSlipLength) on
# the implicit case of xml_cases/ and on the explicit Bingham dam break given the same wall model,
# both through bench/gpu_check.sh (parity only; passed on an H100 on 2026-12-22, bench/results/gpu_parity.md).
# .devbin carried. CASES (default the implicit plastic-wall case) are run with the explicit one:
# bench/gpu_pending.sh gives every case.
set -uo pipefail
cd "$(dirname "$0")/.."
mkdir -p /tmp/pwall
explicit=/tmp/pwall/bingham_dambreak2d_plasticwall_explicit_Def.xml
sed 's#<parameter key="ViscoBoundFactor" value="1" />#<parameter key="ViscoBoundFactor" value="0.1" /><parameter key="ViscoBoundPlasticSlipLength" value="0.01" />#' \
  xml_cases/bingham_dambreak2d_Def.xml > "$explicit"
grep -q ViscoBoundPlasticSlipLength "$explicit" || { echo "the case edit did not match"; exit 1; }
PARITY_CASES="${CASES:-xml_cases/bingham_dambreak2d_plasticwall_Def.xml} $explicit" IMPLICIT_DPS= LBOX_DP= PROFILE_DP= FORMS= \
  bench/gpu_check.sh
