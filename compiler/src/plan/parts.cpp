#include "ltl2cbf/plan/parts.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <string>
#include <unordered_map>

#include "ltl2cbf/geometry/realizability.hpp"
#include "ltl2cbf/plan/check_plan.hpp"

namespace ltl2cbf::plan {
namespace {

using ltl::Formula;
using ltl::Op;

/// The mission's propositions `f` mentions (by index).
Bits propositions_of(Formula f, const std::unordered_map<std::string, std::size_t>& index) {
  Bits out;
  std::vector<Formula> todo{f};
  while (!todo.empty()) {
    const Formula g = todo.back();
    todo.pop_back();
    if (g->op() == Op::Ap) {
      if (auto it = index.find(g->name()); it != index.end()) out.set(it->second);
      continue;
    }
    for (Formula c : g->children()) todo.push_back(c);
  }
  return out;
}

/// The agents behind proposition i: its agent, or those its constraint's h reads.
std::vector<std::size_t> agents_of(const mission::Mission& m, std::size_t i) {
  const auto& p = m.propositions[i];
  if (p.is_region()) return {static_cast<std::size_t>(p.agent)};
  std::vector<std::size_t> out;
  const auto& h = m.constraints[static_cast<std::size_t>(p.constraint)].h;
  for (std::size_t a = 0; a < m.agents.size(); ++a)
    if (h.depends_on(static_cast<int>(2 * a)) || h.depends_on(static_cast<int>(2 * a + 1))) out.push_back(a);
  return out;
}

std::size_t find(std::vector<std::size_t>& parent, std::size_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

Letter unite(const Letter& a, const Letter& b) {
  std::vector<Literal> all = a.literals();
  const auto more = b.literals();
  all.insert(all.end(), more.begin(), more.end());
  return Letter::of(all);
}

/// Problem j of part i restricted to its propositions, or "keep `hold`".
ReachProblem part_problem(const ReachProblem* p, const Letter& hold, const Bits& props) {
  if (!p) return make_problem(hold, hold);
  ReachProblem out = *p;
  out.from = p->from.restricted_to(props);
  out.to = p->to.restricted_to(props);
  out.goal = p->goal.restricted_to(props);
  out.safe = p->safe.restricted_to(props);
  out.implied = p->implied.restricted_to(props);
  return out;
}

/// Problems over disjoint propositions and agents, run as one.
ReachProblem merge(const std::vector<ReachProblem>& ps) {
  ReachProblem out;
  for (const ReachProblem& p : ps) {
    out.from = unite(out.from, p.from);
    out.to = unite(out.to, p.to);
    out.goal = unite(out.goal, p.goal);
    out.safe = unite(out.safe, p.safe);
    out.implied = unite(out.implied, p.implied);
    out.routes.insert(out.routes.end(), p.routes.begin(), p.routes.end());
    out.shortest_time = std::max(out.shortest_time, p.shortest_time);
  }
  std::sort(out.routes.begin(), out.routes.end(), [](const Route& x, const Route& y) { return x.agent < y.agent; });
  return out;
}

}  // namespace

std::vector<FormulaPart> independent_parts(ltl::FormulaFactory& factory, const mission::Mission& m) {
  const Formula f = m.formula;
  std::vector<Formula> conjuncts;
  if (f->op() == Op::And)
    conjuncts.assign(f->children().begin(), f->children().end());
  else
    conjuncts.push_back(f);
  std::vector<FormulaPart> whole{{f, {}}};
  for (std::size_t a = 0; a < m.agents.size(); ++a) whole[0].agents.push_back(a);
  if (conjuncts.size() < 2) return whole;
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < m.propositions.size(); ++i) index.emplace(m.propositions[i].name, i);
  // Union-find over agents; each conjunct joins the agents it concerns.
  std::vector<std::size_t> parent(m.agents.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::vector<std::size_t>> concerns(conjuncts.size());
  for (std::size_t k = 0; k < conjuncts.size(); ++k) {
    std::vector<std::size_t>& agents = concerns[k];
    propositions_of(conjuncts[k], index).for_each([&](std::size_t i) {
      const auto more = agents_of(m, i);
      agents.insert(agents.end(), more.begin(), more.end());
    });
    if (agents.empty()) return whole;  // true, false, or a constraint over no agent: no split
    for (std::size_t a : agents) parent[find(parent, a)] = find(parent, agents[0]);
  }
  std::map<std::size_t, std::size_t> part_of_root;
  std::vector<std::vector<Formula>> grouped;
  std::vector<FormulaPart> parts;
  for (std::size_t k = 0; k < conjuncts.size(); ++k) {
    const std::size_t root = find(parent, concerns[k][0]);
    auto [it, fresh] = part_of_root.emplace(root, parts.size());
    if (fresh) {
      parts.emplace_back();
      grouped.emplace_back();
    }
    grouped[it->second].push_back(conjuncts[k]);
  }
  if (parts.size() < 2) return whole;
  for (std::size_t a = 0; a < m.agents.size(); ++a)
    if (auto it = part_of_root.find(find(parent, a)); it != part_of_root.end()) parts[it->second].agents.push_back(a);
  for (std::size_t i = 0; i < parts.size(); ++i)
    parts[i].formula = grouped[i].size() == 1 ? grouped[i][0] : factory.and_(grouped[i]);
  return parts;
}

Plan compose_plans(const std::vector<Plan>& plans, const std::vector<Bits>& propositions, bool sequential) {
  Plan out;
  out.initial_letter = plans.front().initial_letter;
  for (const Plan& p : plans) {
    out.automaton_states += p.automaton_states;
    out.automaton_edges += p.automaton_edges;
    out.pruned_edges += p.pruned_edges;
    out.doubtful_edges += p.doubtful_edges;
    out.cost += p.cost;
    out.lassos_rejected += p.lassos_rejected;
  }
  const std::size_t n = plans.size();
  // What each part holds while it does not move: its start, then its cycle entry.
  std::vector<Letter> holding(n);
  for (std::size_t i = 0; i < n; ++i) holding[i] = out.initial_letter.restricted_to(propositions[i]);
  auto emit = [&](std::vector<ReachProblem>& into, std::vector<Letter>& letters, std::vector<ReachProblem> ps) {
    into.push_back(merge(ps));
    letters.push_back(into.back().to);
  };
  auto phase = [&](bool cycle, std::vector<ReachProblem>& into, std::vector<Letter>& letters) {
    auto problems = [&](std::size_t i) -> const std::vector<ReachProblem>& {
      return cycle ? plans[i].cycle_problems : plans[i].prefix_problems;
    };
    if (sequential) {
      for (std::size_t i = 0; i < n; ++i)
        for (const ReachProblem& p : problems(i)) {
          std::vector<ReachProblem> ps;
          for (std::size_t j = 0; j < n; ++j)
            ps.push_back(part_problem(j == i ? &p : nullptr, holding[j], propositions[j]));
          emit(into, letters, std::move(ps));
          holding[i] = p.to.restricted_to(propositions[i]);
        }
      return;
    }
    std::size_t steps = 0;
    for (std::size_t i = 0; i < n; ++i) steps = std::max(steps, problems(i).size());
    for (std::size_t k = 0; k < steps; ++k) {
      std::vector<ReachProblem> ps;
      for (std::size_t i = 0; i < n; ++i) {
        const auto& mine = problems(i);
        ps.push_back(part_problem(k < mine.size() ? &mine[k] : nullptr, holding[i], propositions[i]));
        if (k < mine.size()) holding[i] = mine[k].to.restricted_to(propositions[i]);
      }
      emit(into, letters, std::move(ps));
    }
  };
  out.prefix = {out.initial_letter};
  phase(false, out.prefix_problems, out.prefix);
  phase(true, out.cycle_problems, out.cycle);
  // The first problem starts from the whole start letter, as build_plan's do.
  if (!out.prefix_problems.empty())
    out.prefix_problems.front().from = out.initial_letter;
  else if (!out.cycle_problems.empty())
    out.cycle_problems.front().from = out.initial_letter;
  return out;
}

double estimated_duration(const Plan& plan) {
  double total = 0;
  for (std::size_t j = 0; j < plan.num_problems(); ++j) total += plan.problem(j).shortest_time;
  return total;
}

namespace {

std::optional<PlanResult> plan_parts(const mission::Mission& m, const std::vector<PartAutomata>& parts,
                                     geometry::Realizability& real, const SourceBuffer& source, Diagnostics& diag,
                                     const PlanOptions& options) {
  if (parts.size() == 1) return build_plan(m, parts[0].automaton, parts[0].negated, source, diag, options, real);
  std::vector<Plan> plans;
  std::vector<Bits> propositions;
  PlanResult result;
  for (const PartAutomata& part : parts) {
    report_progress(options.progress, "planning", plans.size(), parts.size());
    // Mission-wide findings (a constraint's curvature, say) would repeat per part.
    Diagnostics mine;
    auto r = build_plan(m, part.automaton, part.negated, source, mine, options, real);
    diag.append_new(mine);
    if (!r) return std::nullopt;
    Bits props;
    for (const auto& out : part.automaton.edges)
      for (const auto& e : out) props |= e.label.variables();
    propositions.push_back(std::move(props));
    plans.push_back(std::move(r->plan));
    result.searches.push_back(std::move(r->searches.front()));
  }
  report_progress(options.progress, "planning", parts.size(), parts.size());
  for (bool sequential : {false, true}) {
    Plan composed = compose_plans(plans, propositions, sequential);
    bool proven = true;
    for (std::size_t i = 0; i < parts.size() && proven; ++i) {
      report_progress(options.progress, "proving", i, parts.size());
      proven = check_plan_part(composed, parts[i].negated, real);
    }
    report_progress(options.progress, "proving", parts.size(), parts.size());
    if (proven) {
      result.plan = std::move(composed);
      result.in_parts = true;
      return result;
    }
  }
  diag.error(&source, m.formula_range, "internal error: the plans of the formula's independent parts do not compose");
  return std::nullopt;
}

}  // namespace

std::optional<PlanResult> build_plan_in_parts(const mission::Mission& m, const std::vector<PartAutomata>& parts,
                                              const PartAutomata* whole, const SourceBuffer& source, Diagnostics& diag,
                                              const PlanOptions& options) {
  geometry::Realizability real(m);
  if (!whole) return plan_parts(m, parts, real, source, diag, options);
  Diagnostics by_parts, at_once;
  auto split = plan_parts(m, parts, real, source, by_parts, options);
  auto joint = build_plan(m, whole->automaton, whole->negated, source, at_once, options, real);
  const bool keep_joint = joint && (!split || estimated_duration(joint->plan) <= estimated_duration(split->plan));
  diag.append(keep_joint ? at_once : by_parts);
  return keep_joint ? std::move(joint) : std::move(split);
}

}  // namespace ltl2cbf::plan
