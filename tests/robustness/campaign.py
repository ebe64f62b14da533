#!/usr/bin/env python3
"""The bad-input campaign (issue 22): mutations of every input kind cograsp reads, each run against
the program (the sanitizer build in the suite), each held to the contract of README.md:

- the exit code is one the command documents (0 done, 1 a check failed, 2 bad input, 3 infeasible);
  70 (internal error), a signal, an abort or any other code is a defect;
- no sanitizer report; the run ends within its time limit;
- a refusal (exit 2) names the mutated file or option;
- nothing is left half-written (no *.tmp; a refused run writes no output);
- no written output holds a non-finite number.

Cases are drawn from a fixed seed, so a campaign is the same on every run; each failure is printed
with the command that reproduces it. Exit 0 when every case keeps the contract, 1 otherwise.

usage: campaign.py --cograsp BIN --source DIR --work DIR [--seed N] [--jobs J] [--report FILE]
"""

import argparse
import concurrent.futures
import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import mutations as mut

ALLOWED = {
    "check": {0, 1, 2},
    "model": {0, 2},
    "plan": {0, 2, 3},
    "verify": {0, 1, 2},
    "table": {0, 1, 2},
    "sil": {0, 1, 2},
    "sweep": {0, 2},
    "replay": {0, 1, 2},
    "bus-budget": {0, 1, 2},
    "can-sim": {2},
}
SANITIZER = re.compile(r"AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|runtime error:")
SMALL_GRID = ["--N_s", "12", "--N_z", "40", "--N_ch", "2", "--no-plots"]
CASE_TIME_LIMIT_S = 60


class Case:
    def __init__(self, kind, label, args, names, setup, outputs=(), fresh_outputs=()):
        self.kind = kind  # input kind, for the report
        self.label = label  # what was mutated, how
        self.args = args  # the command line after the program, with {case} for the case directory
        self.names = names  # any of these must appear in a refusal's message
        self.setup = setup  # fn(case_dir): writes the mutated inputs
        self.outputs = outputs  # files (relative to the case dir) whose numbers must be finite
        self.fresh_outputs = fresh_outputs  # files that must not exist after a refusal


def run_case(program, work, index, case):
    d = work / f"case{index:04d}"
    if d.exists():
        shutil.rmtree(d)
    d.mkdir(parents=True)
    case.setup(d)
    args = [a.replace("{case}", str(d)) for a in case.args]
    env = dict(os.environ)
    env["ASAN_OPTIONS"] = "exitcode=86:detect_leaks=1:abort_on_error=0"
    env["UBSAN_OPTIONS"] = "halt_on_error=1:exitcode=87:print_stacktrace=1"
    t0 = time.monotonic()
    try:
        p = subprocess.run([program] + args, cwd=d, env=env, capture_output=True, timeout=CASE_TIME_LIMIT_S)
        rc, out = p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired as e:
        rc, out = "timeout", (e.stdout or b"") + (e.stderr or b"")
    seconds = time.monotonic() - t0
    text = out.decode("utf-8", "replace")
    problems = judge(case, d, rc, text)
    return {"index": index, "kind": case.kind, "label": case.label, "rc": rc, "seconds": round(seconds, 2),
            "problems": problems, "command": " ".join([str(program)] + [shell_quote(a) for a in args]),
            "output": text[-1500:]}


def judge(case, d, rc, text):
    problems = []
    command = case.args[0]
    if rc == "timeout":
        return [f"no answer within {CASE_TIME_LIMIT_S} s"]
    if SANITIZER.search(text):
        problems.append("sanitizer report")
    if rc not in ALLOWED[command]:
        problems.append(f"exit {rc}, not one of {sorted(ALLOWED[command])}")
    if rc == 2 and not any(n in text for n in case.names):
        problems.append("the refusal names none of " + ", ".join(repr(n) for n in case.names))
    for p in d.rglob("*.tmp"):
        problems.append(f"left a temporary file {p.relative_to(d)}")
    if rc not in (0, 1):
        for f in case.fresh_outputs:
            if (d / f).exists():
                problems.append(f"refused, but wrote {f}")
    if rc in (0, 1):
        for f in case.outputs:
            p = d / f
            if p.is_file() and non_finite(p.read_text(errors="replace"), p.suffix):
                problems.append(f"a non-finite number in {f}: {non_finite(p.read_text(errors='replace'), p.suffix)}")
        if command == "model" and rc == 0 and non_finite(text[text.find("{"):text.rfind("}") + 1], ".json"):
            problems.append("a non-finite number in the printed model")
    return problems


