#!/usr/bin/env bash
# Regenerate the paper comparison figures and tables in docs/paper/ (after `pip install .`):
#   bash docs/paper/regenerate.sh
# Runs the six scenarios of scenarios/paper/ into out/paper/ (not committed), then compares them in
# the groups of the paper's Figures 6 (EMA vs EHA), 7-8 (worn brake) and 9 (asymmetric shutdown).
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=out/paper
for case in rto_ema rto_eha rto_worn_brake rto_worn_brake_rudder rto_engine_asym rto_engine_asym_rudder; do
  gear-plugin run "scenarios/paper/$case.toml" --out "$runs/$case" > /dev/null
done
gear-plugin compare "$runs/rto_ema" "$runs/rto_eha" --out docs/paper/fig6_ema_vs_eha
gear-plugin compare "$runs/rto_eha" "$runs/rto_worn_brake" "$runs/rto_worn_brake_rudder" --out docs/paper/fig7_8_worn_brake
gear-plugin compare "$runs/rto_eha" "$runs/rto_engine_asym" "$runs/rto_engine_asym_rudder" --out docs/paper/fig9_engine_asym
gear-plugin compare "$runs"/rto_* --out docs/paper/all_cases
gear-plugin report "$runs"/rto_* --out "$runs/report.html"
