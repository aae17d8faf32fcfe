// The robust rows (runtime/include/ltl2cbf_rt/uncertainty.hpp) against the
// worst case, not random draws: each period an adversary gives the executor
// the pose of one delay ago moved away from danger by the whole position and
// heading error, and pushes the robot toward danger with the whole
// disturbance. For each kind of row — a must-false region, a global
// constraint, the workspace, the gap between bodies, a goal — the true state
// keeps it with the bounds declared, and breaks it with the rows for exact
// poses (so the adversary is one that matters).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/plant.hpp"

namespace ltl2cbf::sim {
namespace {

// The declared and injected bounds: 1 cm, 1°, one control period, 0.02 m/s.
constexpr double kPosition = 0.01, kHeading = 0.0175, kDt = 0.033, kDisturbance = 0.02;

driver::Compilation compile(const std::string& text, bool declared) {
  driver::CompileOptions options;
  options.parameters["dt"] = std::to_string(kDt);
  if (declared)
    options.parameters.insert({{"position_error", std::to_string(kPosition)},
                               {"heading_error", std::to_string(kHeading)},
                               {"delay", std::to_string(kDt)},
                               {"disturbance", std::to_string(kDisturbance)}});
  auto c = driver::compile_mission_text("adversary.ltl", text, options);
  EXPECT_TRUE(c.ok()) << format_diagnostics(c.diagnostics);
  return c;
}

std::size_t proposition(const mission::Mission& m, const std::string& name) {
  for (std::size_t i = 0; i < m.propositions.size(); ++i)
    if (m.propositions[i].name == name) return i;
  ADD_FAILURE() << "no proposition " << name;
  return 0;
}

/// The quantity the adversary attacks at the true controlled points, with
/// its gradient over them; ≥ 0 is the guarantee.
struct Kept {
  double value = 0;
  std::vector<double> gradient;
};
using KeptFn = std::function<Kept(const mission::Mission&, const std::vector<double>& points)>;

/// A literal's ℓ: h for "true", avoid − h for "false".
KeptFn literal(const std::string& name, bool positive) {
  return [name, positive](const mission::Mission& m, const std::vector<double>& x) {
    const std::size_t i = proposition(m, name);
    Kept k{positive ? barrier::proposition_value(m, i, x)
                    : barrier::avoid_level(m, i) - barrier::proposition_value(m, i, x),
           std::vector<double>(x.size())};
    barrier::proposition_gradient(m, i, x, k.gradient);
    if (!positive)
      for (double& g : k.gradient) g = -g;
    return k;
  };
}

/// Agent 0's body inside the workspace's right side x = xmax.
Kept right_wall(const mission::Mission& m, const std::vector<double>& x) {
  Kept k{m.workspace.xmax - m.agents[0].clearance_radius() - x[0], std::vector<double>(x.size())};
  k.gradient[0] = -1;
  return k;
}

/// The gap between agents 0 and 1's bodies.
Kept body_gap(const mission::Mission& m, const std::vector<double>& x) {
  const double dx = x[0] - x[2], dy = x[1] - x[3], d = std::hypot(dx, dy);
  Kept k{d - m.agents[0].clearance_radius() - m.agents[1].clearance_radius() - m.params.collision_margin,
         {dx / d, dy / d, -dx / d, -dy / d}};
  return k;
}

struct Outcome {
  double least = 1e9;        ///< the smallest kept value at the true points, every substep
  double least_visit = 1e9;  ///< at each switch: the smallest true ℓ − visit level of the goals left
  std::size_t switches = 0, cycles = 0;
};

/// Runs `seconds` of the plan with the adversary attacking `kept` (or, when
/// `goals`, the active problem's goals: the pose it gives looks deeper in
/// them, and the push is out).
Outcome attack(const driver::Compilation& c, const KeptFn& kept, bool goals, double seconds) {
  const mission::Mission& m = *c.mission;
  const HostPlan plan(m, *c.plan, kDt);
  HostExecutor exec(plan);
  Plant plant(m);
  const std::size_t n = m.agents.size();
  const bool unicycles = m.agents[0].dynamics == mission::Dynamics::Unicycle;
  std::vector<double> before = plant.poses(), measured(3 * n), dxu(2 * n), drift(2 * n), away(2 * n);
  Outcome out;
  auto danger = [&](const std::vector<double>& x) {
    // The direction, per agent, in which the attacked quantity falls fastest.
    std::vector<double> g;
    if (goals) {
      g.assign(x.size(), 0.0);
      for (const auto& l : c.plan->problem(exec.problem()).goal.literals()) {
        std::vector<double> gi(x.size());
        barrier::proposition_gradient(m, l.proposition, x, gi);
        for (std::size_t k = 0; k < x.size(); ++k) g[k] += l.positive ? gi[k] : -gi[k];
      }
    } else {
      g = kept(m, x).gradient;
    }
    for (std::size_t a = 0; a < n; ++a) {
      const double norm = std::hypot(g[2 * a], g[2 * a + 1]);
      away[2 * a] = norm > 0 ? -g[2 * a] / norm : 0.0;
      away[2 * a + 1] = norm > 0 ? -g[2 * a + 1] / norm : 0.0;
    }
  };
  const auto steps = static_cast<long>(seconds / kDt);
  for (long s = 0; s < steps; ++s) {
    danger(plant.points());
    // The pose of one period ago (the delay), moved against the danger by
    // the position error; the heading turned so that the controlled point
    // moves the same way.
    for (std::size_t a = 0; a < n; ++a) {
      const double th = before[3 * a + 2];
      measured[3 * a] = before[3 * a] - kPosition * away[2 * a];
      measured[3 * a + 1] = before[3 * a + 1] - kPosition * away[2 * a + 1];
      const double side = -std::sin(th) * -away[2 * a] + std::cos(th) * -away[2 * a + 1];
      measured[3 * a + 2] = th + (unicycles ? (side >= 0 ? kHeading : -kHeading) : 0.0);
    }
    before = plant.poses();
    const std::size_t problem = exec.problem(), cycles = exec.cycles_completed();
    if (unicycles) {
      exec.step_unicycle(measured.data(), dxu.data());
    } else {
      std::vector<double> points(2 * n);
      for (std::size_t a = 0; a < n; ++a) {
        points[2 * a] = measured[3 * a];
        points[2 * a + 1] = measured[3 * a + 1];
      }
      exec.step(points.data(), dxu.data());
    }
    if (exec.problem() != problem || exec.cycles_completed() != cycles) {
      ++out.switches;
      for (const auto& l : c.plan->problem(problem).goal.literals()) {
        if (!l.positive || !m.propositions[l.proposition].is_region()) continue;
        const double h = barrier::proposition_value(m, l.proposition, plant.points());
        out.least_visit = std::min(out.least_visit, h - barrier::visit_level(m, l.proposition));
      }
    }
    // The push: toward danger (or out of the goals) with the whole disturbance.
    for (std::size_t k = 0; k < 2 * n; ++k) drift[k] = kDisturbance * away[k];
    for (int sub = 0; sub < 10; ++sub) {
      plant.advance(dxu.data(), kDt / 10, drift.data());
      if (!goals) out.least = std::min(out.least, kept(m, plant.points()).value);
    }
  }
  out.cycles = exec.cycles_completed();
  return out;
}

struct Case {
  const char* kind;
  const char* mission;
  KeptFn kept;
  bool goals = false;
  double seconds = 30;
};

std::vector<Case> cases() {
  return {
      // The robot sits in G, pushed toward O, which G overlaps.
      {"a must-false region",
       "workspace [-1.6, 1.6] x [-1.0, 1.0]\n"
       "agent r1 single_integrator at (1.0, 0.0) speed 0.2\n"
       "region O box x [-0.2, 0.2] y [-0.5, 0.5]\n"
       "region G circle center (0.3, 0.0) radius 0.2\n"
       "spec: F G r1.G & G !r1.O\n",
       literal("r1.O", false)},
      {"a must-false region (a unicycle: heading error too)",
       "workspace [-1.6, 1.6] x [-1.0, 1.0]\n"
       "agent r1 unicycle at (1.0, 0.0) heading 3.14159 speed 0.2 projection 0.05\n"
       "region O box x [-0.2, 0.2] y [-0.5, 0.5]\n"
       "region G circle center (0.45, 0.0) radius 0.3\n"
       "spec: F G r1.G & G !r1.O\n",
       literal("r1.O", false)},
      // Two robots pulled apart against a link.
      {"a global constraint",
       "workspace [-1.6, 1.6] x [-1.0, 1.0]\n"
       "agent r1 single_integrator at (-0.2, 0.0) speed 0.2\n"
       "agent r2 single_integrator at (0.2, 0.0) speed 0.2\n"
       "region P box x [-1.2, 0.0] y [-0.5, 0.5]\n"
       "region Q box x [0.0, 1.2] y [-0.5, 0.5]\n"
       "constraint link: 0.36 - (r1.x - r2.x)^2 - (r1.y - r2.y)^2 >= 0\n"
       "spec: F G (r1.P & r2.Q) & G link\n",
       literal("link", true)},
      // A body pushed against the workspace's side.
      {"the workspace",
       "workspace [-1.6, 1.6] x [-1.0, 1.0]\n"
       "agent r1 single_integrator at (0.8, 0.0) speed 0.2 radius 0.1\n"
       "region W box x [1.0, 1.6] y [-0.5, 0.5]\n"
       "spec: F G r1.W\n",
       right_wall},
      // Two bodies pushed together.
      {"the gap between bodies",
       "workspace [-1.6, 1.6] x [-1.0, 1.0]\n"
       "agent a single_integrator at (-0.3, 0.0) speed 0.2 radius 0.1\n"
       "agent b single_integrator at (0.3, 0.0) speed 0.2 radius 0.1\n"
       "region P box x [-1.2, 0.0] y [-0.5, 0.5]\n"
       "region Q box x [0.0, 1.2] y [-0.5, 0.5]\n"
       "spec: F G (a.P & b.Q)\n",
       body_gap},
      // Visits: the pose given looks deeper in the goal, the push is out.
      {"a goal",
       "workspace [-1.6, 1.6] x [-1.0, 1.0]\n"
       "agent r1 single_integrator at (-1.0, 0.0) speed 0.2\n"
       "region G circle center (1.0, 0.0) radius 0.2\n"
       "region H circle center (-1.0, 0.3) radius 0.2\n"
       "spec: G F r1.G & G F r1.H\n",
       nullptr, true, 60},
  };
}

TEST(RobustRows, EachKindHoldsAgainstTheWorstCaseWithinTheDeclaredBounds) {
  for (const Case& k : cases()) {
    const auto robust = compile(k.mission, true);
    const auto ideal = compile(k.mission, false);
    ASSERT_TRUE(robust.ok() && ideal.ok()) << k.kind;
    const Outcome kept = attack(robust, k.kept, k.goals, k.seconds);
    const Outcome broken = attack(ideal, k.kept, k.goals, k.seconds);
    if (k.goals) {
      // Every visit the executor counts is a visit of the true point.
      EXPECT_GE(kept.switches, 4u) << k.kind;
      EXPECT_GE(kept.least_visit, -1e-9) << k.kind;
      EXPECT_GE(kept.cycles, 1u) << k.kind;
      EXPECT_LT(broken.least_visit, -1e-3) << k.kind << ": the adversary must matter";
    } else {
      EXPECT_GE(kept.least, -1e-9) << k.kind;
      EXPECT_LT(kept.least, 0.05) << k.kind << ": the adversary pressed the row";
      EXPECT_LT(broken.least, -1e-3) << k.kind << ": the adversary must matter";
    }
  }
}

TEST(RobustRows, TheExecutorAndThePlannerCostTheUncertaintyAlike) {
  // One formula (ltl2cbf_rt/uncertainty.hpp) for the executor's rows and the
  // planner's tightened sets: the same margin and rate for every agent, also
  // when --robotarium makes the agents GRITSbots after the file is read.
  for (const char* spec : {"paper_unicycles.ltl", "five_robots.ltl", "wall_opening.ltl", "paper.ltl"}) {
    driver::CompileOptions options;
    options.robotarium = std::string(spec) == "paper.ltl";
    options.parameters = {
        {"position_error", "0.01"}, {"heading_error", "0.02"}, {"delay", "0.03"}, {"disturbance", "0.01"}};
    const auto c = driver::compile_mission_file(std::string(LTL2CBF_SPECS) + "/" + spec, options);
    ASSERT_TRUE(c.ok()) << spec << format_diagnostics(c.diagnostics);
    const HostPlan plan(*c.mission, *c.plan, c.mission->params.dt);
    const HostExecutor exec(plan);
    for (std::size_t a = 0; a < c.mission->agents.size(); ++a) {
      const auto& agent = c.mission->agents[a];
      EXPECT_GT(agent.uncertainty_margin, 0.01) << spec;
      EXPECT_DOUBLE_EQ(exec.robust_margin(static_cast<int>(a)), agent.uncertainty_margin) << spec << " " << a;
      EXPECT_DOUBLE_EQ(exec.robust_rate(static_cast<int>(a)), agent.uncertainty_rate) << spec << " " << a;
    }
  }
}

}  // namespace
}  // namespace ltl2cbf::sim
