#!/usr/bin/env bash
# The main job: the paper's cooperative-grasping task checked and planned (DP3, both jerk limits),
# with plots, and compiled into the controller's interpolation tables. The SIL run joins here.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/setup.sh
cmake --preset host >/dev/null
cmake --build --preset host --target cograsp
cli=build/host/cograsp
out=${COGRASP_DEMO_OUT:-build/demo}
for case in moderate fast; do
  echo "== paper_${case}: what the path asks of the robots"
  "$cli" check examples/paper_${case}.yaml
  echo "== paper_${case}: time-optimal jerk-limited plan"
  "$cli" plan examples/paper_${case}.yaml --out "$out/paper_${case}"
  echo "== paper_${case}: independent check of the trajectory"
  "$cli" verify "$out/paper_${case}" | tail -n 1
  echo "== paper_${case}: interpolation table for the controller"
  "$cli" table compile "$out/paper_${case}" 2>/dev/null | head -n 1
  "$cli" table verify "$out/paper_${case}/table.bin" --plan "$out/paper_${case}" | tail -n 1
done
echo
echo "Plans, trajectories (400 us samples) and plots:"
ls -1 "$out"/paper_*/plan.json "$out"/paper_*/trajectory.csv "$out"/paper_*/*.png "$out"/paper_*/table.*
