"""ltl2cbf from Python: compile a mission, run its plan in an rps script.

    import ltl2cbf
    plan = ltl2cbf.compile("specs/paper.ltl", robotarium=True)   # or dt=0.033, gamma=2, ...
    ctl = ltl2cbf.Executor(plan)
    dxu, status = ctl.step_unicycle(r.get_poses())               # 3×N poses in, 2×N (v, ω) out

Arrays use the Robotarium's layout: one column per agent (2×N points and
inputs, 3×N poses). Errors in a mission or plan file raise ltl2cbf.Error with
the located diagnostics (file:line:col: error: ... and a caret). Everything
here calls the compiler library and the runtime (the _ltl2cbf extension);
ltl2cbf.portable is the numpy-only executor for the real Robotarium.
"""
import enum
import os
import warnings

try:
    import numpy as np
except ImportError as e:  # (pip declares numpy; an environment made without it gets this, not a traceback deep inside)
    raise ImportError("ltl2cbf needs numpy, which this Python (%s) does not have: python -m pip install numpy "
                      "(Debian: apt-get install python3-numpy)" % __import__("sys").executable) from e

from . import _ltl2cbf
from ._ltl2cbf import Error, Plan

__version__ = _ltl2cbf.__version__

__all__ = ["Error", "Plan", "Status", "Executor", "Monitor", "SimulationResult", "compile", "load", "simulate"]


_STEP_STATUSES = _ltl2cbf.step_status_names()  # [(name, meaning)] in value order: the runtime's one list
Status = enum.IntEnum("Status", [(name.upper(), value) for value, (name, _) in enumerate(_STEP_STATUSES)])
Status.__doc__ = "What one control step did (the runtime's rt::StepStatus):\n" + "\n".join(
    "%s = %d: %s" % (name.upper(), value, meaning) for value, (name, meaning) in enumerate(_STEP_STATUSES))


def _parameter_text(name, value):
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, (int, float, np.integer, np.floating)):
        return repr(float(value))
    if isinstance(value, str):
        return value
    raise TypeError("parameter %s: expected a number, a bool or a word, not %s" % (name, type(value).__name__))


def compile(path_or_text, robotarium=False, name="mission.ltl", **parameters):
    """Compiles a mission into a proven Plan.

    path_or_text: a .ltl file's path, or the mission's text (any string with a
    newline). robotarium=True plans for Robotarium GRITSbots at 0.033 s (as
    `ltl2cbf compile --robotarium`). Keyword parameters replace or add the
    mission's `param` values (dt=0.033, gamma=2.0, formulation="paper",
    collisions=False, ...), checked as the file's are. Raises ltl2cbf.Error.
    """
    overrides = {k: _parameter_text(k, v) for k, v in parameters.items()}
    if isinstance(path_or_text, os.PathLike):
        path_or_text = os.fspath(path_or_text)
    if not isinstance(path_or_text, str):
        raise TypeError("compile() takes a path or the mission's text, not %s" % type(path_or_text).__name__)
    is_path = "\n" not in path_or_text
    return _ltl2cbf.compile(path_or_text, is_path, path_or_text if is_path else name, robotarium, overrides)


def load(path_or_text, name="plan.json"):
    """Reads a plan: a plan file's path (ltl2cbf compile -o plan.json) or its
    JSON text (what Plan.to_json() gives: a string starting with '{'), and
    proves it again. Raises ltl2cbf.Error."""
    if isinstance(path_or_text, os.PathLike):
        path_or_text = os.fspath(path_or_text)
    if isinstance(path_or_text, bytes):
        path_or_text = path_or_text.decode("utf-8", errors="replace")
    if not isinstance(path_or_text, str):
        raise TypeError("load() takes a plan file's path or its JSON text, not %s" % type(path_or_text).__name__)
    is_text = path_or_text.lstrip().startswith(("{", "["))
    return _ltl2cbf.load(path_or_text, is_text, name)


