#!/usr/bin/python3
"""Plots of a robustness campaign (cograsp sweep): the held and in-band fractions against the
geometric error's magnitude and against the contact's friction coefficient (bins of equal count,
with 95 % Wilson intervals), and the envelope of every run's normal forces over time against the
band.
Usage: plot_sweep.py OUT_DIR   (reads runs.csv, envelope.csv and summary.json, writes sweep.png)"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

Z = 1.959963984540054


def wilson(k, n):
    if n == 0:
        return 0.0, 1.0
    p = k / n
    d = 1 + Z * Z / n
    c = (p + Z * Z / (2 * n)) / d
    h = Z / d * math.sqrt(p * (1 - p) / n + Z * Z / (4 * n * n))
    return max(0.0, c - h), min(1.0, c + h)


def fractions_against(ax, x, held, in_band, label):
    order = np.argsort(x)
    bins = np.array_split(order, max(1, min(8, len(x) // 10)))
    for ok, name, colour in ((held, "held", "tab:green"), (in_band, "in band", "tab:blue")):
        centre, frac, lo, hi = [], [], [], []
        for b in bins:
            if len(b) == 0:
                continue
            k, n = int(ok[b].sum()), len(b)
            w = wilson(k, n)
            centre.append(x[b].mean()), frac.append(k / n)
            lo.append(max(0.0, k / n - w[0])), hi.append(max(0.0, w[1] - k / n))  # rounding: never below 0
        ax.errorbar(centre, frac, yerr=[lo, hi], marker="o", capsize=3, color=colour, label=name)
    ax.set_xlabel(label)
    ax.set_ylabel("fraction of runs")
    ax.set_ylim(-0.05, 1.05)
    ax.grid(True, alpha=0.3)
    ax.legend()


def main(d):
    summary = json.load(open(os.path.join(d, "summary.json")))
    with open(os.path.join(d, "runs.csv")) as f:
        rows = list(csv.DictReader(f))
    held = np.array([r["held"] == "1" for r in rows])
    in_band = np.array([r["in_band"] == "1" for r in rows])
    geo = np.array([float(r["geometric_error_m"]) * 1e3 for r in rows])
    mu = np.array([float(r["friction_coefficient"]) for r in rows])
    with open(os.path.join(d, "envelope.csv")) as f:
        env = list(csv.DictReader(f))
    t = np.array([float(e["t"]) for e in env])

    def col(name):
        return np.array([float(e[name]) if e[name] else np.nan for e in env])

    fig, axes = plt.subplots(1, 3, figsize=(16, 4.8))
    fractions_against(axes[0], geo, held, in_band, "geometric error [mm]")
    fractions_against(axes[1], mu, held, in_band, "friction coefficient μ")
    ax = axes[2]
    for r, colour in ((1, "tab:red"), (2, "tab:purple")):
        ax.fill_between(t, col(f"r{r}_fN_min"), col(f"r{r}_fN_max"), color=colour, alpha=0.3,
                        label=f"robot {r}: all runs")
    lo, hi = summary["campaign"]["fN_band_N"]
    ax.axhline(lo, color="k", ls="--", lw=0.8)
    ax.axhline(hi, color="k", ls="--", lw=0.8, label="band")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("normal force f_N [N]")
    ax.grid(True, alpha=0.3)
    ax.legend()
    h = summary["held"]
    fig.suptitle(f"{summary['campaign']['scenario']}: {summary['runs']} runs, held {100 * h['fraction']:.1f} % "
                 f"(95 % {100 * h['wilson95'][0]:.1f} … {100 * h['wilson95'][1]:.1f} %)")
    fig.tight_layout()
    out = os.path.join(d, "sweep.png")
    fig.savefig(out + ".tmp.png", dpi=110)
    os.replace(out + ".tmp.png", out)


if __name__ == "__main__":
    main(sys.argv[1])
