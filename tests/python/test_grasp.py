"""The two-robot grasp from Python: the paper's task planned as the CLI plans it, a scenario given as
a dict, and the table and SIL tools on what Python wrote."""
import os

import numpy as np
import pytest
import yaml

import cograsp
from conftest import example, plan_json, read, run_cli

PAPER = example("paper_moderate.yaml")


@pytest.fixture(scope="module")
def paper_plan():
    return cograsp.plan(cograsp.load_scenario(PAPER))


def paper_dict():
    with open(PAPER) as f:
        return yaml.safe_load(f)


def test_the_paper_task_equals_the_cli_s_plan(paper_plan, cli_paper_moderate, tmp_path):
    cli = plan_json(cli_paper_moderate)
    assert paper_plan.duration == cli["duration_s"] and paper_plan.lower_bound == cli["lower_bound_s"]
    paper_plan.write(tmp_path, plots=False)
    assert read(tmp_path / "trajectory.csv") == read(cli_paper_moderate / "trajectory.csv")
    # Written twice, the same bytes: writing starts the inverse kinematics over.
    paper_plan.write(tmp_path / "again", plots=False)
    assert read(tmp_path / "again" / "trajectory.csv") == read(tmp_path / "trajectory.csv")
    assert paper_plan.robots == 2 and paper_plan.q.shape == (len(paper_plan.t), 12)
    f_N = paper_plan.f_N
    assert f_N.shape == (len(paper_plan.t), 2) and np.all(f_N >= 80 - 1e-6) and np.all(f_N <= 120 + 1e-6)
    assert np.all(paper_plan.f_T <= 0.7 * f_N + 1e-6)  # the friction cone the scenario's μ keeps (28)


def test_a_slowed_plan_and_a_table_with_a_knot_at_every_sample_are_the_cli_s(paper_plan, cli_paper_moderate,
                                                                               tmp_path):
    info = paper_plan.write(tmp_path / "slow", plots=False, time_scale=3)
    assert info["time_scale"] == 3 and info["duration_s"] == pytest.approx(3 * paper_plan.duration, rel=1e-3)
    run_cli("plan", PAPER, "--out", tmp_path / "cli", "--no-plots", "--time-scale", 3)
    assert read(tmp_path / "slow" / "trajectory.csv") == read(tmp_path / "cli" / "trajectory.csv")
    for bad in (0.5, float("nan"), 101):
        with pytest.raises(ValueError, match=r"time_scale: must be a number from 1 to 100"):
            paper_plan.write(tmp_path / "bad", plots=False, time_scale=bad)
    every = cograsp.compile_table(tmp_path / "slow", max_gap=1)
    samples = len(read(tmp_path / "slow" / "trajectory.csv").splitlines()) - 1  # a knot at each, but the header
    assert every["largest_knot_gap"] == 1 and every["knots"] == samples
    small = cograsp.compile_table(tmp_path / "slow")
    assert 1 < small["largest_knot_gap"] <= 64 and small["bytes"] * 5 < every["bytes"]
    for bad in (0, 65):
        with pytest.raises(ValueError, match=r"max_gap: must be from 1 to 64 samples"):
            cograsp.compile_table(tmp_path / "slow", max_gap=bad)


def test_a_smoothness_price_is_the_cli_s(tmp_path):
    smooth = cograsp.plan(cograsp.load_scenario(PAPER), grid=(52, 510, 10), smoothness=1)
    info = smooth.write(tmp_path / "py", plots=False)
    run_cli("plan", PAPER, "--out", tmp_path / "cli", "--no-plots", "--N_s", 52, "--N_z", 510, "--smoothness", 1)
    assert info["smoothness_weight"] == 1 and plan_json(tmp_path / "cli")["duration_s"] == smooth.duration
    assert info["smoothness"]["plan"]["jerk_variation_in_limits"] < info["smoothness"]["dp3"]["jerk_variation_in_limits"]
    for bad in (-1, float("nan")):
        with pytest.raises(ValueError, match=r"smoothness: must be a number from 0 to 100"):
            cograsp.plan(cograsp.load_scenario(PAPER), smoothness=bad)


def test_sampling_a_grasp_between_samples_stays_on_the_trajectory(paper_plan):
    # The inverse kinematics at any s starts from the path's own walk: at the controller's samples it
    # agrees with the trajectory to its convergence tolerance.
    x = paper_plan.sample(paper_plan.t[:-1:7])
    np.testing.assert_allclose(x["q"], paper_plan.q[:-1:7], atol=1e-9)
    np.testing.assert_allclose(x["f_N"], paper_plan.f_N[:-1:7], atol=1e-6)


