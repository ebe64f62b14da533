"""cograsp.Robot: the shared model from Python against `cograsp model` and against physics."""
import json

import numpy as np
import pytest

import cograsp
from conftest import example, run_cli

STATES = [
    ([0.1, -0.4, 0.7, 0.2, -0.3, 0.5], [0.3, -0.2, 0.5, -1.0, 0.7, 0.1], [1.0, 2.0, -3.0, 0.5, -0.5, 4.0]),
    ([0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0]),
]


@pytest.mark.parametrize("name,tip", [("racer3", "flange"), ("puma560", "flange")])
@pytest.mark.parametrize("with_drives", [False, True])
@pytest.mark.parametrize("q,qd,qdd", STATES)
def test_every_quantity_equals_cograsp_model(name, tip, with_drives, q, qd, qdd):
    urdf, drives = example("robots", name + ".urdf"), example("robots", name + ".drives.yaml")
    robot = cograsp.Robot.from_urdf(urdf, "base_link", tip, drives=drives if with_drives else None)
    args = ["model", urdf, "--base", "base_link", "--tip", tip, "--q", ",".join(map(repr, q)),
            "--qd", ",".join(map(repr, qd)), "--qdd", ",".join(map(repr, qdd))]
    if with_drives:
        args += ["--drives", drives]
    cli = json.loads(run_cli(*args)[1])
    # The same code in the same build: equal to the last bit, not merely close.
    assert np.array_equal(robot.rnea(q, qd, qdd), cli["tau"])
    assert np.array_equal(robot.fk(q), cli["fk"])
    assert np.array_equal(robot.jacobian(q), cli["jacobian"])
    assert np.array_equal(robot.mass_matrix(q), cli["mass_matrix"])
    assert np.array_equal(robot.gravity(q), cli["gravity"])


def test_inverse_dynamics_is_mass_matrix_times_acceleration_plus_bias():
    robot = cograsp.Robot.from_urdf(example("robots", "puma560.urdf"), "base_link", "flange")
    q, qd, qdd = (np.array(v, dtype=float) for v in STATES[0])
    bias = robot.rnea(q, qd, np.zeros(6))
    np.testing.assert_allclose(robot.rnea(q, qd, qdd), robot.mass_matrix(q) @ qdd + bias, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(robot.rnea(q), robot.gravity(q), rtol=0, atol=0)
    # Without gravity a robot at rest needs no torque; gravity reversed, the torques are reversed.
    assert np.allclose(robot.rnea(q, gravity_m_s2=[0, 0, 0]), 0, atol=1e-15)
    np.testing.assert_allclose(robot.gravity(q, gravity_m_s2=[0, 0, 9.81]), -robot.gravity(q), atol=1e-12)


def test_jacobian_is_the_derivative_of_forward_kinematics():
    robot = cograsp.Robot.from_urdf(example("robots", "racer3.urdf"), "base_link", "flange")
    q = np.array(STATES[0][0])
    J, h = robot.jacobian(q), 1e-6
    for j in range(6):
        dq = np.zeros(6)
        dq[j] = h
        diff = (robot.fk(q + dq)[:3, 3] - robot.fk(q - dq)[:3, 3]) / (2 * h)
        np.testing.assert_allclose(J[:3, j], diff, atol=1e-8)


def test_bad_arguments_name_themselves():
    robot = cograsp.Robot.from_urdf(example("robots", "racer3.urdf"), "base_link", "flange")
    with pytest.raises(ValueError, match=r"q \[rad\]: expected 6 values, got 5"):
        robot.fk([0, 0, 0, 0, 0])
    with pytest.raises(ValueError, match=r"qd \[rad/s\]: expected 6 values"):
        robot.rnea([0] * 6, qd=[1, 2])
    with pytest.raises(ValueError, match=r"racer3.urdf.*no_such_link"):
        cograsp.Robot.from_urdf(example("robots", "racer3.urdf"), "base_link", "no_such_link")
    with pytest.raises(ValueError, match=r"no_such.drives.yaml"):
        cograsp.Robot.from_urdf(example("robots", "racer3.urdf"), "base_link", "flange", drives="no_such.drives.yaml")
    assert robot.joints == 6 and robot.joint_names[0] == "joint_1" and robot.drives is None
