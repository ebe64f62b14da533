#!/usr/bin/env bash
# The main job. For now: the robot model of both shipped robots at a test pose, through the CLI.
# (Planning, table compilation and the SIL run join here as they land.)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/setup.sh
cmake --preset host >/dev/null
cmake --build --preset host --target cograsp
cli=build/host/cograsp
robots=examples/robots
echo "== Puma 560 at qn = [0, pi/4, pi, 0, pi/4, 0], rigid bodies"
"$cli" model $robots/puma560.urdf --base base_link --tip flange --q 0,0.7853981633974483,3.141592653589793,0,0.7853981633974483,0
echo "== Comau Racer 3 with (assumed) drive data, moving"
"$cli" model $robots/racer3.urdf --base base_link --tip flange --q 0,0.3,-0.5,0,0.8,0 --qd 1,1,1,1,1,1 --qdd 5,5,5,5,5,5 \
  --drives $robots/racer3.drives.yaml
