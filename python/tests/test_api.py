"""numpy shapes and dtypes, and bad input raised as ValueError with the
command line's message."""

import os
import tempfile

import numpy as np
import pytest

from conftest import REFERENCE, SOURCE_DIR, run_cli


def test_robot_figures(catchopt):
    robot = catchopt.Robot("irb120")
    assert robot.dof == 6 and len(robot.joint_names) == 6
    for vector in (robot.torque_limits, robot.velocity_limits, robot.gravity(np.zeros(6))):
        assert vector.dtype == np.float64 and vector.shape == (6,)
    np.testing.assert_allclose(robot.torque_limits, [100, 140, 45, 15, 17, 6.3])
    mass = robot.mass_matrix(np.zeros(6))
    assert mass.shape == (6, 6) and mass.dtype == np.float64
    np.testing.assert_allclose(mass, mass.T, atol=1e-12)
    assert np.all(np.linalg.eigvalsh(mass) > 0)
    # tau(q, 0, 0) is the gravity torque; tau is linear in qdd through M.
    q = np.array([0.2, -0.4, 0.3, 0.1, 0.5, -0.2])
    qdd = np.array([1.0, -2.0, 0.5, 3.0, -1.0, 2.0])
    np.testing.assert_allclose(robot.inverse_dynamics(q, np.zeros(6), np.zeros(6)), robot.gravity(q), atol=1e-12)
    np.testing.assert_allclose(robot.inverse_dynamics(q, np.zeros(6), qdd) - robot.gravity(q),
                               robot.mass_matrix(q) @ qdd, atol=1e-10)
    assert robot.forward_kinematics(q).shape == (4, 4)


def test_paths_vectorized(catchopt):
    robot = catchopt.Robot("irb120")
    q0 = np.zeros(6)
    q1 = np.array([0.5, 0.3, -0.2, 0.4, 0.1, -0.3])
    path = catchopt.CubicPath(robot, q0, q1)
    s = np.linspace(0, 1, 11)
    for values in (path.q(s), path.dq(s), path.ddq(s)):
        assert values.shape == (11, 6) and values.dtype == np.float64
    assert path.q(0.5).shape == (6,)
    np.testing.assert_allclose(path.q(0.0), q0, atol=1e-15)
    np.testing.assert_allclose(path.q(1.0), q1, atol=1e-14)
    np.testing.assert_allclose(path.dq(0.0), 0.5 * (q1 - q0), atol=1e-14)
    waypoints = np.array([q0, 0.5 * q1 + 0.05, q1])
    spline = catchopt.WaypointPath(robot, waypoints)
    np.testing.assert_allclose(spline.q(np.array([0.0, 1.0])), waypoints[[0, 2]], atol=1e-14)
    table_s = np.linspace(0, 1, 9)
    sampled = catchopt.SampledPath(robot, table_s, path.q(table_s))
    np.testing.assert_allclose(sampled.q(table_s), path.q(table_s), atol=1e-14)
    assert catchopt.QuarticPath(robot, q0, q1).q(1.0).shape == (6,)


def test_result_arrays(catchopt):
    result = catchopt.solve(REFERENCE, solver="ipm", N=30)
    assert result.status == "optimal"
    assert result.s.shape == (30,) and result.b.shape == (30,) and result.a.shape == (29,)
    assert result.tau.shape == (30, 6) and result.tau_mid.shape == (29, 6)
    assert all(x.dtype == np.float64 for x in (result.s, result.b, result.a, result.tau))
    # b_{i+1} - b_i = 2 a_i ds (the path-parameter dynamics).
    np.testing.assert_allclose(np.diff(result.b), 2 * result.a * np.diff(result.s), atol=1e-8)
    np.testing.assert_allclose(result.dt.sum(), result.T, rtol=1e-12)
    trajectory = result.trajectory(sample_rate=500)
    samples = len(trajectory["t"])
    assert trajectory["q"].shape == (samples, 6) and trajectory["tau"].shape == (samples, 6)


