"""ltl2cbf's executor in one file of Python and numpy, for the real Robotarium.

A Robotarium submission may only use the testbed's Python packages, so the
compiled module cannot run there. This file can: copy it next to your script
with a plan file (`ltl2cbf compile mission.ltl --robotarium -o plan.json`):

    from portable import PortableExecutor
    ctl = PortableExecutor.load("plan.json")
    dxu, status = ctl.step_unicycle(r.get_poses())     # 3×N poses in, 2×N (v, ω) out

It reads the plan's data (regions, the constraints' expressions, the
problems, levels and bounds) and builds the same QP rows as the runtime's
executor (runtime/include/ltl2cbf_rt/executor.hpp, whose comments give the
mathematics: Theorem 1's composite reach row, the invariance conditions (19)
with sampled-data margins, the workspace, collision avoidance, speed and wheel
limits, least-violation relaxation in a fixed priority), and solves it with
its own exact QP (Goldfarb & Idnani's dual active-set method, specialised to
an identity Hessian as the runtime's IdentityQp is). Step for step it agrees
with the C++ executor (tests/python/test_portable.py asserts inputs within
1e-9). It does not prove the plan again: compile and check plans with ltl2cbf.

Dependencies: numpy only. Arrays use the Robotarium's layout: one column per
agent.
"""
import json
import math

import numpy as np

__all__ = ["PortableExecutor", "Status", "PlanError"]


class Status:
    """What one control step did: the runtime's StepStatus (a test holds this copy to the runtime's one list)."""
    TRACKING = 0
    SWITCHED = 1
    REACH_RELAXED = 2
    SAFETY_INFEASIBLE = 3
    STALLED = 4
    SAFETY_RELAXED = 5
    INVALID_INPUT = 6


class PlanError(ValueError):
    """The plan file cannot be run (its JSON path and the reason)."""


# The Robotarium GRITSbot's actuator limits (rps robotarium_abc.py), as rt::UnicycleLimits.
MAX_LINEAR, WHEEL_RADIUS, BASE_LENGTH = 0.2, 0.016, 0.11
MAX_WHEEL = MAX_LINEAR / WHEEL_RADIUS
SLACK_WEIGHTS = (1e-3, 1e-5, 1e-7)  # reach rows, then safety literals, then bodies
QP_TOLERANCE = 1e-12  # the runtime QP's feasibility tolerance in double (identity_qp.hpp, QpThresholds)
COS_PI_8 = 0.92387953251128674
QUARTER_PI = 0.78539816339744831


# --- The QP -------------------------------------------------------------------------------------

def solve_identity_qp(A, b, f):
    """minimise ½‖z‖² + fᵀz subject to A z ≥ b, exactly.

    Goldfarb & Idnani, "A numerically stable dual method for solving strictly
    convex quadratic programs", Math. Programming 27 (1983), with H = I: start
    at the unconstrained optimum −f, add the most violated constraint, step in
    the primal (the new normal projected off the active ones) and the dual,
    dropping active constraints whose multiplier reaches 0. Rows are used
    normalised, so decisions do not depend on a row's scale. Returns (z, True)
    or (None, False) when the constraints are infeasible.
    """
    n = f.shape[0]
    z = -f.astype(float)
    if A.shape[0] == 0:
        return z, True
    norms = np.sqrt((A * A).sum(axis=1))
    keep = norms > 0
    if np.any(~keep & (b > 0)):
        return None, False  # 0 ≥ b fails
    A, b = A[keep] / norms[keep, None], b[keep] / norms[keep]
    m = A.shape[0]
    active, lam = [], np.zeros(0)
    scale = 1.0 + np.abs(b).max()
    for _ in range(10 * (m + n) + 10):
        slack = A @ z - b
        tol = 1e-12 * (scale + np.abs(z).max())
        if len(active):
            slack[active] = np.inf
        p = int(np.argmin(slack))
        if not slack[p] < -tol:
            if active:
                # The optimum of the final active set in one solve (z = −f + Nλ,
                # Nᵀz = b_A): no rounding accumulated over the steps.
                N = A[active].T
                Q, R = np.linalg.qr(N)
                lam_final = np.linalg.solve(R, np.linalg.solve(R.T, b[active] + N.T @ f))
                refined = -f + N @ lam_final
                if np.all(lam_final >= -1e-12) and np.all(A @ refined - b >= -tol):
                    z = refined
            return z, True
        a, up = A[p], 0.0
        while True:
            if active:
                N = A[active].T
                Q, R = np.linalg.qr(N)
                r = np.linalg.solve(R, Q.T @ a)
                d = a - Q @ (Q.T @ a)
            else:
                r, d = np.zeros(0), a.copy()
            dependent = not np.dot(d, d) > 1e-24
            # The dual step that first drops an active constraint.
            t1, drop = np.inf, -1
            for j in range(len(active)):
                if r[j] > 1e-14 and lam[j] / r[j] < t1:
                    t1, drop = lam[j] / r[j], j
            if dependent:
                if drop < 0:
                    return None, False  # a is a non-negative combination of the active normals: infeasible
                lam = lam - t1 * r
                up += t1
                del active[drop]
                lam = np.delete(lam, drop)
                continue
            t2 = (b[p] - a @ z) / (a @ d)
            t = min(t1, t2)
            z = z + t * d
            lam = lam - t * r
            up += t
            if t2 <= t1:
                active.append(p)
                lam = np.append(lam, up)
                break
            del active[drop]
            lam = np.delete(lam, drop)
    return z, True  # the iteration bound: z is the last primal point (not reached in practice)


