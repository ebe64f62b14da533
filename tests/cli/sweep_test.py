#!/usr/bin/python3
"""cograsp sweep as a user runs it on one machine and on a cluster: a campaign in two shards merged
gives the single run's files byte for byte; `sil --sweep-run S:i` reproduces run i of the campaign;
merging shards of another campaign, a shard outside 1..M and a bad sweep block exit 2 naming it.
Usage: sweep_test.py COGRASP SCENARIO PLAN_DIR WORK_DIR"""
import csv
import json
import os
import shutil
import subprocess
import sys

cograsp, scenario, plan, work = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)


def run(*args, expect=0, output=None):
    p = subprocess.run([cograsp, *args], capture_output=True, text=True)
    text = p.stdout + p.stderr
    assert p.returncode == expect, f"{' '.join(args)}: exit {p.returncode}, expected {expect}\n{text}"
    assert output is None or output in text, f"{' '.join(args)}: no '{output}' in\n{text}"
    return p.stdout


def sweep(out, *extra):
    return run("sweep", scenario, "--plan", plan, "--runs", "4", "--seed", "5", "--out", os.path.join(work, out),
               "--no-plots", *extra)


def read(out, name):
    with open(os.path.join(work, out, name), "rb") as f:
        return f.read()


sweep("all", "--jobs", "2")
sweep("shard1", "--shard", "1/2", "--jobs", "1")
sweep("shard2", "--shard", "2/2", "--jobs", "1")
run("sweep", "merge", os.path.join(work, "shard1"), os.path.join(work, "shard2"), "--out", os.path.join(work, "merged"),
    "--no-plots")
for name in ("runs.csv", "summary.json", "envelope.csv", "campaign.json"):
    assert read("all", name) == read("merged", name), f"merged {name} differs from the single run's"
assert read("all", "runs.csv") != read("shard1", "runs.csv")  # a shard alone is not the campaign

# Run 3 alone, as `cograsp sil`, gives the campaign's row.
p = subprocess.run([cograsp, "sil", scenario, "--plan", plan, "--out", os.path.join(work, "run3"), "--sweep-run", "5:3",
                    "--json", "--no-plots"], capture_output=True, text=True)
summary = json.loads(p.stdout)
row = [r for r in csv.DictReader(open(os.path.join(work, "all", "runs.csv"))) if r["run"] == "3"][0]
assert p.returncode == (0 if row["held"] == "1" else 1), p.stderr
assert summary["contacts"][0]["fN_min"] == float(row["r1_fN_min"]), (summary["contacts"][0], row)
assert summary["contacts"][1]["fN_max"] == float(row["r2_fN_max"])
assert summary["slip_max_m"] == float(row["slip_max_m"])
assert summary["error_seed"] == int(row["error_seed"]) and summary["sweep_run"] == "5:3"

# Refusals, each beside the accepted case above.
run("sweep", scenario, "--plan", plan, "--runs", "2", "--seed", "6", "--shard", "1/2", "--out",
    os.path.join(work, "other"), "--no-plots")
run("sweep", "merge", os.path.join(work, "shard1"), os.path.join(work, "other"), "--out", os.path.join(work, "bad"),
    expect=2, output="is another campaign")
run("sweep", "merge", os.path.join(work, "shard1"), "--out", os.path.join(work, "bad"), expect=2,
    output="run 1 is in no shard")
run("sweep", scenario, "--plan", plan, "--runs", "4", "--shard", "3/2", "--out", os.path.join(work, "bad"), expect=2,
    output="--shard: '3/2': expected K/M with 1 <= K <= M")
run("sil", scenario, "--plan", plan, "--out", os.path.join(work, "bad"), "--sweep-run", "5", expect=2,
    output="--sweep-run: '5': expected SEED:RUN")
bad = os.path.join(work, "bad_sweep.yaml")
with open(scenario) as f:
    text = f.read().replace("robots/", os.path.join(os.path.dirname(os.path.abspath(scenario)), "robots") + "/")
with open(bad, "w") as f:
    f.write(text + "\nsweep:\n  friction_coefficient: {lognormal: [0, 1]}\n")
run("sweep", bad, "--plan", plan, "--runs", "4", "--out", os.path.join(work, "bad"), expect=2,
    output="sweep.friction_coefficient.lognormal: unknown key (expected one of: uniform, normal)")
print("sweep: shards merge byte-identically, run 3 reproduces, bad input exits 2")
