#include "ltl2cbf/plan/routes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/barrier/region_barrier.hpp"
#include "ltl2cbf/barrier/state_layout.hpp"
#include "ltl2cbf/geometry/openings.hpp"
#include "ltl2cbf/geometry/route.hpp"
#include "ltl2cbf/plan/time_bounds.hpp"
#include "ltl2cbf/support/number_text.hpp"
#include "ltl2cbf_rt/identity_qp.hpp"
#include "ltl2cbf_rt/plan_types.hpp"

namespace ltl2cbf::plan {

using geometry::Realizability;
using geometry::Rings;
using mission::Mission;
using mission::Region;
using mission::Vec2;

double Route::length() const { return geometry::route_length(start, waypoints); }

double waypoint_tolerance(const Mission& m) { return 0.5 * m.params.route_clearance; }

namespace {

double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

bool smooth(const Region& r) {
  return r.shape == Region::Shape::Circle || r.shape == Region::Shape::Ellipse || r.shape == Region::Shape::HalfPlane;
}

/// One agent's region literals in a problem, as realizability slot sets.
struct AgentLiterals {
  Bits goal_pos, goal_neg, safe_pos, safe_neg;
  bool smooth_goals = true;
  bool has_goals() const { return goal_pos.any() || goal_neg.any(); }
};

AgentLiterals literals_of(const Mission& m, Realizability& real, const ReachProblem& p, int agent) {
  AgentLiterals out;
  auto add = [&](const Letter& letter, bool goal) {
    for (const Literal& l : letter.literals()) {
      const auto& prop = m.propositions[l.proposition];
      if (!prop.is_region() || prop.agent != agent) continue;
      if (goal && (l.positive ? p.implied.requires_true(l.proposition) : p.implied.requires_false(l.proposition)))
        continue;
      const int slot = real.slot_of(static_cast<std::size_t>(prop.region));
      if (slot < 0) continue;
      (goal ? (l.positive ? out.goal_pos : out.goal_neg) : (l.positive ? out.safe_pos : out.safe_neg))
          .set(static_cast<std::size_t>(slot));
      if (goal && !smooth(m.regions[static_cast<std::size_t>(prop.region)])) out.smooth_goals = false;
    }
  };
  add(p.goal, true);
  add(p.safe, false);
  return out;
}

/// Goal literals "leave O" that "enter A" (the same agent's) implies.
Letter implied_goals(const Mission& m, Realizability& real, const ReachProblem& p) {
  std::vector<Literal> implied;
  for (const Literal& l : p.goal.literals()) {
    const auto& prop = m.propositions[l.proposition];
    if (l.positive || !prop.is_region()) continue;
    Bits visit;
    for (const Literal& k : p.goal.literals()) {
      const auto& q = m.propositions[k.proposition];
      if (k.positive && q.is_region() && q.agent == prop.agent)
        visit.set(static_cast<std::size_t>(real.slot_of(static_cast<std::size_t>(q.region))));
    }
    const int slot = real.slot_of(static_cast<std::size_t>(prop.region));
    if (visit.any() && slot >= 0 && real.visit_implies_outside(prop.agent, visit, static_cast<std::size_t>(slot)))
      implied.push_back(l);
  }
  return Letter::of(implied);
}

Rings square(Vec2 c, double half) {
  return {{{c.x - half, c.y - half}, {c.x + half, c.y - half}, {c.x + half, c.y + half}, {c.x - half, c.y + half}}};
}

bool has_constraint_literal(const Mission& m, const ReachProblem& p) {
  for (const auto* letter : {&p.goal, &p.safe})
    for (const Literal& l : letter->literals())
      if (!m.propositions[l.proposition].is_region()) return true;
  return false;
}

/// ", plus 0.031 m for the declared uncertainty" when the agent has a margin.
std::string uncertainty_text(const mission::Agent& a) {
  if (!(a.uncertainty_margin > 0)) return "";
  return ", plus " + short_text(a.uncertainty_margin, 3) + " m for the declared uncertainty";
}

std::string agent_goals_text(const Mission& m, const ReachProblem& p, int agent) {
  std::string s;
  for (const Literal& l : p.goal.literals()) {
    const auto& prop = m.propositions[l.proposition];
    if (!prop.is_region() || prop.agent != agent) continue;
    s += (s.empty() ? "" : " & ") + std::string(l.positive ? "" : "!") + prop.name;
  }
  return s;
}

/// Each agent deep inside its own literals' set (where it has any), else where it is.
std::vector<Vec2> witnesses(const Mission& m, Realizability& real, const Letter& letter, const std::vector<Vec2>& pos) {
  std::vector<Vec2> out = pos;
  for (std::size_t a = 0; a < m.agents.size(); ++a) {
    Bits inside, outside;
    for (const Literal& l : letter.literals()) {
      const auto& prop = m.propositions[l.proposition];
      if (!prop.is_region() || prop.agent != static_cast<int>(a)) continue;
      const int slot = real.slot_of(static_cast<std::size_t>(prop.region));
      if (slot >= 0) (l.positive ? inside : outside).set(static_cast<std::size_t>(slot));
    }
    if (inside.none() && outside.none()) continue;
    if (const auto w = real.witness(static_cast<int>(a), inside, outside)) out[a] = *w;
  }
  return out;
}

class RoutePlanner {
 public:
  RoutePlanner(const Mission& m, Realizability& real, const SourceBuffer& source, Diagnostics& diag,
               NavigationBudget& budget)
      : m_(m), real_(real), source_(source), diag_(diag), budget_(budget) {}

