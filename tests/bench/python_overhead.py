#!/usr/bin/env python3
"""What planning through the Python module costs beyond the CLI's own computation (issue 24: within
5 % of the CLI's solve time).

For each case the CLI plans it (`cograsp plan`, its plan.json's sample, solve and bound times: the
computation alone, without process start, file reading and writing), and the module plans it from
Python (wall clock around the call). The overhead is the difference of the medians over the runs,
as a share of the CLI's solve time; the binding's own share is the call's wall clock less the
computation it reports (plan.sample_time + solve_time + bound_time), over the same solve time. A fresh
CLI process pays its first page faults in DP3's arrays, which a warm Python process has paid already:
that is why the first figure can be below zero.

    PYTHONPATH=build/host/python python3 tests/bench/python_overhead.py [--cli build/host/cograsp] [--runs 7]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

import cograsp

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
PUMA = os.path.join(ROOT, "examples", "robots", "puma560.urdf")
Q0, Q1 = [0.0, -0.3, 0.2, 0.0, 0.4, 0.0], [1.2, 0.4, -0.6, 1.5, -0.4, 1.1]
LIMITS = dict(v_max=2.0, a_max=8.0, j_max=60.0)


def line_scenario(directory):
    """The joint line plan_joint_path plans, as a scenario file for the CLI."""
    vec = lambda v: "[" + ", ".join(map(repr, v)) + "]"  # noqa: E731
    path = os.path.join(directory, "line.yaml")
    with open(path, "w") as f:
        f.write(f"""scenario: joint path
mode: joint_space
robot:
  name: puma560
  urdf: {PUMA}
  base_link: base_link
  tip_link: flange
  limits: {{velocity_rad_s: {vec([2.0] * 6)}, acceleration_rad_s2: {vec([8.0] * 6)}, jerk_rad_s3: {vec([60.0] * 6)}}}
path: {{interpolation: linear, waypoints_rad: [{vec(Q0)}, {vec(Q1)}]}}
""")
    return path


def cli_times(cli, scenario, runs, work):
    compute, solve = [], []
    for i in range(runs):
        out = os.path.join(work, f"cli{i}")
        subprocess.run([cli, "plan", scenario, "--out", out, "--no-plots"], check=True, capture_output=True)
        with open(os.path.join(out, "plan.json")) as f:
            p = json.load(f)
        compute.append(p["sample_time_s"] + p["solve_time_s"] + p["bound_time_s"])
        solve.append(p["solve_time_s"])
    return statistics.median(compute), statistics.median(solve)


def python_times(call, runs):
    wall, binding = [], []
    for _ in range(runs):
        t0 = time.perf_counter()
        plan = call()
        wall.append(time.perf_counter() - t0)
        binding.append(wall[-1] - (plan.sample_time + plan.solve_time + plan.bound_time))
    return statistics.median(wall), statistics.median(binding)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", default=os.path.join(ROOT, "build", "host", "cograsp"))
    parser.add_argument("--runs", type=int, default=7)
    args = parser.parse_args()
    robot = cograsp.Robot.from_urdf(PUMA, "base_link", "flange")
    with tempfile.TemporaryDirectory() as work:
        line = line_scenario(work)
        cases = [
            ("paper_moderate: plan(scenario)", os.path.join(ROOT, "examples", "paper_moderate.yaml"), None),
            ("paper_fast: plan(scenario)", os.path.join(ROOT, "examples", "paper_fast.yaml"), None),
            ("joint_line.yaml: plan(scenario)", os.path.join(ROOT, "examples", "joint_line.yaml"), None),
            ("Puma line: plan_joint_path(...)", line,
             lambda: cograsp.plan_joint_path(robot, [Q0, Q1], **LIMITS)),
        ]
        print(f"{'case':34} {'CLI compute':>12} {'CLI solve':>10} {'Python call':>12} {'overhead':>9} {'binding':>9}")
        for name, scenario, call in cases:
            compute, solve = cli_times(args.cli, scenario, args.runs, work)
            if call is None:
                s = cograsp.load_scenario(scenario)
                call = lambda s=s: cograsp.plan(s)  # noqa: E731
            wall, binding = python_times(call, args.runs)
            print(f"{name:34} {compute:10.4f} s {solve:8.4f} s {wall:10.4f} s {100 * (wall - compute) / solve:+8.2f} %"
                  f" {100 * binding / solve:+8.2f} %")


if __name__ == "__main__":
    main()
