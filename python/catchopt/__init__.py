"""catchopt: time- and energy-optimal motion along a path, from Python.

The compiled part (_catchopt, pybind11) binds the C++ toolkit: robots and
their dynamics, paths, scenarios (the one configuration schema), the
solver registry, verified solves, the reachability oracle and the closed
loop. Arrays are float64 numpy arrays, always copies. Bad input raises
ValueError with the message the command line prints. docs/python.md has the
whole API with an example per call.
"""

from ._catchopt import (  # noqa: F401  (re-exported API)
    CubicPath,
    Path,
    QuarticPath,
    Result,
    Robot,
    SampledPath,
    Scenario,
    SmoothPath,
    WaypointPath,
    path_from_config as _path_from_config,
    robots,
    robots_folder,
    solve,
    solver_options,
    solvers,
)
from . import _catchopt
from .results import load_results  # noqa: F401

__all__ = [
    "CubicPath", "Feasibility", "Path", "QuarticPath", "Result", "Robot", "SampledPath", "Scenario",
    "Simulation", "SmoothPath", "WaypointPath", "feasibility", "load_results", "path_from_config",
    "robots", "robots_folder", "simulate", "solve", "solver_options", "solvers",
]

# Backends that are not thread-safe and run one at a time in a process
# (Debian's Ipopt 3.11 calls MUMPS, which keeps global state).
SERIALIZED_BACKENDS = ("ipopt",)


def path_from_config(scenario_or_file, **overrides):
    """The path of a Scenario's, or of any configuration file's, path section
    (as `catchopt path`; a file needs no problem section). Keywords override
    keys of a file (path__s_now=0.4); they make it a Scenario, so that file
    then needs the problem section too."""
    if overrides:
        if not isinstance(scenario_or_file, Scenario):
            scenario_or_file = Scenario.load(str(scenario_or_file))
        scenario_or_file = scenario_or_file.with_overrides(**overrides)
    return _path_from_config(scenario_or_file)


class Feasibility:
    """The reachability oracle's verdict (`catchopt feasibility --json`).

    feasible: True, False, or None when open (T_min above T_catch without the
    optimality certificate); b_init_interval: (lower, upper) with upper
    math.inf when unbounded, or None when empty; first_empty_stage and
    limiting_joint: where the grid first admits no state (None if feasible).
    """

    def __init__(self, record):
        self._record = record
        self.feasible = record["feasible"]
        interval = record["b_init_interval"]
        self.b_init_interval = None if interval is None else (
            interval[0], float("inf") if interval[1] is None else interval[1])
        self.first_empty_stage = record["first_empty_stage"]
        self.limiting_joint = record["limiting_joint"]
        self.t_min = record["t_min"]
        self.message = record["message"]

    def to_dict(self):
        """The object `catchopt feasibility --json` prints."""
        return dict(self._record)

    def __repr__(self):
        return f"<catchopt.Feasibility feasible={self.feasible} b_init_interval={self.b_init_interval}>"


def feasibility(scenario, N=None, b_init=None, **overrides):
    """Exact feasibility of a scenario's grid and b_init (docs/reachability.md)."""
    return Feasibility(_catchopt._feasibility(scenario, N=N, b_init=b_init, **overrides))


class Simulation:
    """A closed-loop run: summary (the dict `catchopt simulate --json` prints)
    and series (one entry per controller sample: vectors of length K,
    matrices K x dof). Unpacks as (summary, series)."""

    def __init__(self, summary, series):
        self.summary = summary
        self.series = series

    def __iter__(self):
        return iter((self.summary, self.series))

    def __repr__(self):
        return f"<catchopt.Simulation caught={self.summary.get('caught')} samples={len(self.series['t'])}>"


def simulate(config_or_scenario, **overrides):
    """Runs the online shrinking-horizon loop of a configuration with path,
    problem, ball and loop sections (docs/closed_loop.md). Keywords override
    keys: N=30, solver="ipm", loop__sample_time=0.004."""
    summary, series = _catchopt._simulate(config_or_scenario, **overrides)
    return Simulation(summary, series)
