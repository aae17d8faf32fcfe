#include "ltl2cbf/plan/build_plan.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <set>

#include "ltl2cbf/automata/postprocess.hpp"
#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/plan/check_plan.hpp"
#include "ltl2cbf/plan/lasso_search.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf/plan/routes.hpp"
#include "ltl2cbf/support/number_text.hpp"

namespace ltl2cbf::plan {
namespace {

using automata::BuchiAutomaton;
using automata::BuchiEdge;
using automata::Cube;
using geometry::Realizability;
using mission::Mission;
using mission::Vec2;

std::string literal_text(const Mission& m, std::size_t i, bool positive) {
  return (positive ? "" : "!") + m.propositions[i].name;
}

std::vector<std::string> literal_names(const Mission& m, const Cube& c) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < m.propositions.size(); ++i) {
    if (c.pos.test(i)) out.push_back(literal_text(m, i, true));
    if (c.neg.test(i)) out.push_back(literal_text(m, i, false));
  }
  return out;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

std::string fmt(double v) { return short_text(v, 3); }

/// Definition 4 on cubes.
struct CubeProblem {
  Cube from, to, goal, safe;
};
CubeProblem cube_problem(const Cube& from, const Cube& to) {
  return {from, to, Cube{to.pos - from.pos, to.neg - from.neg}, Cube{to.pos & from.pos, to.neg & from.neg}};
}
ReachProblem to_problem(const CubeProblem& p) {
  return {to_letter(p.from), to_letter(p.to), to_letter(p.goal), to_letter(p.safe), {}, {}};
}

/// Why an agent cannot satisfy its literals: the smallest unrealizable subset.
std::string explain_unrealizable(const Mission& m, Realizability& real, const Cube& label) {
  for (std::size_t a = 0; a < m.agents.size(); ++a) {
    const int agent_index = static_cast<int>(a);
    const auto [inside, outside] = real.agent_literals(label, agent_index);
    if ((inside | outside).none() || real.realizable(agent_index, inside, outside)) continue;
    Bits best_in = inside, best_out = outside;
    const std::vector<std::size_t> all = (inside | outside).members();
    if (all.size() <= 12) {
      // Smallest subset, by number of literals.
      std::size_t best = all.size();
      for (std::uint32_t pick = 1; pick < (1U << all.size()); ++pick) {
        const auto k = static_cast<std::size_t>(std::popcount(pick));
        if (k >= best) continue;
        Bits sub;
        for (std::size_t j = 0; j < all.size(); ++j)
          if (pick >> j & 1) sub.set(all[j]);
        if (!real.realizable(agent_index, inside & sub, outside & sub)) {
          best = k;
          best_in = inside & sub;
          best_out = outside & sub;
        }
      }
    } else {
      // Many literals: a minimal subset (no literal can go), greedily.
      for (std::size_t j : all) {
        Bits in = best_in, out = best_out;
        in.reset(j);
        out.reset(j);
        if (!real.realizable(agent_index, in, out)) best_in = std::move(in), best_out = std::move(out);
      }
    }
    std::vector<std::string> in, out;
    best_in.for_each([&](std::size_t k) { in.push_back(m.regions[real.region_of_slot(k)].name); });
    best_out.for_each([&](std::size_t k) { out.push_back(m.regions[real.region_of_slot(k)].name); });
    const std::string& agent = m.agents[a].name;
    if (out.empty()) return agent + " would have to be in " + join(in, " and ") + " at once, but they do not intersect";
    if (in.empty()) return agent + " would have to be outside " + join(out, " and ") + ", which cover the workspace";
    return agent + " would have to be in " + join(in, " and ") + " but outside " + join(out, " and ") +
           ", and no point of the workspace is";
  }
  if (const auto k = real.coupled_conflict(label)) {
    const auto& p = m.propositions[k->proposition];
    const auto& c = m.constraints[static_cast<std::size_t>(p.constraint)];
    std::vector<std::string> where;
    for (std::size_t i = 0; i < m.propositions.size(); ++i) {
      const auto& q = m.propositions[i];
      if (!q.is_region() || !label.pos.test(i)) continue;
      if (!c.h.depends_on(2 * q.agent) && !c.h.depends_on(2 * q.agent + 1)) continue;
      where.push_back(m.agents[static_cast<std::size_t>(q.agent)].name + " is in " +
                      m.regions[static_cast<std::size_t>(q.region)].name);
    }
    return "constraint '" + c.name + "' cannot " + (k->positive ? "hold" : "be false") + " while " +
           (where.empty() ? std::string("the agents are where the formula puts them") : join(where, " and ")) +
           ": its h lies in [" + fmt(k->lo) + ", " + fmt(k->hi) + "] there";
  }
  return "no agent can satisfy " + join(literal_names(m, label), " & ");
}

/// One step of a candidate lasso: from letter `from` to letter `to`, while
/// the automaton waits in state `wait`.
struct Step {
  Cube from, to;
  std::uint32_t wait;
};

/// Σ_j and Γ_j of a step. Σ keeps what both letters share (Definition 4) and
/// also the literals of `from` that the waiting state's self-loop needs, so
/// that the automaton can stay there while the robots move (Definition 4
/// alone loses them when letters are partial); literals that `to` negates are
/// left out. Γ is what `to` asks beyond Σ.
CubeProblem problem_for(const Step& step, const BuchiAutomaton& a) {
  Cube keep;
  int best = -1;
  for (const BuchiEdge& e : a.edges[step.wait]) {
    if (e.target != step.wait || !(e.label & step.from).satisfiable()) continue;
    Cube k{e.label.pos & step.from.pos, e.label.neg & step.from.neg};
    const int score = static_cast<int>(k.pos.count() + k.neg.count());
    if (score > best) {
      best = score;
      keep = std::move(k);
    }
  }
  CubeProblem p = cube_problem(step.from, step.to);
  keep.pos -= step.to.neg;
  keep.neg -= step.to.pos;
  p.safe = p.safe & keep;
  p.goal = Cube{step.to.pos - p.safe.pos, step.to.neg - p.safe.neg};
  return p;
}

bool implied_by(const Cube& x, const Cube& y) { return y.implies(x); }

/// Drops steps whose target letter the source letter already satisfies (they
/// only move the automaton): the next step then starts from the earlier
/// letter. The cycle keeps its last step, which closes it. Precondition: the
/// cycle is not empty.
void drop_empty_steps(std::vector<Step>& prefix, std::vector<Step>& cycle) {
  for (std::size_t k = prefix.size() < 2 ? 0 : prefix.size() - 1; k-- > 0;)
    if (implied_by(prefix[k].to, prefix[k].from)) {
      prefix[k + 1].from = prefix[k].from;
      prefix.erase(prefix.begin() + static_cast<std::ptrdiff_t>(k));
    }
  // A last prefix step that asks nothing goes too: its start letter already
  // implies the cycle's entry, so the cycle can start from there.
  if (!prefix.empty() && implied_by(prefix.back().to, prefix.back().from)) prefix.pop_back();
  for (std::size_t k = cycle.size() - 1; k-- > 0;)
    if (implied_by(cycle[k].to, cycle[k].from)) {
      cycle[k + 1].from = cycle[k].from;
      cycle.erase(cycle.begin() + static_cast<std::ptrdiff_t>(k));
    }
}

/// Leave before entering: a step whose goal makes some propositions false and
/// others true becomes two, the first making them false (mutual exclusion
/// needs one robot out before the other comes in).
std::vector<Step> split_leave_enter(const std::vector<Step>& steps, const BuchiAutomaton& a) {
  std::vector<Step> out;
  for (const Step& s : steps) {
    const CubeProblem p = problem_for(s, a);
    if (p.goal.neg.any() && p.goal.pos.any()) {
      // Meanwhile, what is to become true and is false now stays false.
      const Cube mid{p.safe.pos, p.safe.neg | p.goal.neg | (s.from.neg & p.goal.pos)};
      out.push_back({s.from, mid, s.wait});
      out.push_back({mid, s.to, s.wait});
    } else {
      out.push_back(s);
    }
  }
  return out;
}

void fill_plan(Plan& plan, const std::vector<Step>& prefix, const std::vector<Step>& cycle, const BuchiAutomaton& a) {
  plan.prefix = {plan.initial_letter};
  plan.prefix_problems.clear();
  plan.cycle.clear();
  plan.cycle_problems.clear();
  for (const Step& s : prefix) {
    plan.prefix.push_back(to_letter(s.to));
    plan.prefix_problems.push_back(to_problem(problem_for(s, a)));
  }
  for (const Step& s : cycle) {
    plan.cycle.push_back(to_letter(s.to));
    plan.cycle_problems.push_back(to_problem(problem_for(s, a)));
  }
}

}  // namespace

