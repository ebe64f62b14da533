"""Shared fixtures of the Python module's tests: the source tree, the CLI, and a runner for it."""
import json
import os
import subprocess

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("COGRASP_CLI", os.path.join(ROOT, "build", "host", "cograsp"))


def example(*parts):
    return os.path.join(ROOT, "examples", *parts)


def run_cli(*args, check=True):
    """Runs the cograsp program; returns (exit code, stdout, stderr)."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"cograsp {' '.join(map(str, args))}: exit {done.returncode}\n{done.stderr}")
    return done.returncode, done.stdout, done.stderr


def read(path, mode="rb"):
    with open(path, mode) as f:
        return f.read()


def plan_json(directory):
    return json.loads(read(os.path.join(directory, "plan.json"), "r"))


@pytest.fixture(scope="session")
def cli_paper_moderate(tmp_path_factory):
    """The CLI's plan of the paper's moderate task, made once."""
    out = tmp_path_factory.mktemp("cli_moderate")
    run_cli("plan", example("paper_moderate.yaml"), "--out", out, "--no-plots")
    return out