def non_finite(text, suffix):
    """The first number in a CSV or JSON text that is not finite (names are not numbers), or None."""
    if suffix == ".csv":
        for n, line in enumerate(text.splitlines()[1:], 2):
            for cell in line.split(","):
                try:
                    if not math.isfinite(float(cell)):
                        return f"line {n}: {cell}"
                except ValueError:
                    pass
        return None
    found = []
    try:
        json.loads(text, parse_constant=lambda c: found.append(c))
    except ValueError:
        return None
    return found[0] if found else None


def shell_quote(a):
    return a if re.fullmatch(r"[\w@%+=:,./-]+", a) else "'" + a.replace("'", "'\\''") + "'"


# --- the base inputs -------------------------------------------------------------------------------


class Base:
    """Shipped inputs copied into the work directory, and the plans, tables and recording made from
    them once (small grids, so that the sanitizer build plans in seconds)."""

    def __init__(self, program, source, work):
        self.program, self.source, self.work = program, source, work
        self.examples = work / "base" / "examples"
        if self.examples.exists():
            shutil.rmtree(work / "base")
        shutil.copytree(source / "examples", self.examples)
        self.grasp_plan = work / "base" / "plan_grasp"
        self.joint_plan = work / "base" / "plan_joint"
        self.sil_out = work / "base" / "sil"
        self.make("plan", self.examples / "paper_moderate.yaml", "--out", self.grasp_plan, *SMALL_GRID)
        self.make("plan", self.examples / "joint_line.yaml", "--out", self.joint_plan, *SMALL_GRID)
        self.make("table", "compile", self.grasp_plan)
        self.make("table", "compile", self.joint_plan)
        self.make("sil", self.examples / "paper_moderate.yaml", "--plan", self.grasp_plan, "--out", self.sil_out,
                  "--no-plots", "--record", "--hold", "0")

    def make(self, *args):
        p = subprocess.run([str(self.program)] + [str(a) for a in args], capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"campaign: setting up the base inputs failed: cograsp {' '.join(map(str, args))}\n{p.stderr}")

    def copy_examples(self, d):
        shutil.copytree(self.examples, d / "examples")

    def copy_plan(self, d, which, with_table=True):
        src = self.grasp_plan if which == "grasp" else self.joint_plan
        shutil.copytree(src, d / "plan")
        if not with_table:
            for f in ("table.bin", "table.cpp"):
                (d / "plan" / f).unlink(missing_ok=True)


# --- the cases -------------------------------------------------------------------------------------


def scenario_cases(base, rng, n_grasp, n_joint, n_plan):
    cases = []
    for name, count, command in (("paper_moderate.yaml", n_grasp, "check"), ("joint_line.yaml", n_joint, "check"),
                                 ("joint_line.yaml", n_plan, "plan")):
        text = (base.examples / name).read_bytes()
        for m in mut.text_mutations(text, rng, count, yaml=True):
            args = [command, "{case}/examples/" + name]
            fresh = ()
            if command == "plan":
                args += ["--out", "{case}/out"] + SMALL_GRID
                fresh = ("out/plan.json", "out/trajectory.csv")
            cases.append(Case("scenario", f"{name}: {m.label}", args, [name, "examples"],
                              file_setup(base, "examples/" + name, m), ("out/plan.json", "out/trajectory.csv"), fresh))
    return cases


def file_setup(base, relative, m, plan=None):
    def setup(d):
        if plan is None:
            base.copy_examples(d)
        else:
            base.copy_plan(d, plan[0], with_table=plan[1])
        m.apply(d / relative)
    return setup


