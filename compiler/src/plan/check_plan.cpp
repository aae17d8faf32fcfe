#include "ltl2cbf/plan/check_plan.hpp"

#include <cstddef>
#include <utility>
#include <vector>

#include "ltl2cbf/automata/cube.hpp"

namespace ltl2cbf::plan {

using automata::BuchiAutomaton;
using automata::BuchiEdge;
using automata::Cube;

namespace {

/// Definition 4's problem on cubes.
struct CubeProblem {
  Cube from, to, goal, safe;
};

}  // namespace

bool check_plan(const Plan& plan, const BuchiAutomaton& negated, geometry::Realizability& real) {
  // Plan automaton: state j runs problem j (prefix problems, then the cycle's).
  std::vector<CubeProblem> problems;
  const std::size_t props = negated.propositions.size();
  auto in_range = [&](const Letter& l) {
    for (const auto* v : {&l.pos, &l.neg})
      for (std::uint32_t i : *v)
        if (i >= props) return false;
    return true;
  };
  if (!in_range(plan.initial_letter)) return false;  // a letter over propositions the formula does not have
  for (std::size_t j = 0; j < plan.num_problems(); ++j) {
    const ReachProblem& r = plan.problem(j);
    for (const Letter* l : {&r.from, &r.to, &r.goal, &r.safe})
      if (!in_range(*l)) return false;
    problems.push_back({to_cube(r.from), to_cube(r.to), to_cube(r.goal), to_cube(r.safe)});
  }
  const Cube initial_letter = to_cube(plan.initial_letter);
  if (plan.cycle_problems.empty()) return false;
  const std::size_t first_cycle = plan.prefix_problems.size();
  const std::size_t k = problems.size();
  // State `pre` reads the initial letter as problem 0 would; state `done`
  // is entered each time the cycle's first problem completes (it then acts
  // as the next problem), and is the accepting one: a run that stays in a
  // problem for ever is not accepted.
  const std::size_t pre = k, done = k + 1;
  auto next = [&](std::size_t j) { return j + 1 < k ? j + 1 : first_cycle; };
  // Edges of plan state j: on `to` move on; on `safe` and not `to` stay.
  std::vector<std::vector<std::pair<Cube, std::size_t>>> plan_edges(k + 2);
  for (std::size_t j = 0; j < k; ++j) {
    // What the executor runs: keep Σ_j, move on at the first instant Γ_j ∧ Σ_j
    // holds (for the problems build_plan makes, Γ_j ∧ Σ_j ⇔ a_{j+1} ∧ Σ_j).
    const Cube ends = problems[j].goal & problems[j].safe;
    if (!ends.satisfiable() || !real.realizable(ends)) return false;  // a problem that can never end
    plan_edges[j].push_back({ends, j == first_cycle ? done : next(j)});
    for (Cube& stay : automata::subtract(problems[j].safe, {ends})) plan_edges[j].push_back({std::move(stay), j});
  }
  plan_edges[done] = plan_edges[next(first_cycle)];
  for (const auto& [cube, target] : plan_edges[0])
    if ((cube & initial_letter).satisfiable()) plan_edges[pre].push_back({cube & initial_letter, target});
  // Product with the automaton of ¬φ; accepting pairs need both marks on one cycle.
  const std::size_t nn = negated.num_states();
  BuchiAutomaton product;
  product.accepting.assign((k + 2) * nn, false);
  product.edges.resize((k + 2) * nn);
  std::vector<bool> reached((k + 2) * nn, false);
  std::vector<std::size_t> todo{pre * nn + negated.initial};
  reached[todo[0]] = true;
  while (!todo.empty()) {
    const std::size_t id = todo.back();
    todo.pop_back();
    const std::size_t s = id / nn, q = id % nn;
    for (const auto& [cube, s2] : plan_edges[s])
      for (const BuchiEdge& e : negated.edges[q]) {
        const Cube c = cube & e.label;
        if (!c.satisfiable() || !real.realizable(c)) continue;
        const std::size_t t = s2 * nn + e.target;
        product.edges[id].push_back({static_cast<std::uint32_t>(t), c});
        if (!reached[t]) {
          reached[t] = true;
          todo.push_back(t);
        }
      }
  }
  std::uint32_t count = 0;
  const auto scc = automata::strongly_connected_components(product, count);
  std::vector<bool> plan_acc(count, false), neg_acc(count, false), cyclic(count, false);
  for (std::size_t id = 0; id < product.num_states(); ++id) {
    if (!reached[id]) continue;
    for (const BuchiEdge& e : product.edges[id])
      if (scc[e.target] == scc[id]) cyclic[scc[id]] = true;
    if (id / nn == done) plan_acc[scc[id]] = true;
    if (negated.accepting[id % nn]) neg_acc[scc[id]] = true;
  }
  for (std::uint32_t c = 0; c < count; ++c)
    if (cyclic[c] && plan_acc[c] && neg_acc[c]) return false;  // a plan trace violates φ
  return true;
}

namespace {

/// What check_plan() reads of `plan` (its initial letter and its problems'
/// letters), kept to `keep`; the routes stay behind (copying them for every
/// part would cost the team's size each time).
Plan restricted_plan(const Plan& plan, const Bits& keep) {
  Plan out;
  out.initial_letter = plan.initial_letter.restricted_to(keep);
  const auto letters_of = [&](const std::vector<ReachProblem>& problems, std::vector<ReachProblem>& to) {
    for (const ReachProblem& r : problems) {
      ReachProblem q;
      q.from = r.from.restricted_to(keep);
      q.to = r.to.restricted_to(keep);
      q.goal = r.goal.restricted_to(keep);
      q.safe = r.safe.restricted_to(keep);
      to.push_back(std::move(q));
    }
  };
  letters_of(plan.prefix_problems, out.prefix_problems);
  letters_of(plan.cycle_problems, out.cycle_problems);
  return out;
}

}  // namespace

bool check_plan_part(const Plan& plan, const BuchiAutomaton& negated, geometry::Realizability& real) {
  Bits read;
  for (const auto& out : negated.edges)
    for (const BuchiEdge& e : out) read |= e.label.variables();
  return check_plan(restricted_plan(plan, read), negated, real) || check_plan(plan, negated, real);
}

}  // namespace ltl2cbf::plan