def test_a_dict_scenario_plans_writes_its_scenario_and_runs_on_the_tools(tmp_path):
    d = paper_dict()
    for r in d["robots"]:  # file names in a dict are taken from base_dir
        r["urdf"], r["drives"] = os.path.basename(r["urdf"]), os.path.basename(r["drives"])
    s = cograsp.load_scenario(d, base_dir=example("robots"))
    assert s.file is None and s.mode == "cooperative_grasp"
    plan = cograsp.plan(s, grid=(52, 510, 10))
    plan.write(tmp_path / "plan", plots=False)
    assert plan_json(tmp_path / "plan")["scenario_file"] == str(tmp_path / "plan" / "scenario.yaml")
    # The scenario written beside the plan is the same scenario: the CLI plans it to the same t_e.
    run_cli("plan", tmp_path / "plan" / "scenario.yaml", "--out", tmp_path / "cli", "--no-plots",
            "--N_s", 52, "--N_z", 510, "--N_ch", 10)
    assert plan_json(tmp_path / "cli")["duration_s"] == plan.duration
    assert run_cli("verify", tmp_path / "plan")[0] == 0
    table = cograsp.compile_table(tmp_path / "plan")
    run_cli("table", "compile", tmp_path / "cli")
    assert table["bytes"] == os.path.getsize(tmp_path / "plan" / "table.bin")
    assert read(tmp_path / "plan" / "table.bin") == read(tmp_path / "cli" / "table.bin")
    summary = cograsp.sil(s, tmp_path / "plan", out=tmp_path / "sil", plots=False)
    assert summary["held"] and summary["grasp_held"] and os.path.exists(tmp_path / "sil" / "sil.csv")
    # Another scenario than the plan's is refused, naming it.
    other = paper_dict()
    other["object"]["mass_kg"] = other["object"]["mass_kg"] * 1.5
    with pytest.raises(ValueError, match=r"<dict>: not the scenario of the plan"):
        cograsp.sil(cograsp.load_scenario(other, base_dir=example()), tmp_path / "plan")
    with pytest.raises(ValueError, match=r"paper_fast.yaml"):
        cograsp.sil(example("paper_fast.yaml"), tmp_path / "plan")


def test_admittance_auto_from_a_dict_is_chosen_recorded_and_run(tmp_path):
    d = paper_dict()
    for r in d["robots"]:
        r["urdf"], r["drives"] = os.path.basename(r["urdf"]), os.path.basename(r["drives"])
    d["admittance"] = "auto"
    s = cograsp.load_scenario(d, base_dir=example("robots"))
    plan = cograsp.plan(s, grid=(52, 510, 10))
    plan.write(tmp_path / "plan", plots=False)
    chosen = plan_json(tmp_path / "plan")["admittance"]
    assert chosen["chosen_by"] == "planner" and chosen["k_M"][0] == 0.6 and chosen["k_M"][1:] == [1.0] * 5
    cograsp.compile_table(tmp_path / "plan")
    assert cograsp.sil(s, tmp_path / "plan", out=tmp_path / "sil", plots=False)["grasp_held"]
    d["admittance"] = "automatic"
    with pytest.raises(ValueError, match=r"admittance: expected auto or a map of k_M, xi and K_E, got automatic"):
        cograsp.load_scenario(d, base_dir=example("robots"))


def test_a_sil_run_that_drops_the_object_says_so(paper_plan, tmp_path):
    paper_plan.write(tmp_path, plots=False)
    cograsp.compile_table(tmp_path)
    held = cograsp.sil(PAPER, tmp_path)
    slippery = cograsp.sil(PAPER, tmp_path, friction=0.05)
    assert held["held"] and not slippery["held"]


