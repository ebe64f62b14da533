"""examples/python/ run as a user runs them: the joint line within 2 % of the closed-form double-S,
the paper's task end to end with its files and plots."""
import os
import re
import subprocess
import sys

import pytest

from conftest import ROOT

EXAMPLES = os.path.join(ROOT, "examples", "python")


def run(script, *args, cwd):
    done = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *args], cwd=cwd, capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout


@pytest.mark.parametrize("robot", ["puma560", "panda"])
def test_joint_line_is_within_two_percent_of_the_double_s(tmp_path, robot):
    out = run("joint_line.py", "--robot", robot, cwd=tmp_path)
    cograsp_t = float(re.search(r"cograsp  t_e = ([0-9.]+) s", out).group(1))
    closed_t = float(re.search(r"double-S t_e = ([0-9.]+) s", out).group(1))
    assert closed_t * (1 - 1e-3) <= cograsp_t <= closed_t * 1.02  # never faster than the optimum
    assert os.path.getsize(tmp_path / "joint_line.png") > 10000


def test_the_paper_task_end_to_end(tmp_path):
    out = run("paper.py", "--out", "paper", cwd=tmp_path)
    assert "verify: PASS" in out and "SIL: held True" in out
    for f in ("plan/plan.json", "plan/trajectory.csv", "plan/plan.png", "plan/table.bin", "sil/sil.csv",
              "sil/summary.json", "sil/sil.png", "normal_force.png"):
        assert os.path.exists(tmp_path / "paper" / f), f