namespace {

/// The first problem's regions to avoid must hold with the body: a start
/// whose body is already within a region it must avoid (its point outside)
/// could only begin by violating it.
bool bodies_clear_at_start(const Mission& m, const Plan& plan, const std::vector<double>& x0,
                           const std::vector<std::size_t>& held, const SourceBuffer& source, Diagnostics& diag) {
  if (plan.num_problems() == 0) return true;
  for (const Literal& l : plan.problem(0).safe.literals()) {
    const auto& p = m.propositions[l.proposition];
    if (l.positive || !p.is_region()) continue;
    if (std::find(held.begin(), held.end(), static_cast<std::size_t>(p.agent)) != held.end()) continue;
    const double gap = barrier::avoid_level(m, l.proposition) - barrier::proposition_value(m, l.proposition, x0);
    if (gap >= 0) continue;
    const auto& agent = m.agents[static_cast<std::size_t>(p.agent)];
    const auto& region = m.regions[static_cast<std::size_t>(p.region)];
    Diagnostic& d =
        diag.error(&source, agent.range,
                   "agent '" + agent.name + "' starts too close to region '" + region.name +
                       "', which it must avoid from the start: its body (" + short_text(agent.clearance_radius()) +
                       " m around its point) and ε = " + short_text(m.params.epsilon) + " must stay out");
    d.notes.push_back(Diagnostic{Severity::Note, &source, region.range, "region '" + region.name + "' is here", {}});
    return false;
  }
  return true;
}

}  // namespace

