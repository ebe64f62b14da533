#!/usr/bin/python3
"""The paper's grasp law against the regulated one (issue 20, the paper's Fig. 7): the normal force
of both contacts in SIL runs of the same robots, one panel per run, from the start of following,
with the planned force and the band; each titled with its law and its plan's normal-axis mass.
Usage: plot_grasp_laws.py DIR [DIR ...] OUT.png   (each DIR holds a sil run's sil.csv and
summary.json)"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def run(d):
    summary = json.load(open(os.path.join(d, "summary.json")))
    with open(os.path.join(d, "sil.csv")) as f:
        rows = list(csv.DictReader(f))
    col = lambda k: np.array([float(r[k]) for r in rows])  # noqa: E731
    return summary, col


def normal_axis(summary):
    """The plan's normal-axis mass factor and who chose it (plan.json's admittance), or ''."""
    try:
        a = json.load(open(os.path.join(summary["plan"], "plan.json")))["admittance"]
    except (OSError, KeyError, ValueError):
        return ""
    return f", k_M,1 {a['k_M'][0]:g} ({'admittance: auto' if a['chosen_by'] == 'planner' else 'scenario'})"


def main(dirs, out):
    fig, ax = plt.subplots(len(dirs), 1, figsize=(9, 3.5 * len(dirs)), sharex=True, sharey=True, squeeze=False)
    ax = ax[:, 0]
    for a, d in zip(ax, dirs):
        summary, col = run(d)
        t, mode = col("t"), col("mode")
        carried = mode >= 4
        t0 = t[carried][0] if carried.any() else 0.0
        lo, hi = summary["fN_band_N"]
        a.axhspan(lo, hi, color="#e3f1df", lw=0, label=f"band {lo:.0f}…{hi:.0f} N")
        for i, c in ((1, "C0"), (2, "C1")):
            a.plot(t[carried] - t0, col(f"r{i}_fN")[carried], c, lw=1.2, label=f"robot {i}: f_N")
            a.plot(t[carried] - t0, col(f"r{i}_fN_planned")[carried], c, lw=0.8, ls="--", label=f"robot {i}: planned")
        law = summary["grasp_control"]["law"]
        a.set_title(f"{law} law{normal_axis(summary)}: f_N {min(x['fN_min'] or 0 for x in summary['contacts']):.1f}…"
                    f"{max(x['fN_max'] or 0 for x in summary['contacts']):.1f} N, out of band "
                    f"{summary['fN_out_of_bounds_s']:.3f} s, slip {1e3 * summary['slip_max_m']:.2f} mm, "
                    f"held: {summary['grasp_held']}", fontsize=9)
        a.set_ylabel("normal force [N]")
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7, ncol=3, loc="upper right")
    summary, _ = run(dirs[0])
    fig.suptitle(f"{summary['scenario']}, robots {1e3 * summary['geometric_error_m']:.0f} mm off their model "
                 f"(error seed {summary['error_seed']}, {summary['plant']['model']} plant)")
    ax[-1].set_xlabel("time from the start of following [s]")
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1:-1], sys.argv[-1])