class Executor:
    """Runs a plan: the runtime's executor (Theorem 1's composite QP, the
    invariance conditions (19), switching problems when Γ_j holds)."""

    def __init__(self, plan, stall_time=10.0, replan_on_stall=True):
        """replan_on_stall: when a step first reports Status.STALLED, the stalled
        goal is set aside from where the team is and, if a plan without it is
        proved, that plan runs from the next step (`replans` counts them); if
        none is, the executor keeps trying the goal."""
        self.plan = plan
        self._exec = _ltl2cbf.Executor(plan, stall_time, replan_on_stall)
        self._points = [a for a, d in zip(plan.agents, plan.dynamics) if d != "unicycle"]
        self._warned = False

    def step(self, points, u_nom=None):
        """One period at the controlled points (2×N): returns (u 2×N, Status)."""
        u, status = self._exec.step(points, u_nom)
        return u, Status(status)

    def step_unicycle(self, poses):
        """One period from poses (3×N, as rps's get_poses()): returns (dxu 2×N, Status),
        (v, ω) for unicycles within the GRITSbots' wheel limits, (u_x, u_y) for single integrators."""
        if self._points and not self._warned:
            self._warned = True
            warnings.warn("agents %s are single integrators: their columns of dxu are (u_x, u_y), not (v, ω); "
                          "for Robotarium GRITSbots compile with robotarium=True" % ", ".join(self._points),
                          stacklevel=2)
        dxu, status = self._exec.step_unicycle(poses)
        return dxu, Status(status)

    @property
    def problem(self):
        """The active problem's index into plan.problems."""
        return self._exec.problem

    @property
    def cycles_completed(self):
        return self._exec.cycles_completed

    @property
    def time_in_problem(self):
        return self._exec.time_in_problem

    def reset(self):
        """Back to the first problem."""
        self._exec.reset()

    # Changes of the world while the team runs (docs/replanning.md): each
    # replans from where the last step was (the trace this executor has
    # seen and the poses it was given), proved against the formula from the
    # trace's state; the new plan runs from the next step. False: no plan
    # exists under the changes in force (replan_note says why); the robots
    # are then sent zero until a change brings one.

    def block(self, region):
        """Region `region` is an obstacle for every agent from now on."""
        return self._exec.block(region)

    def open(self, region):
        """Region `region` (or an obstacle added) may be entered again."""
        return self._exec.open(region)

    def lose(self, agent):
        """Agent `agent` is lost: held where it is, its propositions as they are now."""
        return self._exec.lose(agent)

    def add_obstacle(self, region):
        """A new obstacle for every agent, written as a mission file's region
        after the word `region`: "Crate circle center (0.5, 0.2) radius 0.1".
        A bad one raises ltl2cbf.Error with the located diagnostics.
        open(name) removes it again."""
        return self._exec.add_obstacle(region)

    def replan(self):
        """A plan from here under the changes in force (e.g. after a stall)."""
        return self._exec.replan()

    @property
    def current_plan(self):
        """The Plan running: `plan` until a change made a new one."""
        return self._exec.plan

    @property
    def holding(self):
        """No plan exists under the changes in force: the robots are sent zero."""
        return self._exec.holding

    @property
    def replans(self):
        """How many plans were made while running (events and stalls)."""
        return self._exec.replans

    @property
    def replan_note(self):
        """The last replan's diagnostics (why there was no plan), or ''."""
        return self._exec.replan_note


Monitor = _ltl2cbf.Monitor
Monitor.__doc__ = """Checks a run as `ltl2cbf simulate` does, one observation at a time:
observe(t, poses 3×N, problem) follows the trace through the formula's
automaton, checks every safety literal of the active problem, bodies against
the regions they must avoid and the workspace, and gaps between bodies;
returns False when the observation added a violation (see .violations)."""