std::optional<PlanResult> build_plan(const Mission& m, const BuchiAutomaton& full, const BuchiAutomaton& negated,
                                     const SourceBuffer& source, Diagnostics& diag, const PlanOptions& options) {
  Realizability real(m);
  return build_plan(m, full, negated, source, diag, options, real);
}

namespace {

/// Constraints whose curvature has no bound on the workspace get no
/// sampled-data margin: a warning at each.
void warn_unbounded_curvature(const Mission& m, const SourceBuffer& source, Diagnostics& diag) {
  for (const auto& c : m.constraints)
    if (!std::isfinite(barrier::constraint_curvature(m, c).hessian))
      diag.warning(&source, c.range,
                   "the curvature of constraint '" + c.name +
                       "' cannot be bounded on the workspace (a division or root whose argument can reach 0 there): "
                       "its rows get no sampled-data margin, so sampling may dip it below 0 between samples");
}

/// The formula's automaton without the edges no realizable valuation
/// satisfies, and the labels dropped.
struct Pruned {
  BuchiAutomaton automaton;
  std::size_t pruned = 0, doubtful = 0;
  std::vector<Cube> dropped;
};

Pruned prune_unrealizable(const Mission& m, const BuchiAutomaton& full, Realizability& real, NavigationBudget& budget) {
  Pruned out{full, 0, 0, {}};
  for (auto& edges : out.automaton.edges) {
    std::vector<BuchiEdge> kept;
    for (const BuchiEdge& e : edges) {
      if (real.realizable(e.label))
        kept.push_back(e);
      else {
        ++out.pruned;
        out.dropped.push_back(e.label);
      }
    }
    edges = std::move(kept);
  }
  out.automaton = automata::remove_useless_states(out.automaton);
  // Labels whose coupled constraints no joint configuration was found for
  // (plan/routes.hpp; a heuristic, not a proof): plan without them when the
  // rest still has a run, and keep them otherwise.
  BuchiAutomaton sure = out.automaton;
  std::size_t doubtful = 0;
  std::map<Cube, bool> holds;
  for (auto& edges : sure.edges)
    std::erase_if(edges, [&](const BuchiEdge& e) {
      auto [it, fresh] = holds.emplace(e.label, true);
      if (fresh) it->second = coupled_letter_holds(m, real, to_letter(e.label), budget);
      doubtful += !it->second;
      return !it->second;
    });
  if (doubtful) {
    sure = automata::remove_useless_states(sure);
    if (!sure.edges[sure.initial].empty()) {
      out.automaton = std::move(sure);
      out.doubtful = doubtful;
    }
  }
  return out;
}

/// "0.02 m inside (param visit_margin)", with the declared uncertainty's
/// margin when it has one: how deep a visit puts the measured point.
std::string visit_depth_text(const Mission& m, const mission::Agent& agent) {
  if (!(agent.uncertainty_margin > 0)) return short_text(m.params.visit_margin) + " m inside (param visit_margin)";
  return short_text(m.params.visit_margin + agent.uncertainty_margin, 3) + " m inside (param visit_margin " +
         short_text(m.params.visit_margin) + " m, plus " + short_text(agent.uncertainty_margin, 3) +
         " m for the declared uncertainty)";
}

/// The error when no run survives pruning: at a goal region too small to
/// visit, or at the formula with the smallest dropped label explained.
void explain_no_realizable_run(const Mission& m, Realizability& real, std::vector<Cube> dropped,
                               const SourceBuffer& source, Diagnostics& diag) {
  for (std::size_t i = 0; i < m.propositions.size(); ++i) {
    const auto& p = m.propositions[i];
    if (!p.is_region()) continue;
    bool needed = false;
    for (const Cube& c : dropped) needed = needed || c.pos.test(i);
    const int slot = real.slot_of(static_cast<std::size_t>(p.region));
    if (!needed || real.visitable(p.agent, static_cast<std::size_t>(slot))) continue;
    const auto& region = m.regions[static_cast<std::size_t>(p.region)];
    const auto& agent = m.agents[static_cast<std::size_t>(p.agent)];
    Diagnostic& d = diag.error(&source, region.range,
                               "region '" + region.name + "' is too small for " + agent.name +
                                   " to visit: no point of it lies " + visit_depth_text(m, agent));
    d.notes.push_back(Diagnostic{
        Severity::Note, &source, m.formula_range, "so the formula cannot be satisfied: it needs " + p.name, {}});
    return;
  }
  Diagnostic& d =
      diag.error(&source, m.formula_range, "unrealizable: the formula has runs, but none that the geometry allows");
  if (dropped.empty()) return;
  std::sort(dropped.begin(), dropped.end(),
            [](const Cube& x, const Cube& y) { return x.variables().count() < y.variables().count(); });
  d.notes.push_back(
      Diagnostic{Severity::Note, &source, m.formula_range, explain_unrealizable(m, real, dropped[0]), {}});
  if (const auto k = real.coupled_conflict(dropped[0])) {
    const auto& c = m.constraints[static_cast<std::size_t>(m.propositions[k->proposition].constraint)];
    d.notes.push_back(Diagnostic{Severity::Note, &source, c.range, "constraint '" + c.name + "' is here", {}});
  }
}

/// The initial letter (every proposition's value at the start), or nothing
/// with an error at the formula when no first edge of `pruned` reads it.
std::optional<Cube> initial_letter(const Mission& m, const BuchiAutomaton& pruned, const std::vector<double>& x0,
                                   const SourceBuffer& source, Diagnostics& diag) {
  Cube initial;
  for (std::size_t i = 0; i < m.propositions.size(); ++i)
    (barrier::proposition_holds(m, i, x0) ? initial.pos : initial.neg).set(i);
  std::optional<Bits> conflict_everywhere;
  for (const BuchiEdge& e : pruned.edges[pruned.initial]) {
    if (e.label.contains(initial.pos)) return initial;
    const Bits conflict = (e.label.pos & initial.neg) | (e.label.neg & initial.pos);
    conflict_everywhere = conflict_everywhere ? *conflict_everywhere & conflict : conflict;
  }
  if (!conflict_everywhere || !conflict_everywhere->any()) {
    diag.error(&source, m.formula_range, "the start positions satisfy no first step of the formula");
    return std::nullopt;
  }
  const std::size_t i = conflict_everywhere->lowest();
  const bool needs_true = initial.neg.test(i);
  const auto& p = m.propositions[i];
  const double h = barrier::proposition_value(m, i, x0);
  const std::string what = p.is_region() ? m.agents[static_cast<std::size_t>(p.agent)].name + " starts " +
                                               (needs_true ? "outside " : "inside ") +
                                               m.regions[static_cast<std::size_t>(p.region)].name
                                         : p.name + " is " + (needs_true ? "false" : "true");
  diag.error(&source, m.formula_range,
             "the formula requires " + literal_text(m, i, needs_true) + " at the start, but " + what +
                 " (h = " + fmt(h) + ")");
  return std::nullopt;
}

/// A candidate lasso's steps (between consecutive nodes; the first node read
/// the initial letter), and the automaton edges it takes into `found`.
std::pair<std::vector<Step>, std::vector<Step>> lasso_steps(const LassoSearch& search, const LassoSearch::Candidate& c,
                                                            std::uint32_t initial_state, PlanSearch& found) {
  std::vector<Step> prefix, cycle;
  for (std::size_t i = 0; i + 1 < c.prefix.size(); ++i)
    prefix.push_back({search.letter(c.prefix[i]), search.letter(c.prefix[i + 1]), search.state(c.prefix[i])});
  std::uint32_t at = c.prefix.back();
  for (std::uint32_t n : c.cycle) {
    cycle.push_back({search.letter(at), search.letter(n), search.state(at)});
    at = n;
  }
  found.lasso_edges = {{initial_state, search.state(c.prefix.front())}};
  std::vector<std::uint32_t> path = c.prefix;
  path.insert(path.end(), c.cycle.begin(), c.cycle.end());
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    found.lasso_edges.push_back({search.state(path[i]), search.state(path[i + 1])});
  return {std::move(prefix), std::move(cycle)};
}

}  // namespace