  /// Plans problem `p` (number `index`, for messages) from `pos`, which it
  /// moves to where the problem leaves the agents.
  void plan(ReachProblem& p, std::size_t index, std::vector<Vec2>& pos) {
    p.routes.clear();
    p.implied = implied_goals(m_, real_, p);
    const double tol = waypoint_tolerance(m_);
    std::vector<Vec2> before = pos;
    p.shortest_time = 0;

    for (std::size_t a = 0; a < m_.agents.size(); ++a) {
      const int ag = static_cast<int>(a);
      const AgentLiterals l = literals_of(m_, real_, p, ag);
      if (!l.has_goals()) continue;
      const auto [best, entry] = shortest_time(ag, pos[a], l);
      p.shortest_time = std::max(p.shortest_time, best);
      if (!m_.params.plans_routes()) {  // only where the agent will be
        pos[a] = entry;
        continue;
      }
      const auto r = find_route(ag, pos[a], l, std::nullopt);
      if (!r && !too_complex_ && explain_closed_passage(p, index, ag, pos[a], l)) continue;
      if (!r) {
        warn(m_.formula_range, "no route found for " + m_.agents[a].name + " to " + agent_goals_text(m_, p, ag) +
                                   " in problem R" + std::to_string(index + 1) + " from (" + short_text(pos[a].x, 3) +
                                   ", " + short_text(pos[a].y, 3) + ")" +
                                   (too_complex_ ? " (its free space has more than " + std::to_string(kMaxRouteNodes) +
                                                       " corners, or the route search's budget is spent)"
                                                 : "") +
                                   ": it heads straight for its goal");
        continue;
      }
      if (r->empty()) continue;  // already there
      if (r->size() > 1 || !l.smooth_goals) p.routes.push_back({static_cast<std::uint32_t>(a), true, pos[a], *r});
      pos[a] = r->back();
    }
    drop_routes_that_break_constraints(p, before);
    if (has_constraint_literal(m_, p)) {
      // With the routes' margins, else at the runtime's own levels (tight).
      const std::vector<Vec2> inside = witnesses(m_, real_, p.to, pos);
      std::optional<std::vector<Vec2>> q;
      for (const ConfigurationMargins margins : {ConfigurationMargins{tol, m_.params.route_clearance, 1e-2},
                                                 ConfigurationMargins{0, 0, barrier::kConstraintVisitLevel}})
        for (const std::vector<Vec2>* from : {static_cast<const std::vector<Vec2>*>(nullptr), &inside})
          if (!q) q = joint_configuration(m_, p.goal, p.safe, pos, margins, from, &budget_.sqp_iterations);
      if (!q && (m_.agents.size() > budget_.max_agents || budget_.sqp_iterations <= 0)) {
        warn(constraint_range(p), "problem R" + std::to_string(index + 1) +
                                      "'s coupled constraints were not checked: the team has more than " +
                                      std::to_string(budget_.max_agents) +
                                      " agents or the configuration search's budget is spent");
      } else if (!q) {
        unproven_.insert(index);
        const SourceRange at = constraint_range(p);
        warn(at, "no positions were found where problem R" + std::to_string(index + 1) +
                     "'s goals hold together with its constraints: not proven reachable (nor refuted); the robots "
                     "may stall there");
      } else {
        for (std::size_t a = 0; a < m_.agents.size(); ++a) {
          if (dist((*q)[a], pos[a]) <= tol) continue;
          if (!m_.params.plans_routes()) {
            pos[a] = (*q)[a];
            continue;
          }
          const int ag = static_cast<int>(a);
          const AgentLiterals l = literals_of(m_, real_, p, ag);
          const auto r = find_route(ag, before[a], l, (*q)[a]);
          if (!r) continue;
          std::erase_if(p.routes, [&](const Route& x) { return x.agent == a; });
          if (!r->empty()) p.routes.push_back({static_cast<std::uint32_t>(a), l.has_goals(), before[a], *r});
          pos[a] = (*q)[a];
        }
      }
    }
    std::sort(p.routes.begin(), p.routes.end(), [](const Route& x, const Route& y) { return x.agent < y.agent; });
  }

