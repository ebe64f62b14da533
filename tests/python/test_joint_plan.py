"""cograsp.plan_joint_path and cograsp.plan on joint-space paths: the CLI's plan to the last digit,
the arrays against the path, the errors the CLI gives."""
import os
import threading
import time

import numpy as np
import pytest

import cograsp
from conftest import example, plan_json, read, run_cli

URDF = example("robots", "puma560.urdf")
Q0 = [0.0, -0.3, 0.2, 0.0, 0.4, 0.0]
Q1 = [0.8, 0.1, -0.5, 1.2, -0.2, 0.9]
LIMITS = dict(v_max=[2.0, 1.5, 2.5, 4.0, 4.0, 5.0], a_max=[6.0, 5.0, 8.0, 20.0, 20.0, 25.0],
              j_max=[40.0, 30.0, 60.0, 200.0, 200.0, 300.0])
GRID = (52, 510, 5)  # small: these tests are about the door, not about DP3


@pytest.fixture(scope="module")
def robot():
    return cograsp.Robot.from_urdf(URDF, "base_link", "flange")


def scenario_text(q0, q1, limits, grid, tau=None):
    """The joint-space scenario file plan_joint_path stands for (numbers in Python's shortest repr)."""
    vec = lambda v: "[" + ", ".join(map(repr, v)) + "]"  # noqa: E731
    torque = f"\n    torque_N_m: {vec(tau)}" if tau else ""
    return f"""scenario: joint path
mode: joint_space
robot:
  name: puma560
  urdf: {URDF}
  base_link: base_link
  tip_link: flange
  limits:
    velocity_rad_s: {vec(limits['v_max'])}
    acceleration_rad_s2: {vec(limits['a_max'])}
    jerk_rad_s3: {vec(limits['j_max'])}{torque}
path:
  interpolation: linear
  waypoints_rad: [{vec(q0)}, {vec(q1)}]
planner: {{N_s: {grid[0]}, N_z: {grid[1]}, N_ch: {grid[2]}}}
"""


def test_plan_joint_path_equals_the_cli_to_the_last_digit(robot, tmp_path):
    tau = [50.0, 80.0, 40.0, 10.0, 10.0, 10.0]
    (tmp_path / "line.yaml").write_text(scenario_text(Q0, Q1, LIMITS, GRID, tau))
    run_cli("plan", tmp_path / "line.yaml", "--out", tmp_path / "cli", "--no-plots")
    plan = cograsp.plan_joint_path(robot, [Q0, Q1], **LIMITS, tau_max=tau, grid=GRID)
    plan.write(tmp_path / "py", plots=False)
    cli = plan_json(tmp_path / "cli")
    assert plan.duration == cli["duration_s"] and plan.dp3_duration == cli["dp3_duration_s"]
    assert plan.lower_bound == cli["lower_bound_s"]
    assert read(tmp_path / "py" / "trajectory.csv") == read(tmp_path / "cli" / "trajectory.csv")
    # The arrays are the CSV's numbers.
    csv = np.loadtxt(tmp_path / "cli" / "trajectory.csv", delimiter=",", skiprows=1)
    assert np.array_equal(plan.t, csv[:, 0]) and np.array_equal(plan.q, csv[:, 4:10])
    assert np.array_equal(plan.tau, csv[:, 28:34]) and np.array_equal(plan.power, csv[:, 34])
    assert plan.f_N is None and plan.joint_names[0] == "r1_q1"
    # A plan that differs in one limit is not the same plan: the comparison can fail.
    other = cograsp.plan_joint_path(robot, [Q0, Q1], **{**LIMITS, "j_max": [41.0] + LIMITS["j_max"][1:]},
                                    tau_max=tau, grid=GRID)
    assert other.duration != plan.duration


def test_a_scenario_file_planned_from_python_writes_the_cli_s_files(tmp_path):
    run_cli("plan", example("joint_line.yaml"), "--out", tmp_path / "cli", "--no-plots", "--N_s", 52, "--N_z", 510)
    plan = cograsp.plan(cograsp.load_scenario(example("joint_line.yaml")), grid=(52, 510, 10))
    content = plan.write(tmp_path / "py", plots=False)
    assert read(tmp_path / "py" / "trajectory.csv") == read(tmp_path / "cli" / "trajectory.csv")
    assert content["duration_s"] == plan_json(tmp_path / "cli")["duration_s"] == plan.duration
    assert content["scenario_file"] == os.path.abspath(example("joint_line.yaml"))
    assert not os.path.exists(tmp_path / "py" / "trajectory.json")
    run_cli("plan", example("joint_line.yaml"), "--out", tmp_path / "cli", "--no-plots", "--N_s", 52, "--N_z", 510,
            "--export", "joint_trajectory")
    plan.write(tmp_path / "py", plots=False, export_joint_trajectory=True)
    assert read(tmp_path / "py" / "trajectory.json") == read(tmp_path / "cli" / "trajectory.json")
    # The CLI's tools take the directory Python wrote.
    assert run_cli("verify", tmp_path / "py")[0] == 0