def robot_file_cases(base, rng, n_urdf_model, n_urdf_check, n_drives):
    cases = []
    urdf = (base.examples / "robots" / "racer3.urdf").read_bytes()
    q = "0,0.1,0.2,0.3,0.4,0.5"
    for m in mut.text_mutations(urdf, rng, n_urdf_model, xml=True):
        cases.append(Case("URDF", f"racer3.urdf: {m.label}",
                          ["model", "{case}/examples/robots/racer3.urdf", "--base", "base_link", "--tip", "flange",
                           "--q", q, "--qd", q, "--qdd", q, "--drives", "{case}/examples/robots/racer3.drives.yaml"],
                          ["racer3.urdf"], file_setup(base, "examples/robots/racer3.urdf", m)))
    for m in mut.text_mutations(urdf, rng, n_urdf_check, xml=True):
        cases.append(Case("URDF", f"racer3.urdf (via joint_line.yaml): {m.label}",
                          ["check", "{case}/examples/joint_line.yaml"], ["racer3.urdf"],
                          file_setup(base, "examples/robots/racer3.urdf", m)))
    drives = (base.examples / "robots" / "racer3.drives.yaml").read_bytes()
    for i, m in enumerate(mut.text_mutations(drives, rng, n_drives, yaml=True)):
        if i % 2:
            args = ["check", "{case}/examples/joint_line.yaml"]
        else:
            args = ["model", "{case}/examples/robots/racer3.urdf", "--base", "base_link", "--tip", "flange", "--q", q,
                    "--drives", "{case}/examples/robots/racer3.drives.yaml"]
        cases.append(Case("drive file", f"racer3.drives.yaml: {m.label}", args, ["racer3.drives.yaml"],
                          file_setup(base, "examples/robots/racer3.drives.yaml", m)))
    return cases