  std::size_t unproven() const { return unproven_.size(); }

 private:
  // The sets and routes, memoised: the cycle is planned twice (and its first
  // pass once more), mostly from the same positions.
  const Rings& polygons(int agent, const Bits& visit, const Bits& stay, const Bits& outside, double extra) {
    const auto key = std::make_tuple(agent, visit, stay, outside, extra);
    auto it = polygons_.find(key);
    if (it == polygons_.end())
      it = polygons_.emplace(key, real_.polygons(agent, visit, stay, outside, extra, kRouteSegments)).first;
    return it->second;
  }
  // Curved regions at 16 sides for routes (circumscribed where avoided: 2 % of
  // a radius more than the region), and a budget on the visibility graph.
  static constexpr int kRouteSegments = 16;
  static constexpr std::size_t kMaxRouteNodes = 1024;
  std::optional<std::vector<Vec2>> route(int agent, Vec2 start, const Rings& free, const Rings& target,
                                         const std::tuple<Bits, Bits, Bits, Bits, double, double, double>& what) {
    const auto key = std::make_tuple(agent, start.x, start.y, what);
    auto it = routes_.find(key);
    if (it == routes_.end()) {
      std::optional<std::vector<Vec2>> found;
      const double nodes = static_cast<double>(geometry::route_nodes(free)) + 1;
      if (nodes <= kMaxRouteNodes && nodes * nodes <= budget_.route_pairs) {
        budget_.route_pairs -= nodes * nodes;
        found = geometry::shortest_route(free, start, target);
      } else {
        too_complex_ = true;
      }
      it = routes_.emplace(key, std::move(found)).first;
    }
    return it->second;
  }

  /// The route from `start` into the agent's goal set (or to `to` when given),
  /// with the clearance halved and then dropped when the full one leaves no path.
  std::optional<std::vector<Vec2>> find_route(int agent, Vec2 start, const AgentLiterals& l, std::optional<Vec2> to) {
    const double tol = waypoint_tolerance(m_);
    for (double scale : {1.0, 0.5, 0.0}) {
      const double clearance = m_.params.route_clearance * scale;
      const Rings& free = polygons(agent, {}, l.safe_pos, l.safe_neg, clearance);
      if (free.empty()) continue;
      Rings square_target;
      if (to) {
        if (!geometry::contains(free, *to, 1e-7)) continue;
        square_target = square(*to, 0.25 * tol);
      }
      const double depth = std::max(clearance, tol * scale);
      const Rings& target =
          to ? square_target : polygons(agent, l.goal_pos, l.safe_pos, l.safe_neg | l.goal_neg, depth);
      if (target.empty()) continue;
      const auto what = std::make_tuple(l.goal_pos, l.goal_neg, l.safe_pos, l.safe_neg, clearance, to ? to->x : -1e300,
                                        to ? to->y : depth);
      if (auto r = route(agent, start, free, target, what)) return r;
    }
    return std::nullopt;
  }