class SimulationResult:
    """What simulate() returns: samples as arrays (t: K, poses: K×3×N, h: K×P
    in plan.propositions' order, problem: K, plan: K (0: the compiled plan,
    k: the k-th made while running), status: K as Status values), cycles,
    time, stop_reason, violations [(t, text)], ok, stall_report, and replans
    [{t, event, ok, note, milliseconds, from_lasso, lasso}] (events and stalls)."""

    def __init__(self, fields):
        self.__dict__.update(fields)
        self.status = np.asarray(self.status)

    def __repr__(self):
        return "<SimulationResult %d cycles in %.2f s, %s, %d violations>" % (
            self.cycles, self.time, self.stop_reason, len(self.violations))


def _events_text(events):
    """The events file's text and its name for diagnostics, from a path, the text, or (t, event, name) tuples."""
    if events is None:
        return "", ""
    if isinstance(events, os.PathLike) or (isinstance(events, str) and "\n" not in events and os.path.exists(events)):
        path = os.fspath(events)
        with open(path, encoding="utf-8", errors="replace") as f:
            return f.read(), path
    if isinstance(events, str):
        return events, "<events>"
    lines = []
    for item in events:
        if not (isinstance(item, (tuple, list)) and len(item) == 3):
            raise TypeError("events: expected (t, event, name) tuples, not %r" % (item,))
        t, kind, name = item
        lines.append("%r %s %s" % (float(t), kind, name))
    return "\n".join(lines) + "\n", "<events>"


def simulate(plan, cycles=3, max_time=0.0, dt=0.0, substeps=10, stall_time=10.0, events=None, replan_on_stall=True,
             seed=1, noise=0.0, noise_kind="uniform", heading_noise=0.0, delay=0.0, disturbance=0.0, drop=0.0,
             robust=False, start_noise=0.0):
    """Closed-loop simulation as `ltl2cbf simulate` runs it (unicycles through
    the Robotarium's projection, each period checked at `substeps` points).

    events: changes of the world while running, as `simulate --events` takes
    them (docs/replanning.md) — a file's path, its text, or (t, event, name)
    tuples such as (3.0, "block", "DoorLow") or (41.2, "lose", "r3"); the team
    replans from where it is. The result's `replans` lists what came of each.
    Bad events raise ltl2cbf.Error with the located diagnostics.

    replan_on_stall: when the executor reports a stall, set the stalled goal
    aside from where the team is and replan (a replan whose event is
    "stall in R1 (r1.A set aside)"); False keeps trying the stalled goal.

    Faults, as `simulate --seed --noise --heading-noise ...` injects them
    (docs/uncertainty.md): the controller is given poses measured with
    `noise` (m) and `heading_noise` (rad) of `noise_kind` "uniform" (the
    bound) or "gaussian" (σ), `delay` s old; a `disturbance` velocity (m/s, in the
    disc) pushes every robot; each control step is lost with chance `drop`.
    The same seed gives the same run; result.dropped_steps counts the lost.
    start_noise (m): every robot starts displaced within ± that on each axis.
    robust: compile the plan's mission again with those bounds declared
    (position_error, heading_error, delay, disturbance; as `simulate
    --robust`), so that its rows are robust to what is injected. A mission may
    declare them itself: ltl2cbf.compile(path, position_error=0.014, ...)."""
    text, name = _events_text(events)
    faults = _ltl2cbf.FaultModel(seed, noise_kind, noise, heading_noise, delay, disturbance, drop, start_noise)
    return SimulationResult(
        _ltl2cbf.simulate(plan, cycles, max_time, dt, substeps, stall_time, text, name, replan_on_stall, faults,
                          robust))


