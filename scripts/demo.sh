#!/usr/bin/env bash
# The main job: the paper's cooperative-grasping task checked and planned (DP3, both jerk limits),
# with plots, compiled into the controller's interpolation tables, and the moderate plan run on the
# firmware controller against the simulated robots and box (SIL), then 200 times with the
# uncertainties of the scenario's sweep block drawn per run (a robustness campaign).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/setup.sh
cmake --preset host >/dev/null
cmake --build --preset host --target cograsp _cograsp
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
echo "== paper_moderate: SIL run of the firmware controller (fixed point) on the simulated robots and box"
"$cli" sil examples/paper_moderate.yaml --plan "$out/paper_moderate" --out "$out/sil_moderate" | head -n -1
echo "== paper_moderate: 200 SIL runs with uncertain robots, object, contacts, sensors and drives"
"$cli" sweep examples/paper_moderate.yaml --plan "$out/paper_moderate" --runs 200 --out "$out/sweep_moderate"
echo
echo "Plans, trajectories (400 us samples) and plots:"
ls -1 "$out"/paper_*/plan.json "$out"/paper_*/trajectory.csv "$out"/paper_*/*.png "$out"/paper_*/table.* "$out"/sil_moderate/* \
  "$out"/sweep_moderate/summary.json "$out"/sweep_moderate/runs.csv "$out"/sweep_moderate/sweep.png
echo
echo "From Python (the module is built): PYTHONPATH=build/host/python python3 examples/python/paper.py"