  // The reference the mission time is measured against: no clearance beyond
  // the body, at the agent's speed limit; and the point where it enters the goal.
  std::pair<double, Vec2> shortest_time(int agent, Vec2 start, const AgentLiterals& l) {
    const Rings& free = polygons(agent, {}, l.safe_pos, l.safe_neg, 0);
    const Rings& target = polygons(agent, l.goal_pos, l.safe_pos, l.safe_neg | l.goal_neg, 0);
    const auto r = route(agent, start, free, target,
                         std::make_tuple(l.goal_pos, l.goal_neg, l.safe_pos, l.safe_neg, 0.0, 0.0, -1.0));
    if (!r) return {0.0, start};
    const auto& a = m_.agents[static_cast<std::size_t>(agent)];
    const double wheels = rt::UnicycleLimits{}.max_linear;  // a GRITSbot's fastest straight line
    double v = a.max_speed ? *a.max_speed : (a.dynamics == mission::Dynamics::Unicycle ? wheels : m_.params.gamma);
    if (a.dynamics == mission::Dynamics::Unicycle) v = std::min(v, wheels);
    return {geometry::route_length(start, *r) / v, r->empty() ? start : r->back()};
  }

  // Routes are planned one agent at a time; a constraint that couples agents
  // (a link) may not survive their going around different sides of an
  // obstacle. Run the routes together at the agents' speeds (every agent
  // moving at once, sampled every 2 cm of the fastest) and drop the routes of
  // the agents of a constraint literal that fails on the way: they approach
  // directly, as the composite row lets the team trade.
  void drop_routes_that_break_constraints(ReachProblem& p, const std::vector<Vec2>& start) {
    if (p.routes.empty()) return;
    const std::size_t N = m_.agents.size();
    std::vector<double> speed(N, 1.0);
    for (std::size_t a = 0; a < N; ++a) {
      const double v = isotropic_speed(m_, a);
      speed[a] = v > 0 ? v : m_.params.gamma;
    }
    double horizon = 0;
    for (const Route& r : p.routes) horizon = std::max(horizon, r.length() / speed[r.agent]);
    const double step = 0.02 / *std::max_element(speed.begin(), speed.end());
    std::vector<double> x(2 * N);
    for (const auto* letter : {&p.goal, &p.safe})
      for (const Literal& l : letter->literals()) {
        const auto& prop = m_.propositions[l.proposition];
        if (prop.is_region()) continue;
        const auto& c = m_.constraints[static_cast<std::size_t>(prop.constraint)];
        bool broken = false;
        for (double t = 0; t <= horizon + step && !broken; t += step) {
          for (std::size_t a = 0; a < N; ++a) {
            Vec2 q = start[a];
            for (const Route& r : p.routes)
              if (r.agent == a) q = along(r, speed[a] * t);
            x[2 * a] = q.x;
            x[2 * a + 1] = q.y;
          }
          const double h = c.h.evaluate(x);
          broken = l.positive ? h < 0 : h >= 0;
        }
        if (!broken || letter == &p.goal) continue;
        std::erase_if(p.routes, [&](const Route& r) {
          return c.h.depends_on(static_cast<int>(2 * r.agent)) || c.h.depends_on(static_cast<int>(2 * r.agent + 1));
        });
      }
  }
  static Vec2 along(const Route& r, double s) {
    Vec2 at = r.start;
    for (Vec2 w : r.waypoints) {
      const double d = dist(at, w);
      if (s <= d) return {at.x + (w.x - at.x) * s / d, at.y + (w.y - at.y) * s / d};
      s -= d;
      at = w;
    }
    return at;
  }

