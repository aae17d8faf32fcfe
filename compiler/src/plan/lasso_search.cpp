#include "ltl2cbf/plan/lasso_search.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <set>
#include <utility>

namespace ltl2cbf::plan {

using automata::BuchiEdge;
using automata::Cube;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
/// A small cost per step, so that equal travel prefers fewer problems.
constexpr double kStepCost = 1e-3;

using Item = std::pair<double, std::uint32_t>;
using Queue = std::priority_queue<Item, std::vector<Item>, std::greater<>>;

/// Dijkstra from what `q` holds (d, pred set for it), not expanding `stop`
/// once it is reached (a cycle closed there does not go around again).
void run(const std::vector<std::vector<std::pair<std::uint32_t, double>>>& succ, std::vector<double>& d,
         std::vector<std::uint32_t>& pred, Queue& q, std::uint32_t stop) {
  std::vector<bool> done(d.size(), false);
  while (!q.empty()) {
    auto [dist, v] = q.top();
    q.pop();
    if (done[v] || dist > d[v]) continue;
    done[v] = true;
    if (v == stop) continue;
    for (auto [t, w] : succ[v])
      if (d[v] + w < d[t]) {
        d[t] = d[v] + w;
        pred[t] = v;
        q.push({d[t], t});
      }
  }
}

}  // namespace

LassoSearch::LassoSearch(const automata::BuchiAutomaton& a, const mission::Mission& m, geometry::Realizability& real,
                         const Cube& initial, std::vector<Cube> set_aside)
    : a_(a), m_(m), real_(real), set_aside_(std::move(set_aside)) {
  letters_.push_back(initial);
  // Positions of the initial letter are the agents' real start positions.
  std::vector<std::optional<mission::Vec2>> start;
  for (const auto& ag : m.agents) start.push_back(ag.start);
  positions_.push_back(start);
  for (const BuchiEdge& e : a.edges[a.initial])
    if (e.label.contains(initial.pos)) init_.push_back(node_id({e.target, 0}));
  for (std::size_t i = 0; i < nodes_.size(); ++i) expand(i);
}

std::vector<LassoSearch::Candidate> LassoSearch::candidates() const {
  const auto [from_init, pred_init] = dijkstra(init_);
  std::vector<Candidate> out;
  std::set<std::vector<std::uint32_t>> seen;
  for (std::uint32_t n = 0; n < nodes_.size(); ++n) {
    if (!a_.accepting[nodes_[n].state] || from_init[n] == kInf) continue;
    // Shortest cycle n → n.
    const auto [d, pred] = dijkstra_from_successors(n);
    if (d[n] == kInf) continue;
    std::vector<std::uint32_t> cyc{n};
    for (std::uint32_t v = pred[n]; v != n; v = pred[v]) cyc.push_back(v);
    std::reverse(cyc.begin(), cyc.end());  // n, ..., (back to n)
    // Entry: the cycle node with the cheapest prefix.
    std::size_t entry = 0;
    for (std::size_t k = 0; k < cyc.size(); ++k)
      if (from_init[cyc[k]] < from_init[cyc[entry]]) entry = k;
    std::rotate(cyc.begin(), cyc.begin() + static_cast<std::ptrdiff_t>(entry), cyc.end());
    std::vector<std::uint32_t> key = cyc;
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) continue;
    Candidate c;
    for (std::uint32_t v = cyc[0]; v != kNone; v = pred_init[v]) c.prefix.push_back(v);
    std::reverse(c.prefix.begin(), c.prefix.end());
    c.cycle.assign(cyc.begin() + 1, cyc.end());
    c.cycle.push_back(cyc[0]);
    c.cost = from_init[cyc[0]] + d[n];
    out.push_back(std::move(c));
  }
  std::stable_sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) { return x.cost < y.cost; });
  return out;
}

std::uint32_t LassoSearch::letter_id(const Cube& c) {
  auto [it, inserted] = letter_index_.emplace(c, static_cast<std::uint32_t>(letters_.size()));
  if (!inserted) return it->second;
  letters_.push_back(c);
  std::vector<std::optional<mission::Vec2>> pos;
  for (std::size_t a = 0; a < m_.agents.size(); ++a) {
    const auto [inside, outside] = real_.agent_literals(c, static_cast<int>(a));
    pos.push_back((inside | outside).any() ? real_.witness(static_cast<int>(a), inside, outside) : std::nullopt);
  }
  positions_.push_back(pos);
  return static_cast<std::uint32_t>(letters_.size() - 1);
}

std::uint32_t LassoSearch::node_id(Node n) {
  auto [it, inserted] = index_.emplace(n, static_cast<std::uint32_t>(nodes_.size()));
  if (inserted) {
    nodes_.push_back(n);
    succ_.emplace_back();
  }
  return it->second;
}

/// Estimated travel from letter `from` to letter `to`: agents whose
/// literals `to` changes move between the letters' witness points.
double LassoSearch::travel(std::uint32_t from, std::uint32_t to) const {
  if (letters_[from].implies(letters_[to])) return 0;  // already satisfied
  double cost = 0;
  for (std::size_t a = 0; a < m_.agents.size(); ++a) {
    const auto& p = positions_[from][a];
    const auto& q = positions_[to][a];
    if (p && q) cost += std::hypot(p->x - q->x, p->y - q->y);
  }
  return cost;
}

/// Whether the move from letter `from` to `to` is one the team stalled on:
/// still where it is now (letter 0, the initial one, satisfies `from`),
/// into a letter that asks again for a goal set aside.
bool LassoSearch::set_aside(std::uint32_t from, std::uint32_t to) const {
  if (set_aside_.empty() || !letters_[0].implies(letters_[from]) || letters_[0].implies(letters_[to])) return false;
  return std::any_of(set_aside_.begin(), set_aside_.end(),
                     [&](const Cube& goal) { return letters_[to].implies(goal); });
}

void LassoSearch::expand(std::size_t i) {
  const Node n = nodes_[i];
  for (const BuchiEdge& e : a_.edges[n.state]) {
    const std::uint32_t l = letter_id(e.label);
    if (set_aside(n.letter, l)) continue;
    const std::uint32_t target = node_id({e.target, l});
    succ_[i].push_back({target, travel(n.letter, l) + kStepCost});
  }
}

LassoSearch::Distances LassoSearch::dijkstra(const std::vector<std::uint32_t>& sources) const {
  std::vector<double> d(nodes_.size(), kInf);
  std::vector<std::uint32_t> pred(nodes_.size(), kNone);
  Queue q;
  for (std::uint32_t s : sources) {
    d[s] = 0;
    q.push({0, s});
  }
  run(succ_, d, pred, q, kNone);
  return {d, pred};
}

/// Distances from `n`'s successors, so that d[n] is the shortest cycle (it
/// stays infinite until reached again).
LassoSearch::Distances LassoSearch::dijkstra_from_successors(std::uint32_t n) const {
  std::vector<double> d(nodes_.size(), kInf);
  std::vector<std::uint32_t> pred(nodes_.size(), kNone);
  Queue q;
  for (auto [t, w] : succ_[n])
    if (w < d[t]) {
      d[t] = w;
      pred[t] = n;
      q.push({w, t});
    }
  run(succ_, d, pred, q, n);
  return {d, pred};
}

}  // namespace ltl2cbf::plan
