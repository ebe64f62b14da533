#!/usr/bin/python3
"""Plots of a SIL run, like the paper's Figs. 5 and 7: the normal forces of both contacts (true and
as the F/T sensors measured them) against the planned band, the tangential forces, slip and the
object's distance from its planned path, with the controller's modes shaded.
Usage: plot_sil.py OUT_DIR   (reads sil.csv and summary.json, writes OUT_DIR/sil.png)"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

MODES = {3: ("press", "#fde9c9"), 4: ("follow", "#dbeaf7"), 5: ("hold", "#e3f1df")}


def shade(ax, t, mode):
    for m, (_, colour) in MODES.items():
        on = mode == m
        if on.any():
            ax.fill_between(t, 0, 1, where=on, color=colour, transform=ax.get_xaxis_transform(), lw=0)


def main(d):
    summary = json.load(open(os.path.join(d, "summary.json")))
    with open(os.path.join(d, "sil.csv")) as f:
        rows = list(csv.DictReader(f))
    col = lambda k: np.array([float(r[k]) for r in rows])  # noqa: E731
    t, mode = col("t"), col("mode")
    lo, hi = summary["fN_band_N"]
    fig, ax = plt.subplots(4, 1, figsize=(9, 11), sharex=True)
    for a in ax:
        shade(a, t, mode)
        a.grid(True, alpha=0.3)
    for i, c in ((1, "C0"), (2, "C1")):
        ax[0].plot(t, col(f"r{i}_fN"), c, lw=1.2, label=f"robot {i}: contact")
        ax[0].plot(t, col(f"r{i}_fN_measured"), c, lw=0.6, alpha=0.6, label=f"robot {i}: F/T sensor")
        ax[1].plot(t, col(f"r{i}_fT"), c, lw=1, label=f"robot {i}")
        ax[2].plot(t, 1e3 * col(f"r{i}_slip"), c, lw=1, label=f"robot {i}")
    for y in (lo, hi):
        ax[0].axhline(y, color="r", lw=1)
    ax[0].set_ylabel("normal force f_N [N]")
    ax[0].set_title(f"SIL {summary['scenario']}: geometric error {1e3 * summary['geometric_error_m']:.0f} mm, "
                    f"f_N outside {lo:.0f}…{hi:.0f} N for {summary['fN_out_of_bounds_s']:.3f} s, "
                    f"grasp {'held' if summary['grasp_held'] else 'NOT held'}", fontsize=10)
    ax[0].legend(fontsize=8, ncol=2)
    ax[1].set_ylabel("tangential force |f_T| [N]")
    ax[2].set_ylabel("slip [mm]")
    ax[3].plot(t, 1e3 * col("object_error"), "k", lw=1)
    ax[3].set_ylabel("object off its path [mm]")
    ax[3].set_xlabel("t [s]   (shaded: press, follow, hold)")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "sil.png"), dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
