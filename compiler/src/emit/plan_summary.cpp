#include "ltl2cbf/emit/plan_summary.hpp"

#include <ostream>
#include <string>

#include "ltl2cbf/plan/time_bounds.hpp"
#include "ltl2cbf/support/number_text.hpp"

namespace ltl2cbf::emit {
namespace {

std::string letter_text(const mission::Mission& m, const plan::Letter& l) {
  std::string s;
  for (std::uint32_t i : l.pos) s += (s.empty() ? "" : " & ") + m.propositions[i].name;
  for (std::uint32_t i : l.neg) s += (s.empty() ? "!" : " & !") + m.propositions[i].name;
  return s.empty() ? "true" : s;
}

std::string functions_text(const mission::Mission& m, const plan::Letter& l) {
  std::string s;
  for (const plan::Literal& x : l.literals())
    s += (s.empty() ? "" : ", ") + std::string(x.positive ? "" : "!") + m.propositions[x.proposition].name;
  return s.empty() ? "(none)" : s;
}

}  // namespace

void write_plan_summary(std::ostream& out, const mission::Mission& m, const plan::Plan& plan) {
  out << "mission " << m.name << ": " << m.agents.size() << " agents, " << m.regions.size() << " regions, "
      << m.constraints.size() << " constraints\n";
  out << "formula  " << m.formula_text << "\n";
  for (const auto& a : m.agents) {
    out << "agent  " << a.name << ": " << (a.dynamics == mission::Dynamics::Unicycle ? "unicycle" : "single integrator")
        << ", speed " << (a.max_speed ? short_text(*a.max_speed) + " m/s" : std::string("unbounded"));
    if (a.radius > 0 || a.dynamics == mission::Dynamics::Unicycle)
      out << ", body radius " << short_text(a.radius) << " m, clear " << short_text(a.clearance_radius())
          << " m around its point";
    out << "\n";
  }
  out << "runtime  " << (m.params.formulation == mission::Formulation::Paper ? "paper formulation" : "h in metres")
      << ", a visit " << short_text(m.params.visit_margin) << " m inside, "
      << (m.params.collisions ? "collision avoidance (gap " + short_text(m.params.collision_margin) + " m)"
                              : std::string("no collision avoidance"))
      << ", dt " << short_text(m.params.dt) << " s, "
      << (m.params.plans_routes() ? "routes " + short_text(m.params.route_clearance) + " m clear of what they avoid"
                                  : std::string("no routes"))
      << "\n";
  out << "automaton  " << plan.automaton_states << " states, " << plan.automaton_edges << " edges ("
      << plan.pruned_edges << " pruned as geometrically unrealizable"
      << (plan.doubtful_edges ? ", " + std::to_string(plan.doubtful_edges) +
                                    " set aside: no joint configuration found for their coupled constraints"
                              : std::string())
      << ")\n";
  out << "lasso  prefix:";
  for (const auto& l : plan.prefix) out << "  {" << letter_text(m, l) << "}";
  out << "\n       cycle: ";
  for (const auto& l : plan.cycle) out << "  {" << letter_text(m, l) << "}";
  out << "\nproblems (the cycle repeats forever):\n";
  for (std::size_t j = 0; j < plan.num_problems(); ++j) {
    const plan::ReachProblem& p = plan.problem(j);
    out << "  R" << j + 1 << " (" << (j < plan.prefix_problems.size() ? "prefix" : "cycle") << ")\n";
    out << "    goal  Γ: " << functions_text(m, p.goal) << "\n";
    out << "    safe  Σ: " << functions_text(m, p.safe) << "\n";
    const auto bounds = plan::worst_case_bounds(m, p);
    out << "    QP rows: 1 composite reach row over " << p.goal.size() << " goal function(s) (Theorem 1, rate "
        << short_text(bounds.rate, 4) << "), " << p.safe.size()
        << " invariance row(s) (19); and per step the workspace, speed and collision rows\n";
    out << "    time bound (Theorem 1, worst start in the workspace): " << short_text(bounds.composite, 4) << " s\n";
    if (!p.implied.empty())
      out << "    implied: " << functions_text(m, p.implied) << " (the other goals imply them: no rows)\n";
    for (const auto& r : p.routes) {
      out << "    route " << m.agents[r.agent].name << ": (" << short_text(r.start.x, 3) << ", "
          << short_text(r.start.y, 3) << ")";
      for (const auto& w : r.waypoints) out << " -> (" << short_text(w.x, 3) << ", " << short_text(w.y, 3) << ")";
      out << ", " << short_text(r.length(), 3) << " m"
          << (r.required
                  ? (bounds.rate > 0 ? ", within " + short_text(r.length() / bounds.rate, 3) + " s at the reach rate"
                                     : std::string())
                  : std::string(", to make room (nominal input only)"))
          << "\n";
    }
  }
}

}  // namespace ltl2cbf::emit