# --- Barrier functions from the plan's data ------------------------------------------------------

def _eigen_largest(P):
    mean, half = 0.5 * P[0] + 0.5 * P[3], math.hypot(0.5 * P[0] - 0.5 * P[3], P[1])
    return mean + half


class _Region:
    """h_r, ∇h_r and the sampled-data margin (compiler/src/barrier/region_barrier.cpp)."""

    def __init__(self, j, formulation, path):
        self.name, self.shape = j["name"], j["shape"]
        self.distance = formulation == "distance"
        if self.shape in ("circle", "ellipse"):
            self.c = np.array(j["center"], float)
            self.P = [float(j["P"][0][0]), float(j["P"][0][1]), float(j["P"][1][0]), float(j["P"][1][1])]
            self.largest = _eigen_largest(self.P)
            self.minor = 1 / math.sqrt(self.largest)
        elif self.shape in ("box", "polygon"):
            v = [np.array(p, float) for p in j["vertices"]]
            self.edges = []
            for e in range(len(v)):
                a, bb = v[e], v[(e + 1) % len(v)]
                ex, ey = bb[0] - a[0], bb[1] - a[1]
                length = math.hypot(ex, ey)
                self.edges.append((a, ex, ey, length, (-ey / length, ex / length)))
        elif self.shape == "halfplane":
            self.normal, self.offset = [float(x) for x in j["normal"]], float(j["offset"])
        else:
            raise PlanError("at %s: unknown shape %r" % (path, self.shape))

    def _qp(self, p):
        dx, dy = p[0] - self.c[0], p[1] - self.c[1]
        P = self.P
        return dx, dy, dx * (P[0] * dx + P[1] * dy) + dy * (P[2] * dx + P[3] * dy)

    def _edge(self, e, p):
        a, ex, ey, length, _ = self.edges[e]
        return (ex * (p[1] - a[1]) - ey * (p[0] - a[0])) / length

    def _active(self, p):
        best, h = 0, math.inf
        for e in range(len(self.edges)):
            v = self._edge(e, p)
            if v < h:
                best, h = e, v
        return best, h

    def value(self, p):
        if self.shape in ("circle", "ellipse"):
            _, _, q2 = self._qp(p)
            if self.distance:
                return self.minor * (1 - math.sqrt(max(0.0, q2)))
            return 1 - q2
        if self.shape in ("box", "polygon"):
            return self._active(p)[1]
        return self.offset - (self.normal[0] * p[0] + self.normal[1] * p[1])

    def gradient(self, p):
        if self.shape in ("circle", "ellipse"):
            dx, dy, q2 = self._qp(p)
            P = self.P
            if self.distance:
                q = math.sqrt(max(0.0, q2))
                if not q > 0:
                    return 0.0, 0.0
                k = -self.minor / q
                return k * (P[0] * dx + P[1] * dy), k * (P[2] * dx + P[3] * dy)
            return -(2 * P[0] * dx + (P[1] + P[2]) * dy), -((P[1] + P[2]) * dx + 2 * P[3] * dy)
        if self.shape in ("box", "polygon"):
            return self.edges[self._active(p)[0]][4]
        return -self.normal[0], -self.normal[1]

    def sampled_margin(self, inside, p, reach):
        if not inside or self.shape == "halfplane" or not reach > 0:
            return 0.0
        if self.shape in ("circle", "ellipse"):
            if not self.distance:
                return self.largest * reach * reach
            h = self.value(p)
            if h > reach:
                return 0.0
            q_min = 1 - (h + reach) / self.minor
            return min(2 * reach, 0.5 * reach * reach / (self.minor * q_min)) if q_min > 0 else 2 * reach
        d = [self._edge(e, p) for e in range(len(self.edges))]
        best = int(np.argmin(d))
        if d[best] > reach:
            return 0.0
        nb = self.edges[best][4]
        c = 0.0
        for e in range(len(d)):
            ne = self.edges[e][4]
            c = max(c, math.hypot(ne[0] - nb[0], ne[1] - nb[1]) * reach - (d[e] - d[best]))
        return c


