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
echo "== paper_fast: robots 10 mm off their model (the paper's Fig. 7), the paper's grasp law, the regulated one,"
echo "   and the regulated one with the normal axis chosen for the plan (admittance: auto)"
# The fast scenario with admittance: auto, beside its plan (the robot files by their full path).
sed -e "s#robots/#$PWD/examples/robots/#" -e '/^admittance:/,$d' examples/paper_fast.yaml >"$out/paper_fast_auto.yaml"
echo "admittance: auto" >>"$out/paper_fast_auto.yaml"
"$cli" plan "$out/paper_fast_auto.yaml" --out "$out/paper_fast_auto" --no-plots | tail -n 1
"$cli" table compile "$out/paper_fast_auto" 2>/dev/null | head -n 1
for run in "paper:examples/paper_fast.yaml:paper_fast:paper law" \
  "regulated:examples/paper_fast.yaml:paper_fast:regulated law" \
  "regulated:$out/paper_fast_auto.yaml:paper_fast_auto:regulated law, admittance: auto"; do
  IFS=: read -r law scenario plan label <<<"$run"
  "$cli" sil "$scenario" --plan "$out/$plan" --out "$out/sil_fast_10mm_${law}_$plan" --geometric-error 0.01 \
    --grasp-control "$law" --no-plots --json |
    /usr/bin/python3 -c "import json, sys; d = json.load(sys.stdin); print('  $label: f_N %.1f...%.1f N, out of band %.3f s, slip %.2f mm, held %s' % (min(c['fN_min'] for c in d['contacts']), max(c['fN_max'] for c in d['contacts']), d['fN_out_of_bounds_s'], 1e3 * d['slip_max_m'], d['grasp_held']))" ||
    [ "${PIPESTATUS[0]}" -eq 1 ]
done
/usr/bin/python3 scripts/plot_grasp_laws.py "$out"/sil_fast_10mm_{paper_paper_fast,regulated_paper_fast,regulated_paper_fast_auto} \
  "$out/grasp_laws_fast_10mm.png"
echo "== paper_moderate: 200 SIL runs with uncertain robots, object, contacts, sensors and drives"
"$cli" sweep examples/paper_moderate.yaml --plan "$out/paper_moderate" --runs 200 --out "$out/sweep_moderate"
echo
echo "Plans, trajectories (400 us samples) and plots:"
ls -1 "$out"/paper_*/plan.json "$out"/paper_*/trajectory.csv "$out"/paper_*/*.png "$out"/paper_*/table.* "$out"/sil_moderate/* \
  "$out"/sweep_moderate/summary.json "$out"/sweep_moderate/runs.csv "$out"/sweep_moderate/sweep.png \
  "$out"/grasp_laws_fast_10mm.png
echo
echo "From Python (the module is built): PYTHONPATH=build/host/python python3 examples/python/paper.py"