  SourceRange constraint_range(const ReachProblem& p) const {
    for (const auto* letter : {&p.goal, &p.safe})
      for (const Literal& l : letter->literals()) {
        const auto& prop = m_.propositions[l.proposition];
        if (!prop.is_region()) return m_.constraints[static_cast<std::size_t>(prop.constraint)].range;
      }
    return m_.formula_range;
  }
  /// When no route exists even without clearance and an opening narrower
  /// than the body closes the way, says so, naming the opening (a warning
  /// with a note at each region that closes it); false if none was found.
  bool explain_closed_passage(const ReachProblem& p, std::size_t index, int agent, Vec2 from, const AgentLiterals& l) {
    std::vector<std::size_t> obstacles;
    l.safe_neg.for_each([&](std::size_t slot) { obstacles.push_back(real_.region_of_slot(slot)); });
    Vec2 aim = from;
    if (l.goal_pos.any()) {
      const auto outline =
          barrier::outline(m_.regions[real_.region_of_slot(l.goal_pos.members().front())], m_.workspace);
      aim = Vec2{0, 0};
      for (const Vec2 v : outline)
        aim =
            Vec2{aim.x + v.x / static_cast<double>(outline.size()), aim.y + v.y / static_cast<double>(outline.size())};
    }
    const auto& ag = m_.agents[static_cast<std::size_t>(agent)];
    const double body = 2 * ag.planning_radius();
    const auto opening = geometry::narrow_opening(m_, obstacles, body, from, aim);
    if (!opening) return false;
    auto name = [&](const geometry::Obstacle& o) {
      static const char* kSides[] = {"the workspace's side x = ", "the workspace's side x = ",
                                     "the workspace's side y = ", "the workspace's side y = "};
      if (o.kind == geometry::Obstacle::Kind::Region) return "region " + m_.regions[o.index].name;
      const auto& w = m_.workspace;
      const double v[] = {w.xmin, w.xmax, w.ymin, w.ymax};
      return kSides[o.index] + short_text(v[o.index], 4);
    };
    std::string message = "no route exists for " + ag.name + "'s body to " + agent_goals_text(m_, p, agent) +
                          " in problem R" + std::to_string(index + 1) + " from (" + short_text(from.x, 3) + ", " +
                          short_text(from.y, 3) + "): the opening between " + name(opening->first) + " and " +
                          name(opening->second) + " near (" + short_text(opening->at.x, 3) + ", " +
                          short_text(opening->at.y, 3) + ") is " + short_text(opening->width, 3) +
                          " m wide, and the body needs " + short_text(body, 3) + " m (twice its clearance radius, " +
                          short_text(ag.clearance_radius(), 3) + " m" + uncertainty_text(ag) + "; " +
                          short_text(body + 2 * m_.params.route_clearance, 3) + " m with param route_clearance)";
    // The body alone would pass: the declared uncertainty closes the way, and
    // no run can keep its guarantee through it.
    const bool uncertainty_closes = opening->width >= 2 * ag.clearance_radius() && ag.uncertainty_margin > 0;
    message += uncertainty_closes ? ": the declared uncertainty leaves no room there (lower param position_error, "
                                    "heading_error, delay or disturbance)"
                                  : "; it heads straight for its goal and will stall there";
    if (!said_.insert(message).second) return true;
    if (uncertainty_closes)
      diag_.error(&source_, m_.formula_range, message);
    else
      diag_.warning(&source_, m_.formula_range, message);
    for (const auto& o : {opening->first, opening->second})
      if (o.kind == geometry::Obstacle::Kind::Region)
        diag_.note(&source_, m_.regions[o.index].range, "region " + m_.regions[o.index].name + " is declared here");
    return true;
  }

  void warn(SourceRange at, const std::string& message) {
    if (said_.insert(message).second) diag_.warning(&source_, at, message);
  }

  const Mission& m_;
  Realizability& real_;
  const SourceBuffer& source_;
  Diagnostics& diag_;
  NavigationBudget& budget_;
  std::set<std::string> said_;
  std::set<std::size_t> unproven_;  // problem indices
  bool too_complex_ = false;        // a free space had more corners than the route budget
  std::map<std::tuple<int, Bits, Bits, Bits, double>, Rings> polygons_;
  std::map<std::tuple<int, double, double, std::tuple<Bits, Bits, Bits, Bits, double, double, double>>,
           std::optional<std::vector<Vec2>>>
      routes_;
};

bool same_positions(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double tol) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (dist(a[i], b[i]) > tol) return false;
  return true;
}

}  // namespace

std::size_t add_routes(const Mission& m, Plan& plan, Realizability& real, const SourceBuffer& source, Diagnostics& diag,
                       NavigationBudget& budget) {
  std::vector<Vec2> pos;
  for (const auto& a : m.agents) pos.push_back(a.start);
  const bool routes = m.params.plans_routes();
  RoutePlanner planner(m, real, source, diag, budget);
  auto plan_all = [&](std::vector<ReachProblem>& problems, std::size_t first_index) {
    for (std::size_t j = 0; j < problems.size(); ++j) {
      planner.plan(problems[j], first_index + j, pos);
      if (!routes) problems[j].routes.clear();
    }
  };
  plan_all(plan.prefix_problems, 0);
  const std::vector<Vec2> entry = pos;
  std::vector<ReachProblem> first_pass = plan.cycle_problems;
  plan_all(first_pass, plan.prefix_problems.size());
  const std::vector<Vec2> after_first = pos;
  plan_all(plan.cycle_problems, plan.prefix_problems.size());
  if (routes && !same_positions(entry, after_first, waypoint_tolerance(m))) {
    // The first pass starts elsewhere: give it its own routes, as prefix.
    bool differ = false;
    for (std::size_t j = 0; j < first_pass.size(); ++j)
      differ = differ || first_pass[j].routes != plan.cycle_problems[j].routes;
    if (differ) {
      plan.prefix.insert(plan.prefix.end(), plan.cycle.begin(), plan.cycle.end());
      plan.prefix_problems.insert(plan.prefix_problems.end(), first_pass.begin(), first_pass.end());
    }
  }
  return planner.unproven();
}

