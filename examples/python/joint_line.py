#!/usr/bin/env python3
"""A straight joint-space line of the Puma 560 (or the 7-joint Panda) planned by cograsp, against the
closed-form double-S.

On a straight line q(s) = q0 + s (q1 - q0) every joint limit is a limit on s: |ṡ| ≤ min v_j/|Δq_j|,
and likewise for s̈ and s⃛. Without torque limits the time-optimal rest-to-rest motion is then the
double-S (jerk-limited, seven-segment) profile in s, whose duration has a closed form (Biagiotti and
Melchiorri, Trajectory Planning for Automatic Machines and Robots, sec. 3.4). The script prints both
durations and plots the joint motion (joint_line.png, or a window with --show).

    PYTHONPATH=build/host/python python3 examples/python/joint_line.py [--robot panda]
"""
import argparse
import math
import os

import numpy as np

import cograsp

HERE = os.path.dirname(os.path.abspath(__file__))

# URDF, base and tip link, the line's ends [rad] and the limits [rad/s, rad/s², rad/s³]: the Panda's
# from the Franka documentation (examples/robots/SOURCES.md).
ROBOTS = {
    "puma560": ("puma560.urdf", "base_link", "flange", [0.0, -0.3, 0.2, 0.0, 0.4, 0.0],
                [1.2, 0.4, -0.6, 1.5, -0.4, 1.1], [2.0] * 6, [8.0] * 6, [60.0] * 6),
    "panda": ("panda.urdf", "panda_link0", "panda_link8", [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785],
              [1.2, 0.2, -0.8, -1.5, 0.9, 2.4, -0.6], [2.175] * 4 + [2.61] * 3, [15, 7.5, 10, 12.5, 15, 20, 20],
              [7500, 3750, 5000, 6250, 7500, 10000, 10000]),
}


def double_s_duration(length, v, a, j):
    """Rest-to-rest time-optimal duration over `length` with velocity, acceleration and jerk limits."""
    if v * j >= a * a:  # the acceleration limit is reached on the way to v
        t_j, t_a = a / j, a / j + v / a
    else:
        t_j = math.sqrt(v / j)
        t_a = 2 * t_j
    if length >= v * t_a:  # v is reached: accelerate, cruise, decelerate
        return 2 * t_a + (length / v - t_a)
    if length >= 2 * a ** 3 / j ** 2:  # v not reached, a still is
        t_j = a / j
        t_a = (t_j + math.sqrt(t_j * t_j + 4 * length / a)) / 2
        return 2 * t_a
    return 4 * (length / (2 * j)) ** (1 / 3)  # neither: jerk alone shapes it


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--show", action="store_true", help="show the plot instead of writing joint_line.png")
    parser.add_argument("--out", default="joint_line.png", help="plot file (default: joint_line.png)")
    parser.add_argument("--robot", choices=sorted(ROBOTS), default="puma560", help="which robot (default: puma560)")
    args = parser.parse_args()

    urdf, base, tip, q0, q1, v_max, a_max, j_max = ROBOTS[args.robot]
    robot = cograsp.Robot.from_urdf(os.path.join(HERE, "..", "robots", urdf), base, tip)
    q0, q1 = np.array(q0), np.array(q1)
    v_max, a_max, j_max = np.array(v_max, float), np.array(a_max, float), np.array(j_max, float)

    plan = cograsp.plan_joint_path(robot, [q0, q1], v_max=v_max, a_max=a_max, j_max=j_max)

    dq = np.abs(q1 - q0)
    closed = double_s_duration(1.0, np.min(v_max / dq), np.min(a_max / dq), np.min(j_max / dq))
    print(f"cograsp  t_e = {plan.duration:.4f} s (DP3 {plan.dp3_duration:.4f} s, solved in {plan.solve_time:.3f} s)")
    print(f"double-S t_e = {closed:.4f} s  -> cograsp is {100 * (plan.duration / closed - 1):+.2f} %")
    print(f"without jerk limits (lower bound) {plan.lower_bound:.4f} s; verify: {plan.verify()['worst']:.4f} of a limit")

    import matplotlib
    if not args.show:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # Velocity, acceleration and jerk over each joint's own limit: ±1 is the limit for every joint.
    fig, axes = plt.subplots(4, 1, sharex=True, figsize=(8, 9))
    for ax, (y, label, limit) in zip(axes, ((plan.q, "q [rad]", None), (plan.qd, "q̇ / q̇_max", v_max),
                                             (plan.qdd, "q̈ / q̈_max", a_max), (plan.qddd, "q⃛ / q⃛_max", j_max))):
        ax.plot(plan.t, y if limit is None else y / limit)
        if limit is not None:
            ax.axhline(1, color="k", linestyle=":", linewidth=0.8)
            ax.axhline(-1, color="k", linestyle=":", linewidth=0.8)
        ax.set_ylabel(label)
        ax.grid(True)
    axes[0].legend(robot.joint_names, ncol=4, fontsize="x-small")
    axes[0].set_title(f"{args.robot} joint line: t_e {plan.duration:.4f} s, double-S {closed:.4f} s")
    axes[-1].set_xlabel("t [s]")
    fig.tight_layout()
    if args.show:
        plt.show()
    else:
        fig.savefig(args.out, dpi=110)
        print(f"-> {args.out}")


if __name__ == "__main__":
    main()
