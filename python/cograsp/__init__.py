"""cograsp: time-optimal jerk-limited path following (DP3) and cooperative grasping.

Plan a joint path of one robot::

    import cograsp
    robot = cograsp.Robot.from_urdf("examples/robots/racer3.urdf", "base_link", "flange")
    plan = cograsp.plan_joint_path(robot, [q0, q1], v_max=2.0, a_max=10.0, j_max=200.0)
    plan.duration, plan.t, plan.q, plan.qd, plan.qdd, plan.qddd, plan.tau

or a scenario file (docs/scenario.md) as ``cograsp plan`` does: ``cograsp.plan(cograsp.load_scenario(f))``.
Units are SI throughout (rad, m, s, N, N m, W).
"""

import os as _os
import subprocess as _subprocess
import sys as _sys

from ._cograsp import (  # noqa: F401
    CheckFailed,
    Plan,
    PlanInfeasible,
    Robot,
    Scenario,
    __version__,
    compile_table,
    load_scenario,
    plan,
    plan_joint_path,
    verify,
)
from ._cograsp import sil as _sil
from ._cograsp import sweep as _sweep

__all__ = [
    "CheckFailed", "Plan", "PlanInfeasible", "Robot", "Scenario", "compile_table", "load_scenario", "plan",
    "plan_joint_path", "sil", "sweep", "verify",
]

_PLOTS = _os.path.join(_os.path.dirname(__file__), "plots")


def _plot(script, directory):
    """Runs one of the CLI's plot scripts (matplotlib) on a directory; False when it fails."""
    done = _subprocess.run([_sys.executable, _os.path.join(_PLOTS, script), _os.fspath(directory)],
                           stdout=_subprocess.DEVNULL)
    return done.returncode == 0


def _write(self, dir, plots=True, export_joint_trajectory=False, time_scale=1.0):
    """Writes the plan directory as ``cograsp plan`` does: plan.json, trajectory.csv (the same bytes as the
    CLI's), plan.png and speed.png unless plots is False, and with export_joint_trajectory trajectory.json
    (one ROS trajectory_msgs/JointTrajectory per robot, as ``--export joint_trajectory``); a scenario from
    a dict goes beside them as scenario.yaml. time_scale (1 to 100) writes the same path that many times
    slower, as ``--time-scale``. Returns plan.json's content."""
    content = self._write_files(dir, export_joint_trajectory, time_scale)
    if plots and not _plot("plot_plan.py", dir):
        print("cograsp: warning: plots not written (python3-matplotlib?)", file=_sys.stderr)
    return content


Plan.write = _write


def sil(scenario, plan_dir, out=None, plots=True, **options):
    """``cograsp sil``: the plan's table on the firmware controller against the simulated robots, box and
    contacts. Returns summary.json's content as a dict (with ``held``); with ``out`` also writes sil.csv,
    summary.json and (plots) sil.png there. Options: hold_s, geometric_error_m, error_seed, friction,
    object_mass_kg, record, time_limit_s, progress, grasp_control ("paper" or "regulated") and plant
    ("ideal" or "realistic"), instead of the scenario's, and integration_tolerance (relative, default
    1e-6; the absolute tolerances scale with it)."""
    summary = _sil(scenario, plan_dir, out=out, **options)
    if out is not None and plots and not _plot("plot_sil.py", out):
        print("cograsp: warning: sil.png not written (python3-matplotlib?)", file=_sys.stderr)
    return summary


def sweep(scenario, plan_dir, runs, out=None, plots=True, **options):
    """``cograsp sweep``: ``runs`` SIL runs of the plan, run i's uncertainties drawn from the scenario's
    sweep block by (seed, i). Returns summary.json's content as a dict (held and in-band fractions with
    95 % Wilson intervals, worst runs, correlations); with ``out`` also writes runs.csv, envelope.csv,
    campaign.json, timing.csv, summary.json and (plots) sweep.png there. Options: seed, jobs, shard
    (K, M), hold_s, geometric_error_m, progress. Ctrl-C stops it after the runs under way."""
    summary = _sweep(scenario, plan_dir, runs, out=out, **options)
    if out is not None and plots and not _plot("plot_sweep.py", out):
        print("cograsp: warning: sweep.png not written (python3-matplotlib?)", file=_sys.stderr)
    return summary