class _Constraint:
    """A global constraint's h over the stacked state, from the plan's expression
    tree, with its gradient by forward-mode differentiation."""

    OPS = ("neg", "+", "-", "*", "/", "^", "sqrt")

    def __init__(self, j, coordinates, path):
        self.name = j["name"]
        self.index = {c: k for k, c in enumerate(coordinates)}
        self.tree = j["expression"]
        self._check(self.tree, path + "/expression")
        k = j.get("curvature")
        if k is None:
            raise PlanError("at %s: no \"curvature\": the plan was written by an older ltl2cbf; compile it again"
                            % path)
        self.hessian = float(k["hessian"]) if "hessian" in k else None
        self.agents = int(k["agents"])
        self.n = len(coordinates)

    def _check(self, t, path):
        if isinstance(t, (int, float)) and not isinstance(t, bool):
            return
        if isinstance(t, str):
            if t not in self.index:
                raise PlanError("at %s: unknown coordinate %r" % (path, t))
            return
        if not isinstance(t, list) or not t or t[0] not in self.OPS:
            raise PlanError("at %s: not an expression" % path)
        for k, a in enumerate(t[1:]):
            self._check(a, "%s/%d" % (path, k + 1))

    def evaluate(self, x):
        """(h, ∇h) at the stacked state x."""
        with np.errstate(all="ignore"):
            v, g = self._eval(self.tree, x)
        return float(v), g

    def _eval(self, t, x):
        if isinstance(t, str):
            g = np.zeros(self.n)
            g[self.index[t]] = 1.0
            return np.float64(x[self.index[t]]), g
        if not isinstance(t, list):
            return np.float64(t), np.zeros(self.n)
        op, args = t[0], [self._eval(a, x) for a in t[1:]]
        if op == "neg":
            return -args[0][0], -args[0][1]
        (a, da) = args[0]
        if op == "sqrt":
            r = np.sqrt(a)
            return r, da / (2 * r)
        (b, db) = args[1]
        if op == "+":
            return a + b, da + db
        if op == "-":
            return a - b, da - db
        if op == "*":
            return a * b, da * b + a * db
        if op == "/":
            return a / b, (da * b - a * db) / (b * b)
        # "^": a constant exponent (the usual case) or a^b = exp(b ln a).
        r = np.power(a, b)
        if not db.any():
            return r, b * np.power(a, b - 1) * da
        return r, r * (db * np.log(a) + b * da / a)

    def sampled_margin(self, reach):
        if self.hessian is None:
            return 0.0
        return 0.5 * self.hessian * self.agents * reach * reach


# --- The executor --------------------------------------------------------------------------------

class _Agent:
    def __init__(self, j, path):
        self.name = j["name"]
        self.unicycle = j["dynamics"] == "unicycle"
        self.start = [float(v) for v in j["start"]]
        self.heading = float(j.get("heading", 0.0))
        self.max_speed = float(j["max_speed"]) if "max_speed" in j else -1.0
        self.projection_distance = float(j.get("projection_distance", 0.05))
        self.radius = float(j.get("radius", 0.0))
        self.body_offset = float(j.get("body_offset", 0.0))
        if "clearance_radius" not in j:
            raise PlanError("at %s: no \"clearance_radius\": the plan was written by an older ltl2cbf; compile it "
                            "again" % path)
        self.clearance_radius = float(j["clearance_radius"])
        if not (self.projection_distance > 0 and self.radius >= 0 and self.clearance_radius >= 0
                and all(math.isfinite(v) for v in self.start + [self.heading, self.max_speed])):
            raise PlanError("at %s: a size is out of range" % path)


class _Literal:
    __slots__ = ("proposition", "sense", "implied")

    def __init__(self, proposition, sense, implied=False):
        self.proposition, self.sense, self.implied = proposition, sense, implied


class _Problem:
    def __init__(self, j, prop_index, agent_index, path):
        def literals(items, where):
            out = []
            for k, f in enumerate(items):
                if f["proposition"] not in prop_index:
                    raise PlanError("at %s/%s/%d: unknown proposition %r" % (path, where, k, f["proposition"]))
                out.append(_Literal(prop_index[f["proposition"]], 1 if f["sense"] == "true" else -1,
                                    bool(f.get("implied", False))))
            return out
        self.goal = literals(j["goal"], "goal")
        self.safe = literals(j["safe"], "safe")
        self.reach_rate = float(j["reach_rate"])
        self.time_bound = float(j["time_bound"]["composite"])
        self.routes = []
        for r in j["routes"]:
            self.routes.append((agent_index[r["agent"]], bool(r["required"]),
                                np.array(r["waypoints"], float).reshape(-1, 2)))