std::optional<PlanResult> build_plan(const Mission& m, const BuchiAutomaton& full, const BuchiAutomaton& negated,
                                     const SourceBuffer& source, Diagnostics& diag, const PlanOptions& options,
                                     Realizability& real) {
  auto at_formula = [&](std::string message) -> Diagnostic& {
    return diag.error(&source, m.formula_range, std::move(message));
  };
  if (full.edges[full.initial].empty()) {
    at_formula("unsatisfiable: the formula has no model, so no robot behaviour can satisfy it");
    return std::nullopt;
  }
  warn_unbounded_curvature(m, source, diag);
  NavigationBudget budget;
  Pruned pruned_result = prune_unrealizable(m, full, real, budget);
  const BuchiAutomaton& pruned = pruned_result.automaton;
  if (pruned.edges[pruned.initial].empty()) {
    explain_no_realizable_run(m, real, std::move(pruned_result.dropped), source, diag);
    return std::nullopt;
  }
  const std::vector<double> x0 = barrier::start_state(m);
  const std::optional<Cube> initial = initial_letter(m, pruned, x0, source, diag);
  if (!initial) return std::nullopt;
  LassoSearch search(pruned, m, real, *initial, options.set_aside);
  Plan plan;
  PlanSearch found;
  plan.automaton_states = full.num_states();
  plan.automaton_edges = full.num_edges();
  plan.pruned_edges = pruned_result.pruned;
  plan.doubtful_edges = pruned_result.doubtful;
  plan.initial_letter = to_letter(*initial);
  int tried = 0;
  struct Fallback {
    PlanResult result;
    Diagnostics diagnostics;
  };
  std::optional<Fallback> fallback;
  for (const auto& c : search.candidates()) {
    if (tried++ >= options.max_candidates) break;
    const auto [prefix, cycle] = lasso_steps(search, c, pruned.initial, found);
    plan.cost = c.cost;
    // Variants, simplest first: without empty steps, then with leave-before-
    // enter splits, then as found.
    std::vector<Step> short_prefix = prefix, short_cycle = cycle;
    drop_empty_steps(short_prefix, short_cycle);
    const std::pair<std::vector<Step>, std::vector<Step>> variants[] = {
        {short_prefix, short_cycle},
        {split_leave_enter(short_prefix, pruned), split_leave_enter(short_cycle, pruned)},
        {prefix, cycle},
        {split_leave_enter(prefix, pruned), split_leave_enter(cycle, pruned)}};
    for (const auto& [p, cy] : variants) {
      fill_plan(plan, p, cy, pruned);
      if (!check_plan(plan, negated, real)) {
        ++plan.lassos_rejected;
        continue;
      }
      found.automaton = pruned;
      if (!bodies_clear_at_start(m, plan, x0, options.held_agents, source, diag)) return std::nullopt;
      Diagnostics route_diag;
      Plan routed = plan;
      const std::size_t unproven = add_routes(m, routed, real, source, route_diag, budget);
      // Unrolling a cycle pass into the prefix keeps the word; check what is emitted.
      if (routed.prefix.size() != plan.prefix.size() && !check_plan(routed, negated, real)) {
        at_formula("internal error: the plan with its routes fails the plan check");
        return std::nullopt;
      }
      if (unproven == 0) {
        diag.append(route_diag);
        return PlanResult{std::move(routed), {std::move(found)}};
      }
      // A coupled constraint may not hold where this lasso needs it: keep
      // it in reserve and look for one without (the next candidate).
      if (!fallback) fallback.emplace(Fallback{PlanResult{std::move(routed), {found}}, std::move(route_diag)});
      break;
    }
  }
  if (fallback) {
    diag.append(fallback->diagnostics);
    return std::move(fallback->result);
  }
  if (tried == 0 && !options.set_aside.empty())
    at_formula("no plan found: no accepting run starts with a move other than those set aside");
  else
    at_formula("no plan found: " + std::to_string(plan.lassos_rejected) +
               " candidate lassos were tried and each allows traces that violate the formula");
  return std::nullopt;
}

}  // namespace ltl2cbf::plan
