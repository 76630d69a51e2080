"""Every binding against the command line's JSON for the same input."""

import csv
import io
import math
import os
import tempfile

import numpy as np
import pytest

from conftest import CLOSED_LOOP, REFERENCE, SOURCE_DIR, cli_json, close, run_cli, without_timings

Q = [0.1, -0.3, 0.4, 0.2, -0.5, 0.3]
QD = [0.5, -0.2, 0.3, -0.4, 0.6, -0.1]
QDD = [1.0, 2.0, -1.5, 0.5, -0.7, 3.0]


def test_solvers_and_options_match_the_registry(catchopt):
    listed = cli_json("solvers")
    backends = listed["solvers"]
    assert catchopt.solvers() == [b["name"] for b in backends]
    for backend in backends:
        assert catchopt.solver_options(backend["name"]) == backend["options"]


@pytest.mark.parametrize("objective", ["energy", "time"])
@pytest.mark.parametrize("backend", ["ipopt", "nlopt", "ceres", "reachability", "ipm"])
def test_solve_matches_cli_json(catchopt, backend, objective):
    if backend not in catchopt.solvers():
        pytest.skip(f"{backend} not built")
    # N = 15: NLopt's dense SLSQP takes minutes per solve at N = 50 on the default problem.
    expected = cli_json("solve", "--config", REFERENCE, "--solver", backend, "--objective", objective, "--N", "15")
    result = catchopt.solve(catchopt.Scenario.load(REFERENCE), solver=backend, objective=objective, N=15)
    assert result.status == expected["status"]
    assert result.solver_status == expected["solver_status"]
    assert close(result.T, expected["duration_s"])
    assert close(result.E, expected["energy"])
    assert close(result.objective_value, expected["objective_value"])
    assert result.iterations == expected["iterations"]
    assert close(result.max_torque_violation, expected["max_torque_violation"])
    assert without_timings(result.to_dict()) == without_timings(expected)


def test_solve_overrides_match_cli_flags(catchopt):
    expected = cli_json("solve", "--config", REFERENCE, "--solver", "ipm", "--objective", "time", "--N", "40",
                        "--b-init", "1.5", "--torque-limits", "holding")
    result = catchopt.solve(REFERENCE, solver="ipm", objective="time", N=40, b_init=1.5, torque_limits="holding")
    assert close(result.T, expected["duration_s"]) and close(result.E, expected["energy"])
    assert without_timings(result.to_dict()) == without_timings(expected)


def test_profiles_match_cli_grid_csv(catchopt):
    with tempfile.TemporaryDirectory() as folder:
        run_cli("solve", "--config", REFERENCE, "--solver", "ipm", "--out", folder)
        with open(os.path.join(folder, "grid.csv")) as file:
            rows = list(csv.DictReader(row for row in file if not row.startswith("#")))
    result = catchopt.solve(REFERENCE, solver="ipm")
    s = np.array([float(r["s"]) for r in rows])
    b = np.array([float(r["b"]) for r in rows])
    np.testing.assert_allclose(result.s, s, rtol=0, atol=1e-12)
    np.testing.assert_allclose(result.b, b, rtol=1e-9, atol=1e-12)


def test_trajectory_matches_cli_samples(catchopt):
    expected = cli_json("solve", "--config", REFERENCE, "--solver", "ipm", "--json-trajectory", "--sample-rate", "250")
    samples = expected["trajectory"]
    trajectory = catchopt.solve(REFERENCE, solver="ipm").trajectory(sample_rate=250)
    assert len(trajectory["t"]) == samples["num_samples"]
    for key in ("t", "s", "sdot", "sddot"):
        np.testing.assert_array_equal(trajectory[key], samples[key])
    for key in ("q", "qd", "qdd", "tau"):
        np.testing.assert_array_equal(trajectory[key], np.array(samples[key]))
    assert math.isclose(trajectory["t"][-1], expected["duration_s"], rel_tol=1e-9)


