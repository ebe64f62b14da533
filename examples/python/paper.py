#!/usr/bin/env python3
"""The paper's task end to end from Python: the moderate scenario planned, written as `cograsp plan`
writes it, compiled into the controller's table, and run on the fixed-point firmware controller
against the simulated robots and box; the planned and simulated normal forces plotted.

    PYTHONPATH=build/host/python python3 examples/python/paper.py [--out DIR] [--fast]
"""
import argparse
import csv
import os

import cograsp

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="paper_python", help="output directory (default: paper_python)")
    parser.add_argument("--fast", action="store_true", help="the paper's high jerk limits (paper_fast.yaml)")
    args = parser.parse_args()
    scenario_file = os.path.join(HERE, "..", "paper_fast.yaml" if args.fast else "paper_moderate.yaml")

    scenario = cograsp.load_scenario(scenario_file)
    plan = cograsp.plan(scenario, progress=True)
    print(f"{scenario.name}: t_e = {plan.duration:.4f} s (DP3 {plan.dp3_duration:.4f} s), "
          f"lower bound {plan.lower_bound:.4f} s, solved in {plan.solve_time:.3f} s")
    plan_dir = os.path.join(args.out, "plan")
    plan.write(plan_dir)
    print(f"verify: {'PASS' if plan.verify()['passed'] else 'FAIL'}")
    table = cograsp.compile_table(plan_dir)
    print(f"table: {table['bytes']} bytes, {table['knots']} knots at most {table['largest_knot_gap']} samples apart")
    summary = cograsp.sil(scenario, plan_dir, out=os.path.join(args.out, "sil"))
    print(f"SIL: held {summary['held']}, slip {1e3 * summary['slip_max_m']:.3f} mm, "
          f"normal force out of {summary['fN_band_N']} N for {summary['fN_out_of_bounds_s']:.3f} s")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with open(os.path.join(args.out, "sil", "sil.csv")) as f:
        rows = list(csv.DictReader(f))
    # The run presses and settles before the table starts (mode 4, follow): plotted on the plan's time.
    t0 = next(float(x["t"]) for x in rows if x["mode"] == "4")
    fig, ax = plt.subplots(figsize=(8, 4))
    for r in range(2):
        ax.plot(plan.t, plan.f_N[:, r], label=f"planned f_N robot {r + 1}")
        ax.plot([float(x["t"]) - t0 for x in rows], [float(x[f"r{r + 1}_fN"]) for x in rows], "--",
                label=f"simulated f_N robot {r + 1}")
    ax.axhspan(*summary["fN_band_N"], color="0.9", zorder=0)
    ax.set_xlabel("t [s] from the start of the motion")
    ax.set_ylabel("normal force [N]")
    ax.grid(True)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "normal_force.png"), dpi=110)
    print(f"-> {args.out}/plan, {args.out}/sil, {args.out}/normal_force.png")


if __name__ == "__main__":
    main()
