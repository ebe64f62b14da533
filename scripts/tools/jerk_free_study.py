#!/usr/bin/env python3
"""Issue 21's jerk-never-active study: random joint-space cases planned with every jerk limit times
1000, each plan's t_e against its second-order bound (docs/planner.md).

On each shipped robot (Comau Racer 3, Puma 560): lines whose torques bind (the URDF's efforts times
0.25 ... 0.7, the drive file's friction in the torque) and quintic splines through four waypoints;
velocity limits 1 ... 4 rad/s, accelerations 5 ... 40 rad/s^2, jerks 4000 rad/s^3 per joint. The
cases follow from the seed alone, so a study can be run again.

  scripts/tools/jerk_free_study.py --seed 1414 [--per-class 10] [--range-limit 3.1416] [--keep DIR]

Prints one line per case and the mean, the worst and the count above 1 %; cases without a feasible
motion (the plan exits 3) are counted and left out.
"""
import argparse
import json
import os
import random
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# The URDFs' efforts (N m), and the torque-speed curve the drive files give.
ROBOTS = {
    "puma560": {"effort": [100.0] * 6, "torque_speed": "constant"},  # its drive file has no curve
    "racer3": {"effort": [151.0, 178.0, 74.0, 34.0, 23.0, 18.0], "torque_speed": "drives"},
}


def urdf_ranges(path):
    import xml.etree.ElementTree as ET

    out = []
    for j in ET.parse(path).getroot().iter("joint"):
        lim = j.find("limit")
        if j.get("type") == "revolute" and lim is not None:
            out.append((float(lim.get("lower")), float(lim.get("upper"))))
    return out


def case_yaml(name, robot, rng, kind, clip):
    spec = ROBOTS[robot]
    # The URDF's joint ranges (within +-clip), a tenth kept free at either end.
    ranges = [(max(lo, -clip), min(hi, clip)) for lo, hi in urdf_ranges(os.path.join(ROOT, "examples/robots",
                                                                                      robot + ".urdf"))]
    shrink = [(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo)) for lo, hi in ranges]
    points = 2 if kind == "torque_line" else 4
    waypoints = [[round(rng.uniform(lo, hi), 6) for lo, hi in shrink] for _ in range(points)]
    v = [round(rng.uniform(1, 4), 4) for _ in range(6)]
    a = [round(rng.uniform(5, 40), 4) for _ in range(6)]
    lines = [
        "scenario: %s" % name,
        "mode: joint_space",
        "robot:",
        "  name: %s" % robot,
        "  urdf: %s/examples/robots/%s.urdf" % (ROOT, robot),
        "  drives: %s/examples/robots/%s.drives.yaml" % (ROOT, robot),
        "  base_link: base_link",
        "  tip_link: flange",
        "  limits:",
        "    velocity_rad_s: %s" % v,
        "    acceleration_rad_s2: %s" % a,
        "    jerk_rad_s3: %s" % ([4000.0] * 6),
    ]
    if kind == "torque_line":
        scale = rng.uniform(0.25, 0.7)
        lines.append("    torque_N_m: %s" % [round(e * scale, 4) for e in spec["effort"]])
        lines.append("    torque_speed: %s" % spec["torque_speed"])
    lines += [
        "path:",
        "  interpolation: %s" % ("linear" if kind == "torque_line" else "quintic_spline"),
        "  waypoints_rad:",
    ]
    lines += ["    - %s" % w for w in waypoints]
    lines.append("planner: {N_s: 102, N_z: 1020, N_ch: 10}")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--per-class", type=int, default=10, help="cases per robot and class")
    ap.add_argument("--cli", default=os.path.join(ROOT, "build/host/cograsp"))
    ap.add_argument("--keep", help="directory to keep the scenarios and plans in")
    ap.add_argument("--range-limit", type=float, default=float("inf"),
                    help="rad: waypoints within +-this too (the Racer 3's wrist turns +-47 rad)")
    args = ap.parse_args()
    if args.keep:
        os.makedirs(args.keep, exist_ok=True)
        study(args, args.keep)
    else:
        # Each plan's trajectory.csv is tens of MB for the long Racer 3 cases: removed afterwards.
        with tempfile.TemporaryDirectory(prefix="cograsp_study_") as work:
            study(args, work)


def study(args, work):
    rng = random.Random(args.seed)
    prices, infeasible = [], 0
    for robot in ("racer3", "puma560"):
        for kind in ("torque_line", "spline"):
            for i in range(args.per_class):
                name = "%s_%s_%d" % (robot, kind, i)
                scenario = os.path.join(work, name + ".yaml")
                with open(scenario, "w") as f:
                    f.write(case_yaml(name, robot, rng, kind, args.range_limit))
                out = os.path.join(work, name)
                r = subprocess.run([args.cli, "plan", scenario, "--out", out, "--no-plots", "--jerk-scale", "1000"],
                                   capture_output=True, text=True)
                if r.returncode == 3:
                    infeasible += 1
                    print("%-24s no feasible motion" % name, flush=True)
                    continue
                if r.returncode != 0:
                    print("%-24s plan failed (%d): %s" % (name, r.returncode, r.stderr.strip().splitlines()[-1]))
                    sys.exit(1)
                plan = json.load(open(os.path.join(out, "plan.json")))
                price = 100 * (plan["duration_s"] / plan["lower_bound_s"] - 1)
                dp3 = 100 * (plan["dp3_duration_s"] / plan["lower_bound_s"] - 1)
                prices.append(price)
                print("%-24s t_e %.5f s  bound %.5f s  %+.3f %%  (DP3 %+.3f %%)" %
                      (name, plan["duration_s"], plan["lower_bound_s"], price, dp3), flush=True)
    if prices:
        print("seed %d: %d cases, mean %+.3f %%, worst %+.3f %%, %d above 1 %%; %d without a feasible motion" %
              (args.seed, len(prices), sum(prices) / len(prices), max(prices), sum(p > 1 for p in prices),
               infeasible))


if __name__ == "__main__":
    main()
