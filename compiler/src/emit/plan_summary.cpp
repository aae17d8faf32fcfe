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
  out << "automaton  " << plan.automaton_states << " states, " << plan.automaton_edges << " edges ("
      << plan.pruned_edges << " pruned as geometrically unrealizable)\n";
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
    out << "    QP rows: 1 composite reach row over " << p.goal.size() << " goal function(s) (Theorem 1), "
        << p.safe.size() << " invariance row(s) (19)\n";
    out << "    time bound (Theorem 1, worst start in the workspace): "
        << short_text(plan::worst_case_bounds(m, p).composite, 4) << " s\n";
  }
}

}  // namespace ltl2cbf::emit