def test_scenario_from_dict_equals_file(catchopt):
    # experiments/reference.yaml written out as a dict.
    document = {
        "robot": "irb120",
        "path": {"kind": "cubic", "q_init": [0, 0, 0, 0, 0, 0], "q_catch": [0.5, 0.6, -0.3, 0.3, -0.5, 0.2],
                 "tangent_factors": [0.5, 1.5]},
        "problem": {"N": 50, "s_begin": 0, "b_init": 2.5,
                    "b_end": 0, "t_catch": 0.6, "objective": "energy", "gamma": 1, "torque_limits": "peak",
                    },
        "solver": "ipm",
    }
    scenario = catchopt.Scenario.from_dict(document, N=40)
    assert (scenario.N, scenario.objective, scenario.solver, scenario.t_catch) == (40, "energy", "ipm", 0.6)
    from_dict = catchopt.solve(scenario)
    from_file = catchopt.solve(REFERENCE, solver="ipm", N=40)
    assert from_dict.status == from_file.status == "optimal"
    assert (from_dict.T, from_dict.E) == (from_file.T, from_file.E)
    np.testing.assert_array_equal(scenario.q_catch, document["path"]["q_catch"])


def cli_error(*arguments):
    completed = run_cli(*arguments, check=False)
    assert completed.returncode == 2
    line = completed.stderr.strip().splitlines()[-1]
    return line.removeprefix("catchopt: error: ")


def test_errors_are_value_errors_with_cli_messages(catchopt):
    expected = cli_error("solve", "--config", REFERENCE, "--solver", "nosuch")
    with pytest.raises(ValueError) as error:
        catchopt.solve(REFERENCE, solver="nosuch")
    assert str(error.value) == expected
    expected = cli_error("solve", "--config", os.path.join(SOURCE_DIR, "no_such_file.yaml"))
    with pytest.raises(ValueError) as error:
        catchopt.Scenario.load(os.path.join(SOURCE_DIR, "no_such_file.yaml"))
    assert str(error.value) == expected
    with tempfile.TemporaryDirectory() as folder:
        bad = os.path.join(folder, "bad.yaml")
        with open(bad, "w") as file:
            file.write(open(REFERENCE).read() + "\nproblme: {}\n")
        expected = cli_error("solve", "--config", bad)
        with pytest.raises(ValueError) as error:
            catchopt.Scenario.load(bad)
        assert str(error.value) == expected
    with pytest.raises(ValueError, match="unknown robot"):
        catchopt.Robot("no_such_robot")
    with pytest.raises(ValueError, match="expected 6 values"):
        catchopt.Robot("irb120").gravity(np.zeros(5))
    with pytest.raises(ValueError):
        catchopt.solve(REFERENCE, N=1)
    with pytest.raises(ValueError):
        catchopt.solver_options("nosuch")


def test_load_results_typed_and_ordered(catchopt):
    database = os.path.join(SOURCE_DIR, "results", "solver_comparison", "results.sqlite")
    columns = catchopt.load_results(database, as_dict=True)
    assert np.all(np.diff(columns["cell_index"]) == 1) and columns["cell_index"][0] == 0
    assert columns["cell_index"].dtype == np.int64 and columns["N"].dtype == np.int64
    assert columns["duration_s"].dtype == np.float64
    assert columns["oracle_feasible"].dtype == bool
    import sqlite3

    count = sqlite3.connect(database).execute("SELECT COUNT(*) FROM cells").fetchone()[0]
    assert len(columns["status"]) == count
    pandas = pytest.importorskip("pandas")
    frame = catchopt.load_results(os.path.dirname(database))
    assert isinstance(frame, pandas.DataFrame) and len(frame) == count
    assert frame["oracle_feasible"].dtype == bool


def test_robots_found_at_run_time_and_overridden_by_environment(catchopt):
    import subprocess
    import sys

    # The build tree's module finds the copy beside it (BUILD/share/catchopt/robots).
    folder = catchopt.robots_folder()
    assert folder.endswith(os.path.join("share", "catchopt", "robots")) and os.path.isdir(folder)
    assert "irb120" in catchopt.robots() and "planar3" in catchopt.robots()
    script = "import catchopt; print(catchopt.robots_folder()); print(catchopt.Robot('planar3').dof)"
    source_robots = os.path.join(SOURCE_DIR, "robots")
    environment = dict(os.environ, CATCHOPT_ROBOTS=source_robots)
    completed = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=environment)
    assert completed.stdout.split() == [source_robots, "3"], completed.stderr
    environment["CATCHOPT_ROBOTS"] = os.path.join(SOURCE_DIR, "no_such_folder")
    completed = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=environment)
    assert completed.returncode != 0 and "ValueError: unknown robot 'planar3'" in completed.stderr