def bus_cases(base, rng, n):
    cases = []
    for name in ("one_classic_bus.yaml", "fd_bus_per_device.yaml"):
        text = (base.examples / "bus" / name).read_bytes()
        for m in mut.text_mutations(text, rng, n // 2, yaml=True):
            cases.append(Case("bus config", f"{name}: {m.label}",
                              ["bus-budget", "{case}/examples/bus/" + name, "--json-file", "{case}/budget.json"], [name],
                              file_setup(base, "examples/bus/" + name, m), ("budget.json",), ("budget.json",)))
    return cases


def plan_cases(base, rng, n_json, n_csv):
    cases = []
    for which in ("grasp", "joint"):
        plan_dir = base.grasp_plan if which == "grasp" else base.joint_plan
        doc = json.loads((plan_dir / "plan.json").read_text())
        for i, m in enumerate(mut.json_mutations(doc, rng, n_json // 2)):
            args = ["verify", "{case}/plan"] if i % 2 == 0 else ["table", "compile", "{case}/plan"]
            cases.append(Case("plan.json", f"{which} plan.json: {m.label}", args, ["plan.json"],
                              file_setup(base, "plan/plan.json", m, (which, False)), ("plan/table.cpp",),
                              ("plan/table.bin", "plan/table.cpp")))
        csv = (plan_dir / "trajectory.csv").read_bytes()
        for i, m in enumerate(mut.csv_mutations(csv, rng, n_csv // 2)):
            args = ["verify", "{case}/plan"] if i % 2 == 0 else ["table", "compile", "{case}/plan"]
            cases.append(Case("trajectory.csv", f"{which} trajectory.csv: {m.label}", args, ["trajectory.csv"],
                              file_setup(base, "plan/trajectory.csv", m, (which, False)), ("plan/table.cpp",),
                              ("plan/table.bin", "plan/table.cpp")))
    return cases


def table_cases(base, rng, n, n_sil):
    cases = []
    table = (base.grasp_plan / "table.bin").read_bytes()
    for i, m in enumerate(mut.table_mutations(table, rng, n + n_sil)):
        if i < n_sil:
            args = ["sil", "{case}/examples/paper_moderate.yaml", "--plan", "{case}/plan", "--out", "{case}/sil",
                    "--no-plots", "--hold", "0"]
            fresh = ("sil/summary.json", "sil/sil.csv")
        elif i % 2:
            args, fresh = ["table", "verify", "{case}/plan/table.bin", "--plan", "{case}/plan"], ()
        else:
            args, fresh = ["table", "inspect", "{case}/plan/table.bin"], ()

        def setup(d, m=m):
            base.copy_examples(d)
            base.copy_plan(d, "grasp")
            os.utime(d / "plan" / "trajectory.csv", (1, 1))  # the table is not older than its plan
            m.apply(d / "plan" / "table.bin")
        cases.append(Case("table", f"table.bin: {m.label}", args, ["table.bin"], setup,
                          ("sil/summary.json", "sil/sil.csv"), fresh))
    return cases


def replay_cases(base, rng, n):
    cases = []
    recording = (base.sil_out / "replay.bin").read_bytes()
    for m in mut.binary_mutations(recording, rng, n, header_words=6):
        def setup(d, m=m):
            base.copy_plan(d, "grasp")
            shutil.copy(base.sil_out / "replay.bin", d / "replay.bin")
            m.apply(d / "replay.bin")
        cases.append(Case("replay recording", f"replay.bin: {m.label}",
                          ["replay", "{case}/replay.bin", "--table", "{case}/plan/table.bin", "--out", "{case}/lines.txt"],
                          ["replay.bin"], setup, (), ("lines.txt",)))
    return cases


def argument_cases(base):
    moderate = "{case}/examples/paper_moderate.yaml"
    joint = "{case}/examples/joint_line.yaml"
    urdf = "{case}/examples/robots/racer3.urdf"
    sil = ["sil", moderate, "--plan", "{case}/plan", "--out", "{case}/sil", "--no-plots", "--hold", "0"]
    plan = ["plan", joint, "--out", "{case}/out", "--no-plots"]
    six = lambda v: ",".join([v] * 6)  # noqa: E731
    table = [(plan + ["--N_s", v, "--N_z", "40", "--N_ch", "2"], "--N_s") for v in ("0", "1", "-3", "abc", "1e9", "2.5")]
    table += [(plan + ["--N_s", "12", "--N_z", v, "--N_ch", "2"], "--N_z") for v in ("1", "0", "-1", "1e12")]
    table += [(plan + ["--N_s", "12", "--N_z", "40", "--N_ch", v], "--N_ch") for v in ("0", "-1", "1000")]
    table += [(plan + SMALL_GRID[:-1] + ["--jerk-scale", v], "--jerk-scale")
              for v in ("0", "-1", "nan", "inf", "1e-300", "1e300")]
    table += [(plan + SMALL_GRID[:-1] + ["--threads", v], "--threads") for v in ("0", "100000")]
    table += [(["plan", joint, "--out", o, "--no-plots"] + SMALL_GRID[:-1], "--out")
              for o in ("{case}/examples/joint_line.yaml", "{case}/examples", "/proc/nonexistent/out", "")]
    table += [(sil + [opt, v], opt) for opt in ("--hold", "--geometric-error", "--friction", "--object-mass")
              for v in ("nan", "-1", "inf", "1e300")]
    table += [(sil + ["--drive-fault"] + v.split(), "--drive-fault") for v in ("1 1 nan", "3 1 0.1", "1 0 0.1", "1 1 -1")]
    table += [(["model", urdf, "--base", "base_link", "--tip", "flange", "--q", v], "--q")
              for v in (six("nan"), six("inf"), six("1e308"), "0,0,0", six("x"), six("0x1p3"), six("1.5abc"))]
    table += [(["model", urdf, "--base", "base_link", "--tip", "flange", "--q", six("0"), "--qd", six("-nan")], "--qd")]
    table += [(["replay", "{case}/replay.bin", "--table", "{case}/plan/table.bin", "--timing-cycles", v], "--timing-cycles")
              for v in ("-1", "4000000000000000000", "abc")]
    table += [(["table", "compile", "{case}/plan", "--acceleration-tol", v], "--acceleration-tol")
              for v in ("0", "-1", "nan", "1e300")]
    table += [(["verify", p], p.split("/")[-1] or p) for p in ("{case}/nothere", "{case}/examples", "/dev/null")]
    table += [(["table", "inspect", p], p.split("/")[-1]) for p in ("/dev/zero", "{case}/examples", "{case}/fifo")]
    table += [(["check", "{case}/fifo"], "fifo"), (["check", "{case}/examples"], "examples")]
    table += [(["bus-budget", "{case}/examples/bus/one_classic_bus.yaml", "--json-file", "{case}/examples"], "examples")]
    table += [(["can-sim", "--interface", "vcan0", "--drives", v], "--drives") for v in ("0", "128", "1,1", "", "x")]
    sweep = ["sweep", moderate, "--plan", "{case}/plan", "--out", "{case}/sweep", "--no-plots", "--hold", "0"]
    table += [(sweep + ["--runs", v], "--runs") for v in ("0", "-1", "abc", "2.5")]
    table += [(sweep + ["--runs", "2", "--shard", v], "--shard") for v in ("0/2", "3/2", "1/0", "x", "1/2/3")]
    table += [(sweep + ["--runs", "2", "--jobs", v], "--jobs") for v in ("0", "-2", "100000")]
    table += [(sweep + ["--runs", "2", "--seed", v], "--seed") for v in ("-1", "abc")]
    table += [(sweep + ["--runs", "2", "--geometric-error", v], "--geometric-error") for v in ("nan", "-1", "inf")]
    table += [(["sweep", "merge", "{case}/nothere", "--out", "{case}/sweep"], "nothere")]
    table += [(sil + ["--sweep-run", v], "--sweep-run") for v in ("x", "1:", ":2", "1:2:3", "-1:2")]
    cases = []
    for args, name in table:
        def setup(d):
            base.copy_examples(d)
            base.copy_plan(d, "grasp")
            shutil.copy(base.sil_out / "replay.bin", d / "replay.bin")
            os.mkfifo(d / "fifo")
        cases.append(Case("arguments", " ".join(args[:1] + [a.replace("{case}/", "") for a in args[-2:]]), args, [name],
                          setup, ("out/plan.json", "out/trajectory.csv", "sil/summary.json", "sil/sil.csv"),
                          ("out/plan.json", "sil/summary.json", "sweep/summary.json", "sweep/runs.csv")))
    return cases


def all_cases(base, seed):
    rng = random.Random(seed)
    return (scenario_cases(base, rng, 50, 40, 12) + robot_file_cases(base, rng, 30, 10, 20) + bus_cases(base, rng, 20) +
            plan_cases(base, rng, 30, 30) + table_cases(base, rng, 26, 6) + replay_cases(base, rng, 16) +
            argument_cases(base))


def report(results, seconds, out):
    by_kind = {}
    for r in results:
        k = by_kind.setdefault(r["kind"], {"cases": 0, "failed": 0, "exits": {}})
        k["cases"] += 1
        k["failed"] += bool(r["problems"])
        k["exits"][str(r["rc"])] = k["exits"].get(str(r["rc"]), 0) + 1
    failed = [r for r in results if r["problems"]]
    lines = [f"campaign: {len(results)} cases in {seconds:.0f} s, {len(failed)} broke the contract", "",
             f"{'input kind':<18} {'cases':>5} {'broke':>5}  exit codes"]
    for kind, k in by_kind.items():
        exits = ", ".join(f"{code}: {n}" for code, n in sorted(k["exits"].items()))
        lines.append(f"{kind:<18} {k['cases']:>5} {k['failed']:>5}  {exits}")
    for r in failed:
        lines += ["", f"FAILED case {r['index']} ({r['kind']}) {r['label']}: " + "; ".join(r["problems"]),
                  f"  {r['command']}", "  " + r["output"].strip().replace("\n", "\n  ")[-800:]]
    text = "\n".join(lines) + "\n"
    if out:
        tmp = out.with_name(out.name + ".tmp")
        tmp.write_text(json.dumps({"seconds": seconds, "by_kind": by_kind, "cases": results}, indent=1) + "\n")
        tmp.rename(out)
    return text, failed


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cograsp", type=Path, required=True)
    ap.add_argument("--source", type=Path, required=True)
    ap.add_argument("--work", type=Path, required=True)
    ap.add_argument("--seed", type=int, default=22)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--report", type=Path)
    ap.add_argument("--only", help="run only cases whose label contains this text")
    a = ap.parse_args()
    a.work.mkdir(parents=True, exist_ok=True)
    t0 = time.monotonic()
    base = Base(a.cograsp.resolve(), a.source.resolve(), a.work.resolve())
    cases = all_cases(base, a.seed)
    if a.only:
        cases = [c for c in cases if a.only in c.label]
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = [pool.submit(run_case, base.program, base.work, i, c) for i, c in enumerate(cases)]
        for n, f in enumerate(concurrent.futures.as_completed(futures), 1):
            results.append(f.result())
            if n % 25 == 0 or n == len(futures):
                print(f"campaign: {n}/{len(futures)} cases", file=sys.stderr, flush=True)
    results.sort(key=lambda r: r["index"])
    for r in results:
        if not r["problems"]:
            shutil.rmtree(base.work / f"case{r['index']:04d}", ignore_errors=True)
    text, failed = report(results, time.monotonic() - t0, a.report)
    print(text, end="")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