class PortableExecutor:
    """Runs a plan file: the runtime's executor, in numpy."""

    @classmethod
    def load(cls, path, **kwargs):
        with open(path) as f:
            return cls(json.load(f), **kwargs)

    def __init__(self, plan, stall_time=10.0):
        """plan: the plan file's JSON (a dict, or its text). Raises PlanError when it cannot be run."""
        try:
            if isinstance(plan, str):
                plan = json.loads(plan)
            self._read(plan, stall_time)
        except PlanError:
            raise
        except (KeyError, TypeError, ValueError, IndexError, AttributeError, ZeroDivisionError) as e:
            raise PlanError("not a plan this executor can run (%s: %s); compile it again with ltl2cbf"
                            % (type(e).__name__, e)) from None

    def _read(self, plan, stall_time):
        if not isinstance(plan, dict) or plan.get("schema") != "ltl2cbf-plan":
            raise PlanError("at /schema: not an ltl2cbf plan file")
        if plan.get("version") != 4:
            raise PlanError("at /version: schema version %r is not supported (this file reads version 4)"
                            % plan.get("version"))
        m = plan["mission"]
        prm = m["parameters"]
        self.gamma, self.rho, self.alpha = float(prm["gamma"]), float(prm["rho"]), float(prm["alpha"])
        self.dt = float(prm["dt"])
        self.distance = prm["formulation"] == "distance"
        self.collision_margin = float(prm["collision_margin"])
        self.collisions = bool(prm["collisions"])
        self.stall_time = stall_time
        for name, ok in (("gamma", self.gamma > 0), ("rho", 0 <= self.rho < 1), ("alpha", self.alpha > 0),
                         ("dt", self.dt > 0), ("collision_margin", self.collision_margin >= 0)):
            if not ok:  # also NaN
                raise PlanError("at /mission/parameters/%s: out of range" % name)
        self.workspace = (float(m["workspace"]["x"][0]), float(m["workspace"]["x"][1]),
                          float(m["workspace"]["y"][0]), float(m["workspace"]["y"][1]))
        # What the runtime keeps (workspace, gaps between bodies, safety literals) it keeps this far inside, so that
        # neither the QP's tolerance nor rounding carries a body across (executor.hpp, as there).
        inset = 4 * QP_TOLERANCE * (4 + max([1.0] + [abs(v) for v in self.workspace]))
        xmin, xmax, ymin, ymax = self.workspace
        self.kept_workspace = (xmin + inset, xmax - inset, ymin + inset, ymax - inset)
        self.kept_collision_margin = self.collision_margin + inset
        self.inset_rate = inset / self.dt if self.dt > 0 else 0.0
        self.agents = [_Agent(a, "/mission/agents/%d" % k) for k, a in enumerate(m["agents"])]
        self.agent_names = [a.name for a in self.agents]
        agent_index = {a.name: k for k, a in enumerate(self.agents)}
        coordinates = [c for a in self.agents for c in (a.name + ".x", a.name + ".y")]
        self.regions = {r["name"]: _Region(r, prm["formulation"], "/mission/regions/%d" % k)
                        for k, r in enumerate(m["regions"])}
        self.constraints = {c["name"]: _Constraint(c, coordinates, "/mission/constraints/%d" % k)
                            for k, c in enumerate(m["constraints"])}
        self.propositions = list(plan["propositions"])
        prop_index = {p: k for k, p in enumerate(self.propositions)}
        # Each proposition: (agent, region) or a constraint.
        self.prop_agent, self.prop_region, self.prop_constraint = [], [], []
        for k, p in enumerate(self.propositions):
            agent, dot, region = p.partition(".")
            if dot:
                if agent not in agent_index or region not in self.regions:
                    raise PlanError("at /propositions/%d: unknown agent or region in %r" % (k, p))
                self.prop_agent.append(agent_index[agent])
                self.prop_region.append(self.regions[region])
                self.prop_constraint.append(None)
            else:
                if p not in self.constraints:
                    raise PlanError("at /propositions/%d: unknown constraint %r" % (k, p))
                self.prop_agent.append(-1)
                self.prop_region.append(None)
                self.prop_constraint.append(self.constraints[p])
        self.problems = []
        self.visit_level = [0.0] * len(self.propositions)
        self.avoid_level = [0.0] * len(self.propositions)
        self.waypoint_tolerance = 0.0
        for part in ("prefix", "cycle"):
            for k, j in enumerate(plan["problems"][part]):
                self.problems.append(_Problem(j, prop_index, agent_index, "/problems/%s/%d" % (part, k)))
                self.waypoint_tolerance = float(j["waypoint_tolerance"])
                for f in j["goal"] + j["safe"]:
                    i = prop_index[f["proposition"]]
                    if "visit_level" in f:
                        self.visit_level[i] = float(f["visit_level"])
                    if "avoid_level" in f:
                        self.avoid_level[i] = float(f["avoid_level"])
        if not self.problems:
            raise PlanError("at /problems: the plan has no problem")
        self.first_cycle_problem = len(plan["problems"]["prefix"])
        na = len(self.agents)
        self.n = 2 * na
        self.speed = np.zeros(na)
        self.wobble = np.zeros(na)
        self.reach = np.zeros(na)
        for a, ag in enumerate(self.agents):
            v = ag.max_speed if ag.max_speed > 0 else 0.0
            if ag.unicycle:
                k = 0.5 * BASE_LENGTH / ag.projection_distance
                widest = max(MAX_LINEAR, MAX_LINEAR / k)
                v = v if 0 < v < widest else widest
                self.wobble[a] = 0.55 * v * v * self.dt * self.dt / ag.projection_distance
            self.speed[a] = v
            self.reach[a] = v * self.dt + self.wobble[a]
        pairs = na * (na - 1) // 2
        self.max_collision_rows = min(pairs, 8 * na)
        self.headings = np.zeros(na)
        self.headings_known = False
        self.reset()

    # --- State ---------------------------------------------------------------------------------
    def reset(self):
        """Back to the first problem."""
        for a in range(len(self.agents)):
            if not self.speed[a] > 0:
                self.reach[a] = 2 * self.gamma * self.dt
        self.problem = 0
        self.cycles_completed = 0
        self.time_in_problem = 0.0
        self.best_progress = -1e300
        self.last_progress_time = 0.0
        self._enter_problem()

    def initial_poses(self):
        """3×N start poses, for rps's initial_conditions."""
        return np.array([[a.start[0] for a in self.agents], [a.start[1] for a in self.agents],
                         [a.heading if a.unicycle else 0.0 for a in self.agents]])

    def _enter_problem(self):
        na = len(self.agents)
        self.route_of = [-1] * na
        self.waypoint = [0] * na
        for k, r in enumerate(self.problems[self.problem].routes):
            self.route_of[r[0]] = k

    def _route(self, a):
        k = self.route_of[a]
        return None if k < 0 else self.problems[self.problem].routes[k]

    def _routing(self, a):
        r = self._route(a)
        return r if r is not None and self.waypoint[a] < len(r[2]) else None

    # --- Barrier functions -----------------------------------------------------------------------
    def value(self, i, x):
        if self.prop_agent[i] >= 0:
            a = self.prop_agent[i]
            return self.prop_region[i].value((x[2 * a], x[2 * a + 1]))
        return self.prop_constraint[i].evaluate(x)[0]

    def _gradient(self, i, x):
        g = np.zeros(self.n)
        if self.prop_agent[i] >= 0:
            a = self.prop_agent[i]
            g[2 * a], g[2 * a + 1] = self.prop_region[i].gradient((x[2 * a], x[2 * a + 1]))
        else:
            g = self.prop_constraint[i].evaluate(x)[1]
        return g

    def _literal(self, l, x):
        h = self.value(l.proposition, x)
        return h if l.sense > 0 else self.avoid_level[l.proposition] - h

    def _target(self, l):
        return 0.0 if l.sense < 0 else self.visit_level[l.proposition]

    def _is_region(self, i):
        return self.prop_agent[i] >= 0

    def _in_composite(self, l):
        return l.sense > 0 and self._is_region(l.proposition)

    def _has_row(self, l):
        if l.implied:
            return False
        if not self._is_region(l.proposition):
            return True
        r = self._routing(self.prop_agent[l.proposition])
        return r is None or not r[1]

    def _literal_gradient(self, l, x, break_symmetry=False):
        g = self._gradient(l.proposition, x)
        if l.sense < 0:
            g = -g
        if break_symmetry and not (g @ g) > 0 and self._is_region(l.proposition):
            g[2 * self.prop_agent[l.proposition]] = 1.0
        wobble = 0.0
        for a in range(len(self.agents)):
            if self.wobble[a] > 0:
                wobble += math.hypot(g[2 * a], g[2 * a + 1]) * self.wobble[a]
        return g, wobble

    def _sampled_margin(self, l, x):
        i = l.proposition
        if self._is_region(i):
            a = self.prop_agent[i]
            return self.prop_region[i].sampled_margin(l.sense > 0, (x[2 * a], x[2 * a + 1]), self.reach[a])
        return self.prop_constraint[i].sampled_margin(self.reach.max())

    def _kappa(self, l):
        if l < 0:
            return -self.gamma * (-l) ** self.rho
        return min(self.gamma * l ** self.rho, l / self.dt)

    @staticmethod
    def _distance_to(x, a, w):
        return math.hypot(w[0] - x[2 * a], w[1] - x[2 * a + 1])

    # --- Problems and waypoints --------------------------------------------------------------------
    def _goal_reached(self, x):
        return all(self._literal(l, x) >= self._target(l) for l in self.problems[self.problem].goal)

    def _advance(self):
        self.problem += 1
        if self.problem == len(self.problems):
            self.problem = self.first_cycle_problem
            self.cycles_completed += 1
        self.time_in_problem = 0.0
        self.best_progress = -1e300
        self.last_progress_time = 0.0
        self._enter_problem()

    def _occupied(self, x, a, w, tol):
        mine = self._distance_to(x, a, w)
        for b in range(len(self.agents)):
            if b == a:
                continue
            gap = self.agents[a].clearance_radius + self.agents[b].clearance_radius + self.kept_collision_margin
            if self._distance_to(x, b, w) < gap and mine <= gap + tol:
                return True
        return False

    def _update_waypoints(self, x):
        tol = self.waypoint_tolerance
        for a in range(len(self.agents)):
            r = self._route(a)
            if r is None:
                continue
            before = self.waypoint[a]
            pts = r[2]
            while self.waypoint[a] < len(pts) and (self._distance_to(x, a, pts[self.waypoint[a]]) <= tol or
                                                   self._occupied(x, a, pts[self.waypoint[a]], tol)):
                self.waypoint[a] += 1
            if self.waypoint[a] != before:
                self.best_progress = -1e300

    def _progress(self, x):
        p = self.problems[self.problem]
        total = 0.0
        for l in p.goal:
            if not self._has_row(l):
                continue
            v = self._literal(l, x)
            if self._in_composite(l):
                total += self.alpha * v
            else:
                gap = v - self._target(l)
                total += gap if gap < 0 else 0.0
        for a in range(len(self.agents)):
            r = self._routing(a)
            if r is None or not r[1]:
                continue
            pts = r[2]
            ahead = self._distance_to(x, a, pts[self.waypoint[a]])
            for k in range(self.waypoint[a] + 1, len(pts)):
                ahead += math.hypot(pts[k][0] - pts[k - 1][0], pts[k][1] - pts[k - 1][1])
            total -= self.alpha * ahead
        return total

    # --- Rows: (coefficients over u, bound, priority level) -------------------------------------------
    def _finish(self, rows, a, bound, level, extra=0.0):
        """Appends the row a·u ≥ bound normalised, its bound then raised by `extra`."""
        norm = math.sqrt(a @ a)
        if not norm > 0:
            if not bound > 0:
                return  # 0 ≥ bound always holds
            rows.append((a, bound + extra, level))
        else:
            rows.append((a / norm, bound / norm + extra, level))

    def _reach_rows(self, x, rows):
        p = self.problems[self.problem]
        composite, lowest = None, 1e300
        for l in p.goal:
            if not self._in_composite(l) or not self._has_row(l):
                continue
            if composite is None:
                composite = np.zeros(self.n)
            g, _ = self._literal_gradient(l, x)
            composite += self.alpha * g
            lowest = min(lowest, self._literal(l, x) - self._target(l))
        for a in range(len(self.agents)):
            r = self._routing(a)
            if r is None or not r[1]:
                continue
            if composite is None:
                composite = np.zeros(self.n)
            w = r[2][self.waypoint[a]]
            d = self._distance_to(x, a, w)
            composite[2 * a] += self.alpha * (w[0] - x[2 * a]) / d
            composite[2 * a + 1] += self.alpha * (w[1] - x[2 * a + 1]) / d
            lowest = min(lowest, self.waypoint_tolerance - d)
        if composite is not None:
            sign = 1.0 if lowest > 0 else (-1.0 if lowest < 0 else 0.0)
            self._finish(rows, composite, -p.reach_rate * sign, 3)
        for l in p.goal:
            if self._in_composite(l) or not self._has_row(l):
                continue
            g, _ = self._literal_gradient(l, x, True)
            gap = self._literal(l, x) - self._target(l)
            bound = self.gamma * (-gap) ** self.rho if gap < 0 else -self._kappa(gap)
            if gap < 0 and bound > p.reach_rate:
                bound = p.reach_rate
            self._finish(rows, g, bound, 3)

    def _invariance_rows(self, x, rows):
        for l in self.problems[self.problem].safe:
            body = l.sense < 0 and self._is_region(l.proposition)
            g, wobble = self._literal_gradient(l, x)
            c = self._sampled_margin(l, x)
            self._finish(rows, g, -self._kappa(self._literal(l, x)) + (c + wobble) / self.dt, 1 if body else 2,
                         self.inset_rate)

    def _workspace_rows(self, x, rows):
        xmin, xmax, ymin, ymax = self.kept_workspace
        for a, ag in enumerate(self.agents):
            R = ag.clearance_radius
            for side, (c, sgn, bound) in enumerate(((2 * a, 1.0, xmin + R), (2 * a, -1.0, xmax - R),
                                                    (2 * a + 1, 1.0, ymin + R), (2 * a + 1, -1.0, ymax - R))):
                g = np.zeros(self.n)
                g[c] = sgn
                self._finish(rows, g, -self._kappa(sgn * (x[c] - bound)) + self.wobble[a] / self.dt, 1)

    def _collision_rows(self, x, rows):
        if not self.collisions:
            return
        count, na = 0, len(self.agents)
        for i in range(na):
            for j in range(i + 1, na):
                dx, dy = x[2 * i] - x[2 * j], x[2 * i + 1] - x[2 * j + 1]
                d = math.sqrt(dx * dx + dy * dy)
                l = d - (self.agents[i].clearance_radius + self.agents[j].clearance_radius + self.kept_collision_margin)
                V = self.speed[i] + self.speed[j]
                if self.speed[i] > 0 and self.speed[j] > 0:
                    if self.rho > 0:
                        finite = (V / self.gamma) ** (1 / self.rho)
                    else:
                        finite = 1e300 if V >= self.gamma else 0.0
                    if l > 2 * max(finite, V * self.dt) + self.reach[i] + self.reach[j]:
                        continue
                if count >= self.max_collision_rows:
                    return
                count += 1
                nx, ny = (dx / d, dy / d) if d > 0 else (1.0, 0.0)
                g = np.zeros(self.n)
                g[2 * i], g[2 * i + 1], g[2 * j], g[2 * j + 1] = nx, ny, -nx, -ny
                self._finish(rows, g, -self._kappa(l) + (self.wobble[i] + self.wobble[j]) / self.dt, 1)

    def _speed_rows(self, rows):
        for a, ag in enumerate(self.agents):
            octagon = ag.max_speed if ag.max_speed > 0 else 0.0
            if ag.unicycle:
                w, k = MAX_LINEAR * (1 - 1e-9), 0.5 * BASE_LENGTH / ag.projection_distance
                if self.headings_known:
                    c, s = math.cos(self.headings[a]), math.sin(self.headings[a])
                    for q in range(4):
                        s1, s2 = (-1.0 if q & 1 else 1.0), (-k if q & 2 else k)
                        g = np.zeros(self.n)
                        g[2 * a], g[2 * a + 1] = -(s1 * c - s2 * s), -(s1 * s + s2 * c)
                        self._finish(rows, g, -w, 0)
                    if octagon >= w:
                        octagon = 0.0
                else:
                    disc = w / math.sqrt(1 + k * k)
                    octagon = octagon if 0 < octagon < disc else disc
            if not octagon > 0:
                continue
            for q in range(8):
                t = QUARTER_PI * q
                g = np.zeros(self.n)
                g[2 * a], g[2 * a + 1] = -math.cos(t), -math.sin(t)
                self._finish(rows, g, -octagon * COS_PI_8, 0)

    def _default_nominal(self, x):
        f = np.zeros(self.n)
        if not self.distance:
            return f
        for l in self.problems[self.problem].goal:
            if not self._is_region(l.proposition) or not self._has_row(l) or self._literal(l, x) >= self._target(l):
                continue
            g, _ = self._literal_gradient(l, x, True)
            a = self.prop_agent[l.proposition]
            norm = math.hypot(g[2 * a], g[2 * a + 1])
            if norm > 0:
                f[2 * a:2 * a + 2] += g[2 * a:2 * a + 2] / norm
        for a in range(len(self.agents)):
            v = self.speed[a] if self.speed[a] > 0 else self.gamma
            r = self._routing(a)
            if r is not None:
                w = r[2][self.waypoint[a]]
                d = self._distance_to(x, a, w)
                speed = min(d / self.dt, v)
                f[2 * a] = (w[0] - x[2 * a]) / d * speed
                f[2 * a + 1] = (w[1] - x[2 * a + 1]) / d * speed
                continue
            norm = math.hypot(f[2 * a], f[2 * a + 1])
            if norm > 0:
                f[2 * a:2 * a + 2] *= v / norm
        self._keep_right(x, f)
        return f

    def _keep_right(self, x, f):
        if not self.collisions:
            return
        for a in range(len(self.agents)):
            fx, fy = f[2 * a], f[2 * a + 1]
            if not math.sqrt(fx * fx + fy * fy) > 0:
                continue
            turn = 0.0
            for b in range(len(self.agents)):
                if b == a:
                    continue
                dx, dy = x[2 * b] - x[2 * a], x[2 * b + 1] - x[2 * a + 1]
                if dx * fx + dy * fy <= 0:
                    continue
                R = self.agents[a].clearance_radius + self.agents[b].clearance_radius + self.kept_collision_margin
                span, gap = 2 * R + 0.1, math.sqrt(dx * dx + dy * dy) - R
                if gap >= span:
                    continue
                turn = max(turn, QUARTER_PI * (1 - (gap if gap > 0 else 0.0) / span))
            if turn > 0:
                c, s = math.cos(turn), math.sin(turn)
                f[2 * a], f[2 * a + 1] = c * fx + s * fy, -s * fx + c * fy

    # --- Steps ---------------------------------------------------------------------------------------
    def step(self, points, u_nom=None):
        """One control period at the controlled points (2×N): returns (u 2×N, status)."""
        x = self._columns(points, 2, "points")
        nominal = None if u_nom is None else self._columns(u_nom, 2, "u_nom")
        self.headings_known = False
        u, status = self._step_points(x, nominal)
        return u.reshape(-1, 2).T.copy(), status

    def step_unicycle(self, poses):
        """One control period from poses (3×N, as rps's get_poses()): returns
        (dxu 2×N, status): (v, ω) per unicycle within the wheel limits, (u_x, u_y)
        per single integrator."""
        p = self._columns(poses, 3, "poses").reshape(-1, 3)
        if not np.all(np.isfinite(p)):  # (math.cos of an infinite heading raises)
            return np.zeros((2, len(self.agents))), Status.INVALID_INPUT
        x = np.zeros(self.n)
        for a, ag in enumerate(self.agents):
            th = p[a, 2]
            l = ag.projection_distance if ag.unicycle else 0.0
            self.headings[a] = th
            x[2 * a] = p[a, 0] + l * math.cos(th)
            x[2 * a + 1] = p[a, 1] + l * math.sin(th)
        self.headings_known = True
        u, status = self._step_points(x, None)
        dxu = np.zeros((2, len(self.agents)))
        for a, ag in enumerate(self.agents):
            ux, uy = u[2 * a], u[2 * a + 1]
            if not ag.unicycle:
                dxu[:, a] = ux, uy
                continue
            c, s = math.cos(self.headings[a]), math.sin(self.headings[a])
            v, w = c * ux + s * uy, (-s * ux + c * uy) / ag.projection_distance
            wheel = (abs(v) + abs(w) * 0.5 * BASE_LENGTH) / WHEEL_RADIUS
            if wheel > MAX_WHEEL:
                v *= MAX_WHEEL / wheel
                w *= MAX_WHEEL / wheel
            dxu[:, a] = v, w
        return dxu, status

    def _columns(self, a, rows, what):
        a = np.asarray(a, dtype=float)
        if a.shape != (rows, len(self.agents)):
            raise ValueError("%s must be a %d×%d array (one column per agent), not of shape %s"
                             % (what, rows, len(self.agents), a.shape))
        return a.T.reshape(-1).copy()

    def _step_points(self, x, u_nom):
        n = self.n
        if not np.all(np.isfinite(x)) or (u_nom is not None and not np.all(np.isfinite(u_nom))):
            return np.zeros(n), Status.INVALID_INPUT
        status = Status.TRACKING
        for _ in range(len(self.problems)):
            if not self._goal_reached(x):
                break
            self._advance()
            status = Status.SWITCHED
        self.time_in_problem += self.dt
        self._update_waypoints(x)
        rows = []
        self._reach_rows(x, rows)
        self._invariance_rows(x, rows)
        self._workspace_rows(x, rows)
        self._collision_rows(x, rows)
        self._speed_rows(rows)
        A = np.zeros((len(rows), n + 3))
        b = np.zeros(len(rows))
        level = np.zeros(len(rows), dtype=int)
        for r, (g, bound, lv) in enumerate(rows):
            A[r, :n], b[r], level[r] = g, bound, lv
        if not (np.all(np.isfinite(A)) and np.all(np.isfinite(b))):
            return np.zeros(n), Status.INVALID_INPUT
        f = np.zeros(n + 3)
        f[:n] = -(u_nom if u_nom is not None else self._default_nominal(x))
        z, solved, levels = None, False, 0
        while True:
            for k in range(3):
                A[:, n + k] = np.where((k < levels) & (level == 3 - k), SLACK_WEIGHTS[k], 0.0)
            z, solved = solve_identity_qp(A, b, f)
            if solved or levels == 3:
                break
            levels += 1
        if not solved:
            return np.zeros(n), Status.SAFETY_INFEASIBLE
        u = z[:n].copy()
        for a in range(len(self.agents)):
            if not self.speed[a] > 0:
                v = math.hypot(u[2 * a], u[2 * a + 1])
                self.reach[a] = 2 * max(v, self.gamma) * self.dt
        if levels >= 2:
            status = Status.SAFETY_RELAXED
        elif levels == 1 and status == Status.TRACKING:
            status = Status.REACH_RELAXED
        now = self._progress(x)
        if now > self.best_progress + 1e-9:
            self.best_progress = now
            self.last_progress_time = self.time_in_problem
        elif (self.problems[self.problem].goal and self.time_in_problem - self.last_progress_time > self.stall_time
              and status not in (Status.SWITCHED, Status.SAFETY_RELAXED)):
            status = Status.STALLED
        return u, status