class SweepResult:
    """What ltl2cbf.sweep found, as `ltl2cbf sweep --json` writes it: `safe` and
    `completed` ({"k", "n", "wilson_low", "wilson_high"}: the runs that kept
    every safety literal and body gap, and those that completed their cycles,
    with Wilson 95 % intervals), `regions` (the must-false propositions whose
    clearance each run records) and `runs` (one dict per run, by seed)."""

    def __init__(self, json_text, summary, html):
        import json
        self._json, self._summary, self._html = json_text, summary, html
        d = json.loads(json_text)
        self.safe, self.completed, self.regions, self.runs = d["safe"], d["completed"], d["regions"], d["runs"]

    def summary(self):
        """What `ltl2cbf sweep` prints: the rates, the distributions, the stall causes."""
        return self._summary

    def to_dict(self):
        return {"safe": self.safe, "completed": self.completed, "regions": self.regions, "runs": self.runs}

    def to_json(self):
        """The JSON `ltl2cbf sweep --json` writes, byte for byte."""
        return self._json

    def to_html(self):
        """The self-contained report `ltl2cbf sweep --html` writes (histograms)."""
        return self._html

    def __repr__(self):
        return "SweepResult(%s)" % self._summary.splitlines()[0]


_sweep_plans = {}  # per worker process: the plans its tasks were given, proved once


def _sweep_chunk(plan_json, first, count, cycles, max_time, faults):
    """One Dask task: runs seeds first .. first + count - 1 (run on a worker): their JSON."""
    plan = _sweep_plans.get(plan_json)
    if plan is None:
        plan = _sweep_plans[plan_json] = load(plan_json)
    model = _ltl2cbf.FaultModel(*faults)
    return _ltl2cbf.sweep_runs(plan, first, count, cycles, max_time, model)


def sweep(plan, runs=100, seed=1, client=None, chunk=None, cycles=1, max_time=0.0, noise=0.0, noise_kind="uniform",
          heading_noise=0.0, delay=0.0, disturbance=0.0, drop=0.0, robust=False, start_noise=0.0):
    """Many runs of `plan` under injected faults, as `ltl2cbf sweep` makes them
    (run k has seed `seed` + k; the faults as simulate() takes them), spread
    over a Dask cluster: the same runs, rates and intervals as the CLI's for
    the same seeds, whatever the cluster.

    client: a dask.distributed Client, or a scheduler's address
    ("tcp://host:8786"), or None for a local cluster on 127.0.0.1 with a
    worker process per core (closed afterwards). chunk: runs per task
    (default: about four tasks per worker). robust: compile the plan's
    mission with the injected bounds declared first (as `sweep --robust`).
    Returns a SweepResult. Needs dask.distributed (Debian: python3-distributed)."""
    if runs < 1:
        raise ValueError("a sweep needs at least one run, not %r" % (runs,))
    faults = (int(seed), noise_kind, float(noise), float(heading_noise), float(delay), float(disturbance), float(drop),
              float(start_noise))
    model = _ltl2cbf.FaultModel(*faults)  # (its checks, here rather than on a worker)
    if robust:
        plan = _ltl2cbf.with_declared_bounds(plan, model)
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError as e:  # pragma: no cover (the tests have it)
        raise ImportError("ltl2cbf.sweep needs dask.distributed (Debian: python3-distributed; pip: distributed)") from e
    own = None
    if client is None:
        cluster = LocalCluster(n_workers=os.cpu_count() or 1, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address=None)
        own = client = Client(cluster)
    elif isinstance(client, str):
        own = client = Client(client)
    try:
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        size = chunk or max(1, runs // (4 * workers))
        plan_json = plan.to_json()
        starts = list(range(0, runs, size))
        futures = client.map(_sweep_chunk, [plan_json] * len(starts), [seed + s for s in starts],
                             [min(size, runs - s) for s in starts], [cycles] * len(starts),
                             [max_time] * len(starts), [faults] * len(starts), pure=False)
        chunks = client.gather(futures)
    finally:
        if own is not None:
            cluster = getattr(own, "cluster", None)
            own.close()
            if cluster is not None:
                cluster.close()
    return SweepResult(*_ltl2cbf.sweep_merge(chunks, "ltl2cbf sweep of " + plan.name))