def test_feasibility_matches_cli_json(catchopt):
    for b_init in ("2.5", "3000"):  # feasible, and above the interval
        expected = cli_json("feasibility", "--config", REFERENCE, "--N", "30", "--b-init", b_init)
        verdict = catchopt.feasibility(catchopt.Scenario.load(REFERENCE), N=30, b_init=float(b_init))
        assert without_timings(verdict.to_dict()) == without_timings(expected)
        assert verdict.feasible == expected["feasible"]
        assert verdict.first_empty_stage == expected["first_empty_stage"]
        assert verdict.limiting_joint == expected["limiting_joint"]


def test_dynamics_match_cli_json(catchopt):
    urdf = os.path.join(SOURCE_DIR, "robots", "irb120", "irb120.urdf")
    join = lambda v: ",".join(repr(x) for x in v)  # noqa: E731
    expected = cli_json("dynamics", "--urdf", urdf, "--q", join(Q), "--qd", join(QD), "--qdd", join(QDD))
    robot = catchopt.Robot(urdf)
    armature = np.diag(robot.mass_matrix(Q)) - np.diag(np.array(expected["M"]))
    # The robot description beside the URDF adds the rotor inertia to diag(M).
    np.testing.assert_allclose(robot.inverse_dynamics(Q, QD, QDD) - armature * np.array(QDD), expected["tau"],
                               rtol=0, atol=1e-12)
    np.testing.assert_allclose(robot.mass_matrix(Q) - np.diag(armature), expected["M"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(robot.gravity(Q), expected["g"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(robot.friction(QD), expected["friction"], rtol=0, atol=1e-12)
    pose = robot.forward_kinematics(Q)
    np.testing.assert_allclose(pose[:3, 3], expected["flange"]["position"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(pose[:3, :3], expected["flange"]["rotation"], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(pose[3], [0, 0, 0, 1])


@pytest.mark.parametrize("config", ["experiments/path.yaml", "experiments/examples/irb120_waypoints.yaml",
                                    "experiments/examples/irb120_samples.yaml"])
def test_paths_match_cli_path_csv(catchopt, config):
    path_file = os.path.join(SOURCE_DIR, config)
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "path.csv")
        run_cli("path", "--config", path_file, "--samples", "21", "--out", out)
        with open(out) as file:
            table = np.loadtxt(io.StringIO("".join(r for r in file if r[0] not in "#s")), delimiter=",", ndmin=2)
    path = catchopt.path_from_config(path_file)
    dof = path.dof
    s = table[:, 0]
    np.testing.assert_allclose(path.q(s), table[:, 1:1 + dof], rtol=0, atol=1e-9)
    np.testing.assert_allclose(path.dq(s), table[:, 1 + dof:1 + 2 * dof], rtol=0, atol=1e-9)
    np.testing.assert_allclose(path.ddq(s), table[:, 1 + 2 * dof:1 + 3 * dof], rtol=0, atol=1e-9)


def test_simulate_matches_cli_json(catchopt):
    expected = cli_json("simulate", "--config", CLOSED_LOOP, "--solver", "ipm")
    summary, series = catchopt.simulate(CLOSED_LOOP, solver="ipm")
    for key in ("caught", "solves", "failed_solves", "regenerations", "terminated", "median_solver_iterations",
                "max_solver_iterations"):
        assert summary[key] == expected[key], key
    for key in ("duration_s", "energy", "catch_position_error_m", "t_catch", "final_joint_error_rad"):
        assert close(summary[key], expected[key]), key
    assert series["q"].shape == (len(series["t"]), 6)
    # Every solve counted its iterations; a sample without a solve has none.
    solved = series["grid_N"] > 0
    assert (series["solver_iterations"][solved] >= 1).all()
    assert (series["solver_iterations"][~solved] == 0).all()
    assert series["solver_iterations"].max() == summary["max_solver_iterations"]
