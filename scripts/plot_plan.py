#!/usr/bin/python3
"""Plots of a plan directory, like the paper's Fig. 6: joint velocities and jerks normalised to
their limits, torques over their velocity-dependent limits, normal forces within their bounds.
Usage: plot_plan.py PLAN_DIR   (writes PLAN_DIR/plan.png and PLAN_DIR/speed.png)"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def torque_limit(joint, qd):
    s, t = joint["torque_speed_rad_s"], joint["torque_N_m"]
    if not s:
        return np.full_like(qd, np.inf)
    return np.interp(np.abs(qd), s, t, right=t[-1])


def main(d):
    plan = json.load(open(os.path.join(d, "plan.json")))
    with open(os.path.join(d, "trajectory.csv")) as f:
        rows = list(csv.DictReader(f))
    col = lambda k: np.array([float(r[k]) for r in rows])  # noqa: E731
    t = col("t")
    joints = plan["limits"]["joints"]
    robots = sorted({j["robot"] for j in joints}, key=[j["robot"] for j in joints].index)
    has_forces = "r1_fN" in rows[0]
    n_panels = 4 if has_forces else 3
    fig, ax = plt.subplots(n_panels, len(robots), figsize=(7 * len(robots), 2.6 * n_panels), sharex=True, squeeze=False)
    for r, name in enumerate(robots):
        mine = [j for j in joints if j["robot"] == name]
        for j, jl in enumerate(mine, start=1):
            qd = col(f"r{r+1}_qd{j}")
            ax[0][r].plot(t, qd / jl["velocity_rad_s"], label=f"q{j}")
            ax[1][r].plot(t, col(f"r{r+1}_qddd{j}") / jl["jerk_rad_s3"], label=f"q{j}")
            ax[2][r].plot(t, col(f"r{r+1}_tau{j}") / torque_limit(jl, qd), label=f"Q{j}")
        for a, title in zip(ax[:, r], ["velocity / limit", "jerk / limit", "torque / limit (velocity dependent)"]):
            a.axhline(1, color="r", lw=0.8)
            a.axhline(-1, color="r", lw=0.8)
            a.set_ylabel(title)
            a.grid(alpha=0.3)
        ax[0][r].set_title(f"robot '{name}'")
        ax[0][r].legend(ncol=6, fontsize=7, loc="upper right")
        if has_forces:
            lo, hi = plan["limits"]["normal_force_N"]
            ax[3][r].plot(t, col(f"r{r+1}_fN"), label="f_N")
            ax[3][r].plot(t, col(f"r{r+1}_fT"), label="|f_T|")
            ax[3][r].axhline(lo, color="r", lw=0.8)
            ax[3][r].axhline(hi, color="r", lw=0.8)
            ax[3][r].set_ylabel("contact force [N]")
            ax[3][r].legend(fontsize=7)
            ax[3][r].grid(alpha=0.3)
        ax[-1][r].set_xlabel("t [s]")
    fig.suptitle(f"{plan['scenario']}: t_e = {plan['duration_s']:.4f} s (DP3 {plan.get('dp3_duration_s', plan['duration_s']):.4f} s), bound {plan['lower_bound_s']:.4f} s")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "plan.png.tmp.png"), dpi=110)
    os.replace(os.path.join(d, "plan.png.tmp.png"), os.path.join(d, "plan.png"))

    fig, ax = plt.subplots(1, 2, figsize=(11, 3.2))
    ax[0].plot(col("s"), col("sdot") ** 2)
    ax[0].set_xlabel("s")
    ax[0].set_ylabel("z = ṡ²")
    ax[1].plot(t, col("power"))
    if plan["limits"]["power_W"]:
        for p in plan["limits"]["power_W"]:
            ax[1].axhline(p, color="r", lw=0.8)
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("power [W]")
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "speed.png.tmp.png"), dpi=110)
    os.replace(os.path.join(d, "speed.png.tmp.png"), os.path.join(d, "speed.png"))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