bool coupled_letter_holds(const Mission& m, Realizability& real, const Letter& letter, NavigationBudget& budget) {
  bool coupled = false;
  for (const Literal& l : letter.literals()) coupled = coupled || !m.propositions[l.proposition].is_region();
  if (!coupled || m.agents.size() > budget.max_agents || budget.sqp_iterations <= 0) return true;
  std::vector<Vec2> start;
  for (const auto& a : m.agents) start.push_back(a.start);
  const std::vector<Vec2> inside = witnesses(m, real, letter, start);
  // With the waypoint tolerance to spare: a letter that holds only on a knife
  // edge is one the robots would crawl toward (planning prefers others).
  const double tol = waypoint_tolerance(m);
  const ConfigurationMargins levels{tol, tol, 1e-2};
  if (joint_configuration(m, letter, {}, start, levels, &inside, &budget.sqp_iterations) ||
      joint_configuration(m, letter, {}, start, levels, nullptr, &budget.sqp_iterations))
    return true;
  return budget.sqp_iterations <= 0;  // spent on the way: unknown
}

std::optional<std::vector<Vec2>> joint_configuration(const Mission& m, const Letter& visit, const Letter& keep,
                                                     const std::vector<Vec2>& preferred,
                                                     const ConfigurationMargins& margins,
                                                     const std::vector<Vec2>* initial, long* iterations) {
  const std::size_t N = m.agents.size();
  if (N > NavigationBudget{}.max_agents || (iterations && *iterations <= 0)) return std::nullopt;
  const int n = static_cast<int>(2 * N);
  const double clearance = margins.clearance, tol = margins.visit;

  std::vector<double> q(2 * N), target(2 * N);
  for (std::size_t a = 0; a < N; ++a) {
    const Vec2 from = initial ? (*initial)[a] : preferred[a];
    target[2 * a] = preferred[a].x;
    target[2 * a + 1] = preferred[a].y;
    q[2 * a] = from.x;
    q[2 * a + 1] = from.y;
  }
  // Rows g(q) + ∇g·Δ ≥ 0, each from a function with its gradient.
  struct RowFn {
    int agent;  // region rows: the agent; −1: over the whole state
    const Region* region = nullptr;
    double level = 0;  // region rows: sign·(h − level) ≥ 0
    double sign = 1;
    const mission::Constraint* constraint = nullptr;
    std::vector<std::pair<int, mission::Expression>> derivatives;
  };
  std::vector<RowFn> fns;
  for (const auto* letter : {&visit, &keep})
    for (const Literal& l : letter->literals()) {
      const auto& prop = m.propositions[l.proposition];
      const bool goal = letter == &visit;
      if (prop.is_region()) {
        const Region& r = m.regions[static_cast<std::size_t>(prop.region)];
        const auto& agent = m.agents[static_cast<std::size_t>(prop.agent)];
        const double level = l.positive ? barrier::level_at_depth(r, (goal ? m.params.visit_margin + tol : clearance) +
                                                                         agent.uncertainty_margin)
                                        : std::min(barrier::planning_avoid_level(m, agent, r),
                                                   barrier::level_at_depth(r, -(agent.planning_radius() + clearance)));
        fns.push_back({prop.agent, &r, level, l.positive ? 1.0 : -1.0, nullptr, {}});
      } else {
        const auto& c = m.constraints[static_cast<std::size_t>(prop.constraint)];
        RowFn f{-1, nullptr, margins.constraint, l.positive ? 1.0 : -1.0, &c, {}};  // ±h ≥ margin
        for (int v = 0; v < n; ++v)
          if (c.h.depends_on(v)) f.derivatives.emplace_back(v, c.h.derivative(v));
        fns.push_back(std::move(f));
      }
    }
  const std::size_t pairs = m.params.collisions ? N * (N - 1) / 2 : 0;
  const int rows = static_cast<int>(fns.size() + 4 * N + pairs);
  double trust = 0.2;  // m per coordinate and iteration
  rt::IdentityQp<> qp;
  qp.setup(n);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> A(rows, n);
  Eigen::VectorXd b(rows), f(n);
  // Builds the linearisation at q; returns the worst violation of the nonlinear rows there.
  auto linearise = [&]() {
    A.setZero();
    double worst = 0;
    int r = 0;
    auto row = [&](double value) {
      // A far violation asks for half a trust step per iteration, so that
      // the linearisation stays feasible within the box.
      b(r) = std::min(-value, 0.5 * trust * A.row(r).norm());
      worst = std::max(worst, -value);
      ++r;
    };
    for (const RowFn& fn : fns) {
      if (fn.region) {
        const Vec2 pt{q[2 * fn.agent], q[2 * fn.agent + 1]};
        const Vec2 g = barrier::gradient(*fn.region, pt);
        A(r, 2 * fn.agent) = fn.sign * g.x;
        A(r, 2 * fn.agent + 1) = fn.sign * g.y;
        row(fn.sign * (barrier::value(*fn.region, pt) - fn.level));
      } else {
        for (const auto& [v, d] : fn.derivatives) A(r, v) = fn.sign * d.evaluate(q);
        row(fn.sign * fn.constraint->h.evaluate(q) - fn.level);
      }
    }
    const auto& w = m.workspace;
    for (std::size_t a = 0; a < N; ++a) {
      const double R = m.agents[a].planning_radius() + clearance;
      const int x = static_cast<int>(2 * a), y = x + 1;
      A(r, x) = 1;
      row(q[x] - (w.xmin + R));
      A(r, x) = -1;
      row(w.xmax - R - q[x]);
      A(r, y) = 1;
      row(q[y] - (w.ymin + R));
      A(r, y) = -1;
      row(w.ymax - R - q[y]);
    }
    if (pairs)
      for (std::size_t i = 0; i < N; ++i)
        for (std::size_t j = i + 1; j < N; ++j) {
          const double dx = q[2 * i] - q[2 * j], dy = q[2 * i + 1] - q[2 * j + 1], d = std::hypot(dx, dy);
          const double nx = d > 0 ? dx / d : 1.0, ny = d > 0 ? dy / d : 0.0;
          A(r, static_cast<int>(2 * i)) = nx;
          A(r, static_cast<int>(2 * i + 1)) = ny;
          A(r, static_cast<int>(2 * j)) = -nx;
          A(r, static_cast<int>(2 * j + 1)) = -ny;
          row(d -
              (m.agents[i].planning_radius() + m.agents[j].planning_radius() + m.params.collision_margin + clearance));
        }
    return worst;
  };
  // Feasibility is the goal (the pull toward `preferred` only chooses among
  // feasible points): stop at the first feasible iterate; halve the trust
  // region whenever the worst violation does not fall (no 2-cycles).
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 0; it < 200; ++it) {
    const double worst = linearise();
    if (worst <= 1e-9) break;
    if (iterations && (*iterations)-- <= 0) return std::nullopt;
    if (worst >= previous) trust = std::max(0.5 * trust, 1e-4);
    previous = worst;
    for (int v = 0; v < n; ++v) f(v) = -0.1 * (target[static_cast<std::size_t>(v)] - q[static_cast<std::size_t>(v)]);
    // A linearisation that cannot make the asked progress in the trust
    // region asks for less (positive bounds halved), then gives up.
    rt::QpStatus status = qp.solve(A, b, f, trust, false);
    for (int k = 0; k < 6 && status != rt::QpStatus::kSolved; ++k) {
      for (int r = 0; r < rows; ++r)
        if (b(r) > 0) b(r) *= 0.5;
      status = qp.solve(A, b, f, trust, false);
    }
    if (status != rt::QpStatus::kSolved) return std::nullopt;
    const Eigen::VectorXd step = qp.solution();
    for (int v = 0; v < n; ++v) q[static_cast<std::size_t>(v)] += step(v);
  }
  if (linearise() > 1e-9) return std::nullopt;
  std::vector<Vec2> out;
  for (std::size_t a = 0; a < N; ++a) out.push_back({q[2 * a], q[2 * a + 1]});
  return out;
}

}  // namespace ltl2cbf::plan
