#include "ltl2cbf/automata/buchi.hpp"

#include <algorithm>
#include <limits>
#include <map>

namespace ltl2cbf::automata {

std::size_t BuchiAutomaton::num_edges() const {
  std::size_t count = 0;
  std::vector<std::uint32_t> targets;
  for (const auto& out : edges) {
    if (out.size() <= 16) {  // few edges: quadratic, without allocation
      for (std::size_t i = 0; i < out.size(); ++i) {
        std::size_t j = 0;
        while (j < i && out[j].target != out[i].target) ++j;
        count += j == i;
      }
      continue;
    }
    targets.clear();
    for (const BuchiEdge& e : out) targets.push_back(e.target);
    std::sort(targets.begin(), targets.end());
    count += static_cast<std::size_t>(std::unique(targets.begin(), targets.end()) - targets.begin());
  }
  return count;
}

std::vector<std::pair<std::uint32_t, std::vector<Cube>>> BuchiAutomaton::merged_edges(std::uint32_t state) const {
  std::map<std::uint32_t, std::vector<Cube>> by_target;
  for (const BuchiEdge& e : edges[state]) by_target[e.target].push_back(e.label);
  std::vector<std::pair<std::uint32_t, std::vector<Cube>>> out;
  for (auto& [target, cubes] : by_target) out.emplace_back(target, simplify_dnf(std::move(cubes)));
  return out;
}

bool BuchiAutomaton::is_deterministic() const {
  for (std::uint32_t s = 0; s < num_states(); ++s) {
    const auto merged = merged_edges(s);
    for (std::size_t i = 0; i < merged.size(); ++i) {
      if (!pairwise_disjoint(merged[i].second)) return false;
      for (std::size_t j = i + 1; j < merged.size(); ++j)
        for (const Cube& a : merged[i].second)
          for (const Cube& b : merged[j].second)
            if ((a & b).satisfiable()) return false;
    }
  }
  return true;
}

bool BuchiAutomaton::is_complete() const {
  std::vector<Cube> labels;
  for (const auto& out : edges) {
    labels.clear();
    for (const BuchiEdge& e : out) labels.push_back(e.label);
    if (!is_tautology(labels)) return false;
  }
  return true;
}

BuchiAutomaton empty_automaton(std::vector<std::string> propositions) {
  BuchiAutomaton a;
  a.propositions = std::move(propositions);
  a.accepting = {false};
  a.edges.resize(1);
  return a;
}

std::vector<std::uint32_t> strongly_connected_components(const BuchiAutomaton& a, std::uint32_t& component_count) {
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  const std::size_t n = a.num_states();
  // Tarjan's algorithm, iterative. index, low and the stack share one
  // allocation (small automata are reduced many times per translation).
  std::vector<std::uint32_t> component(n, kNone);
  thread_local std::vector<std::uint32_t> scratch;
  scratch.resize(3 * n);
  std::uint32_t* const index = scratch.data();
  std::uint32_t* const low = index + n;
  std::uint32_t* const stack_base = low + n;
  std::fill(index, low, kNone);
  std::size_t stack_size = 0;
  // A state is on the stack while it has an index and no component yet.
  auto on_stack = [&](std::uint32_t t) { return component[t] == kNone; };
  struct Frame {
    std::uint32_t state;
    std::size_t next_edge;
  };
  thread_local std::vector<Frame> call;
  call.clear();
  std::uint32_t counter = 0;
  component_count = 0;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (index[root] != kNone) continue;
    call.push_back({root, 0});
    index[root] = low[root] = counter++;
    stack_base[stack_size++] = root;
    while (!call.empty()) {
      Frame& f = call.back();
      const auto& out = a.edges[f.state];
      if (f.next_edge < out.size()) {
        const std::uint32_t t = out[f.next_edge++].target;
        if (index[t] == kNone) {
          index[t] = low[t] = counter++;
          stack_base[stack_size++] = t;
          call.push_back({t, 0});
        } else if (on_stack(t)) {
          low[f.state] = std::min(low[f.state], index[t]);
        }
        continue;
      }
      const std::uint32_t s = f.state;
      call.pop_back();
      if (!call.empty()) low[call.back().state] = std::min(low[call.back().state], low[s]);
      if (low[s] == index[s]) {
        std::uint32_t t;
        do {
          t = stack_base[--stack_size];
          component[t] = component_count;
        } while (t != s);
        ++component_count;
      }
    }
  }
  return component;
}

bool accepts(const BuchiAutomaton& a, const LassoWord& word) {
  // Product states (q, i) over the word's positions; position i's successor is
  // i + 1, and the last position loops back to the start of the cycle.
  const std::size_t len = word.prefix.size() + word.cycle.size();
  if (word.cycle.empty()) return false;
  auto letter = [&](std::size_t i) -> const Bits& {
    return i < word.prefix.size() ? word.prefix[i] : word.cycle[i - word.prefix.size()];
  };
  auto next = [&](std::size_t i) { return i + 1 < len ? i + 1 : word.prefix.size(); };
  BuchiAutomaton product;
  const std::size_t n = a.num_states();
  product.accepting.assign(n * len, false);
  product.edges.resize(n * len);
  for (std::size_t q = 0; q < n; ++q)
    for (std::size_t i = 0; i < len; ++i) {
      const std::size_t id = q * len + i;
      product.accepting[id] = a.accepting[q];
      for (const BuchiEdge& e : a.edges[q])
        if (e.label.contains(letter(i)))
          product.edges[id].push_back({static_cast<std::uint32_t>(e.target * len + next(i)), Cube{}});
    }
  // Reachable from (initial, 0)?
  std::vector<bool> reached(n * len, false);
  std::vector<std::uint32_t> todo{static_cast<std::uint32_t>(a.initial * len)};
  reached[todo[0]] = true;
  while (!todo.empty()) {
    const std::uint32_t s = todo.back();
    todo.pop_back();
    for (const BuchiEdge& e : product.edges[s])
      if (!reached[e.target]) {
        reached[e.target] = true;
        todo.push_back(e.target);
      }
  }
  std::uint32_t count = 0;
  const auto scc = strongly_connected_components(product, count);
  std::vector<std::size_t> size(count, 0);
  std::vector<bool> has_accepting(count, false), has_cycle(count, false);
  for (std::size_t s = 0; s < product.num_states(); ++s) {
    ++size[scc[s]];
    if (reached[s] && product.accepting[s]) has_accepting[scc[s]] = true;
    for (const BuchiEdge& e : product.edges[s])
      if (scc[e.target] == scc[s]) has_cycle[scc[s]] = true;
  }
  for (std::size_t s = 0; s < product.num_states(); ++s)
    if (reached[s] && has_accepting[scc[s]] && has_cycle[scc[s]]) return true;
  return false;
}

}  // namespace ltl2cbf::automata