def test_sil_takes_the_grasp_control_law(paper_plan, tmp_path):
    paper_plan.write(tmp_path, plots=False)
    cograsp.compile_table(tmp_path)
    paper = cograsp.sil(PAPER, tmp_path, geometric_error_m=0.005, error_seed=8, grasp_control="paper")
    regulated = cograsp.sil(PAPER, tmp_path, geometric_error_m=0.005, error_seed=8)
    assert paper["grasp_control"]["law"] == "paper" and regulated["grasp_control"]["law"] == "regulated"
    assert paper["fN_out_of_bounds_s"] > 0.5 and regulated["fN_out_of_bounds_s"] == 0
    with pytest.raises(ValueError, match=r"grasp_control: 'careful' is not paper or regulated"):
        cograsp.sil(PAPER, tmp_path, grasp_control="careful")
    ideal = cograsp.sil(PAPER, tmp_path, plant="ideal")
    assert ideal["plant"]["model"] == "ideal" and regulated["plant"]["model"] == "realistic"  # the default
    with pytest.raises(ValueError, match=r"plant: 'rigid' is not ideal or realistic"):
        cograsp.sil(PAPER, tmp_path, plant="rigid")
    # A run 1000 times more accurate reports the same forces (the default tolerance is converged); on
    # the ideal plant, as the realistic one's quantised closed loop is converged by no tolerance.
    tight = cograsp.sil(PAPER, tmp_path, plant="ideal", integration_tolerance=1e-9)
    for a, b in zip(tight["contacts"], ideal["contacts"]):
        assert abs(a["fN_max"] - b["fN_max"]) < 0.02 and abs(a["fN_min"] - b["fN_min"]) < 0.02
    assert tight["integrator_steps"] > 2 * ideal["integrator_steps"]
    with pytest.raises(ValueError, match=r"integration_tolerance: must be from 1e-12 to 1e-4"):
        cograsp.sil(PAPER, tmp_path, integration_tolerance=0.01)


def test_bad_dict_scenarios_name_the_key():
    d = paper_dict()
    d["robots"][1]["limits"]["jerk_deg_s3"][4] = 0
    with pytest.raises(ValueError, match=r"^<dict>: robots\[1\]\.limits\.jerk_deg_s3\[4\]: must be > 0"):
        cograsp.load_scenario(d, base_dir=example())
    d = paper_dict()
    d["object"]["colour"] = "red"
    with pytest.raises(ValueError, match=r"<dict>: object.*colour"):
        cograsp.load_scenario(d, base_dir=example())
    d = paper_dict()
    d["object"]["mass_kg"] = {1, 2}
    with pytest.raises(ValueError, match=r"<dict>: object\.mass_kg: expected a dict, list, number"):
        cograsp.load_scenario(d, base_dir=example())
    with pytest.raises(ValueError, match=r"no_such.yaml"):
        cograsp.load_scenario(example("no_such.yaml"))
    assert cograsp.load_scenario(paper_dict(), base_dir=example()).name == cograsp.load_scenario(PAPER).name


def test_a_dict_scenarios_files_are_taken_from_base_dir_and_stay_found_beside_its_plan(tmp_path):
    with open(example("joint_path_from_csv.yaml")) as f:
        d = yaml.safe_load(f)
    d["planner"] = {"N_s": 52, "N_z": 510, "N_ch": 10}
    s = cograsp.load_scenario(d, base_dir=example())  # urdf, joint_limits_yaml, waypoints_file: relative
    plan = cograsp.plan(s)
    plan.write(tmp_path / "plan", plots=False)
    assert run_cli("verify", tmp_path / "plan")[0] == 0  # the scenario beside the plan finds its files
    with pytest.raises(ValueError, match=r"robots/puma560.urdf: cannot open"):
        cograsp.load_scenario(d, base_dir=tmp_path)  # from elsewhere they are not there


def test_a_sweep_from_python_is_the_cli_s_campaign_byte_for_byte(paper_plan, tmp_path):
    """cograsp.sweep writes the files cograsp sweep writes for the same seed and runs (runs.csv and
    summary.json byte for byte), returns the summary, and refuses a shard outside 1..M."""
    plan = tmp_path / "plan"
    paper_plan.write(plan, plots=False)
    cograsp.compile_table(plan)
    summary = cograsp.sweep(PAPER, plan, 3, out=tmp_path / "py", seed=4, plots=False)
    run_cli("sweep", PAPER, "--plan", plan, "--runs", "3", "--seed", "4", "--out", tmp_path / "cli", "--no-plots")
    for name in ("runs.csv", "summary.json", "envelope.csv"):
        assert read(tmp_path / "py" / name) == read(tmp_path / "cli" / name), name
    assert summary["runs"] == 3 and 0 <= summary["held"]["fraction"] <= 1
    with pytest.raises(ValueError, match="--shard"):
        cograsp.sweep(PAPER, plan, 3, shard=(3, 2))