def test_the_samples_follow_the_straight_line_and_its_limits(robot):
    plan = cograsp.plan_joint_path(robot, [Q0, Q1], **LIMITS, grid=GRID)
    d = np.subtract(Q1, Q0)
    np.testing.assert_allclose(plan.q, Q0 + plan.s[:, None] * d, atol=1e-12)
    np.testing.assert_allclose(plan.qd, plan.sd[:, None] * d, atol=1e-12)
    np.testing.assert_allclose(plan.qdd, plan.sdd[:, None] * d, atol=1e-12)
    np.testing.assert_allclose(plan.qddd, plan.sddd[:, None] * d, atol=1e-9)
    # Within the limits up to what the planner's checkpoints leave between them (1 %, as verify takes it).
    for key, arr in (("v_max", plan.qd), ("a_max", plan.qdd), ("j_max", plan.qddd)):
        assert np.all(np.abs(arr) <= np.array(LIMITS[key]) * 1.01), key
    # Some limit is reached (time-optimal), and the plan is no faster than its own lower bound.
    assert np.max(np.abs(plan.qddd) / LIMITS["j_max"]) > 0.999
    assert plan.lower_bound <= plan.duration <= plan.dp3_duration
    assert plan.t[0] == 0 and plan.s[0] == 0 and plan.s[-1] == 1 and plan.sd[-1] == 0
    assert np.all(np.diff(plan.s) >= 0) and plan.t[-1] >= plan.duration
    active = {seg["active"].split(" of ")[0] for seg in plan.segments}
    assert active <= {"velocity", "acceleration", "jerk", "torque", "power"} and "jerk" in active


def test_sample_at_any_time(robot):
    plan = cograsp.plan_joint_path(robot, [Q0, Q1], **LIMITS, grid=GRID)
    # At the controller's samples it is the trajectory itself.
    x = plan.sample(plan.t[:-1])
    for key in ("t", "s", "sd", "sdd", "q", "qd", "qdd", "qddd", "tau", "power"):
        assert np.array_equal(x[key], getattr(plan, key)[:-1]), key
    # Between them it stays on the line, with s monotonic.
    t = np.linspace(0, plan.duration, 997)
    y = plan.sample(t)
    np.testing.assert_allclose(y["q"], Q0 + y["s"][:, None] * np.subtract(Q1, Q0), atol=1e-12)
    assert np.all(np.diff(y["s"]) >= -1e-15) and y["s"][-1] == 1
    one = plan.sample(0.5 * plan.duration)
    assert one["q"].shape == (6,) and np.ndim(one["s"]) == 0
    with pytest.raises(ValueError, match=r"outside the plan"):
        plan.sample(plan.duration * 1.01)
    with pytest.raises(ValueError, match=r"outside the plan"):
        plan.sample(-1e-3)


def test_verify_passes_a_plan_and_fails_a_tampered_one(robot, tmp_path):
    plan = cograsp.plan_joint_path(robot, [Q0, Q1], **LIMITS, grid=GRID)
    report = plan.verify()
    assert report["passed"] and 0.99 < report["worst"] <= 1.01
    plan.write(tmp_path, plots=False)
    assert cograsp.verify(tmp_path)["worst"] == report["worst"]
    # The same trajectory against halved jerk limits in plan.json: verify must fail it.
    text = read(tmp_path / "plan.json", "r")
    import json
    content = json.loads(text)
    for joint in content["limits"]["joints"]:
        joint["jerk_rad_s3"] /= 2
    (tmp_path / "plan.json").write_text(json.dumps(content))
    failed = cograsp.verify(tmp_path)
    assert not failed["passed"] and failed["worst"] > 1.9


def test_bad_limits_raise_value_error_naming_the_argument(robot):
    for key, index in (("v_max", 0), ("a_max", 3), ("j_max", 2)):
        bad = list(LIMITS[key])
        bad[index] = -1.0
        with pytest.raises(ValueError, match=rf"^plan_joint_path: {key}\[{index}\]: must be > 0"):
            cograsp.plan_joint_path(robot, [Q0, Q1], **{**LIMITS, key: bad}, grid=GRID)
    with pytest.raises(ValueError, match=r"j_max: expected a list of 6"):
        cograsp.plan_joint_path(robot, [Q0, Q1], **{**LIMITS, "j_max": [1.0, 2.0]}, grid=GRID)
    with pytest.raises(ValueError, match=r"^plan_joint_path: grid\[0\] \(N_s\): must be an integer from 4"):
        cograsp.plan_joint_path(robot, [Q0, Q1], **LIMITS, grid=(3, 100, 5))
    with pytest.raises(ValueError, match=r"waypoints\[1\]\[1\]: outside the range of joint_2"):
        cograsp.plan_joint_path(robot, [Q0, [0, 9.0, 0, 0, 0, 0]], **LIMITS, grid=GRID)
    with pytest.raises(ValueError, match=r"interpolation: expected linear or quintic_spline, got 'cubic'"):
        cograsp.plan_joint_path(robot, [Q0, Q1], **LIMITS, interpolation="cubic", grid=GRID)
    with pytest.raises(ValueError, match=r"a linear path joins exactly two waypoints"):
        cograsp.plan_joint_path(robot, [Q0, Q1, Q0], **LIMITS, grid=GRID)
    # One number for all joints is taken.
    assert cograsp.plan_joint_path(robot, [Q0, Q1], v_max=2.0, a_max=5.0, j_max=40.0, grid=GRID).duration > 0


