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
  LassoWorkspace work;
  return accepts(a, word, work);
}

bool accepts(const BuchiAutomaton& a, const LassoWord& word, LassoWorkspace& work) {
  // Product nodes (q, i) over the word's positions, as one set of states per
  // position; position i's successor is i + 1, and the last position loops
  // back to the start of the cycle.
  if (word.cycle.empty() || a.num_states() == 0) return false;
  const std::size_t n = a.num_states(), start = word.prefix.size(), len = start + word.cycle.size();
  const auto next = [&](std::size_t i) { return i + 1 < len ? i + 1 : start; };
  std::vector<Bits>& step = work.step;  // targets of q at position i: step[i * n + q]
  step.assign(len * n, Bits{});
  for (std::size_t i = 0; i < len; ++i) {
    const Bits& letter = i < start ? word.prefix[i] : word.cycle[i - start];
    for (std::size_t q = 0; q < n; ++q)
      for (const BuchiEdge& e : a.edges[q])
        if (e.label.contains(letter)) step[i * n + q].set(e.target);
  }
  const auto post = [&](const Bits& states, std::size_t i) {
    Bits out;
    states.for_each([&](std::size_t q) { out |= step[i * n + q]; });
    return out;
  };
  // The nodes reachable from (initial, 0).
  std::vector<Bits>& live = work.live;
  live.assign(len, Bits{});
  live[0].set(a.initial);
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t i = 0; i < len; ++i) {
      const Bits more = post(live[i], i) - live[next(i)];
      if (more.any()) live[next(i)] |= more, grew = true;
    }
  }
  // Büchi emptiness as a greatest fixpoint over the cycle's positions (the
  // prefix's lie on no cycle): keep the nodes that reach, in one step or
  // more, an accepting node still kept. What remains has an accepting run.
  Bits accepting;
  for (std::size_t q = 0; q < n; ++q)
    if (a.accepting[q]) accepting.set(q);
  for (std::size_t i = 0; i < start; ++i) live[i] = Bits{};
  for (bool shrank = true; shrank;) {
    std::vector<Bits>& reaching = work.reaching;  // nodes of `live` reaching an accepting node of `live`
    reaching.assign(len, Bits{});
    for (bool grew = true; grew;) {
      grew = false;
      for (std::size_t i = start; i < len; ++i) {
        const Bits goal = (live[next(i)] & accepting) | reaching[next(i)];
        live[i].for_each([&](std::size_t q) {
          if (!reaching[i].test(q) && step[i * n + q].intersects(goal)) reaching[i].set(q), grew = true;
        });
      }
    }
    shrank = reaching != live;
    live.swap(reaching);
  }
  return std::any_of(live.begin() + static_cast<std::ptrdiff_t>(start), live.end(),
                     [](const Bits& b) { return b.any(); });
}

}  // namespace ltl2cbf::automata