def test_an_infeasible_plan_raises_plan_infeasible_naming_s_and_the_constraint(robot):
    # Joint 2 needs about 30 N m to hold the arm against gravity: 1 N m cannot even stand still.
    with pytest.raises(cograsp.PlanInfeasible, match=r"no feasible motion: at s = 0, .*torque"):
        cograsp.plan_joint_path(robot, [Q0, Q1], **LIMITS, tau_max=[50, 1, 50, 50, 50, 50], grid=GRID)
    assert issubclass(cograsp.PlanInfeasible, RuntimeError)
    assert cograsp.plan_joint_path(robot, [Q0, Q1], **LIMITS, tau_max=[50, 80, 50, 50, 50, 50], grid=GRID)


def test_quintic_spline_through_waypoints(robot):
    waypoints = [Q0, [0.4, -0.1, -0.1, 0.6, 0.1, 0.4], Q1]
    plan = cograsp.plan_joint_path(robot, waypoints, **LIMITS, interpolation="quintic_spline", grid=GRID)
    for w in waypoints:  # the path passes through every waypoint
        assert np.min(np.max(np.abs(plan.sample(np.linspace(0, plan.duration, 4001))["q"] - w), axis=1)) < 2e-3


def test_the_solve_releases_the_gil_and_progress_is_optional(robot, capfd):
    ticks = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    try:
        before = ticks[0]
        plan = cograsp.plan_joint_path(robot, [Q0, Q1], **LIMITS, grid=(102, 1020, 10))
        during = ticks[0] - before
    finally:
        stop.set()
        counter.join()
    # A solve that held the GIL would leave the counter still; released, it ticks about once a millisecond.
    assert plan.solve_time > 0.05 and during >= 0.1 * plan.solve_time / 0.001
    assert capfd.readouterr().err == ""
    cograsp.plan_joint_path(robot, [Q0, Q1], **LIMITS, grid=GRID, progress=True)
    err = capfd.readouterr().err
    assert "plan: DP3: stage" in err and "plan: refinement: iteration" in err


def test_ctrl_c_reaches_a_long_solve():
    import _thread
    scenario = cograsp.load_scenario(example("paper_moderate.yaml"))
    timer = threading.Timer(0.3, _thread.interrupt_main)
    started = time.monotonic()
    timer.start()
    # This grid takes tens of seconds to plan; the progress hook sees the interrupt within a stage.
    with pytest.raises(KeyboardInterrupt):
        cograsp.plan(scenario, grid=(402, 4020, 10))
    assert time.monotonic() - started < 10


def test_numpy_scalars_arrays_and_paths_are_taken(tmp_path):
    import pathlib
    robot = cograsp.Robot.from_urdf(pathlib.Path(URDF), "base_link", "flange")
    plan = cograsp.plan_joint_path(robot, np.array([Q0, Q1]), v_max=np.float64(2.0), a_max=np.int64(6),
                                   j_max=np.array(40.0), grid=GRID)
    same = cograsp.plan_joint_path(robot, [Q0, Q1], v_max=2.0, a_max=6, j_max=40.0, grid=GRID)
    assert plan.duration == same.duration
    assert plan.sample(np.int64(0))["q"].shape == (6,) and plan.sample([0.0])["q"].shape == (1, 6)
    plan.write(tmp_path / "p", plots=False)
    assert cograsp.verify(pathlib.Path(tmp_path / "p"))["passed"]


def test_a_seven_joint_arm_plans_with_seven_columns_and_a_six_value_limit_is_refused():
    """The Panda (7 joints): arrays samples x 7, the path's waypoints at both ends; a limit list of
    six values for it is refused naming the argument."""
    panda = cograsp.Robot.from_urdf(example("robots", "panda.urdf"), "panda_link0", "panda_link8")
    q0 = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
    q1 = [1.2, 0.2, -0.8, -1.5, 0.9, 2.4, -0.6]
    plan = cograsp.plan_joint_path(panda, [q0, q1], v_max=2.0, a_max=7.0, j_max=3000.0, grid=GRID)
    assert plan.q.shape == (plan.t.shape[0], 7)
    assert plan.tau.shape == plan.q.shape
    np.testing.assert_allclose(plan.q[0], q0, atol=1e-12)
    np.testing.assert_allclose(plan.q[-1], q1, atol=1e-12)
    assert np.max(np.abs(plan.qd)) <= 2.0 * (1 + 1e-4)  # limits hold at checkpoints: ppm between them
    with pytest.raises(ValueError, match="v_max"):
        cograsp.plan_joint_path(panda, [q0, q1], v_max=[2.0] * 6, a_max=7.0, j_max=3000.0, grid=GRID)
