#include "ltl2cbf/automata/degeneralize.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace ltl2cbf::automata {
namespace {

/// Per SCC of the generalized automaton: the acceptance sets to count, in
/// order, or "rejecting" (no inner edge, or some set on none of them).
struct SccCounts {
  std::vector<std::uint32_t> scc;  ///< component of each state
  std::vector<std::vector<int>> levels;
  std::vector<bool> rejecting;
};

/// The SCCs of the automaton's graph (labels do not matter).
std::vector<std::uint32_t> components(const GeneralizedBuchi& gba, std::uint32_t& count) {
  BuchiAutomaton shape;
  shape.accepting.assign(gba.edges.size(), false);
  shape.edges.resize(gba.edges.size());
  for (std::size_t s = 0; s < gba.edges.size(); ++s)
    for (const GbaEdge& e : gba.edges[s]) shape.edges[s].push_back({e.target, e.label});
  return strongly_connected_components(shape, count);
}

/// Of `candidates` (in counting order), drops each set that holds on every
/// inner letter carrying another still-counted set: it is implied there.
std::vector<int> without_implied(std::vector<int> candidates, const std::vector<const GbaEdge*>& inner) {
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const int j = candidates[i];
    bool implied = false;
    for (std::size_t x = 0; x < candidates.size() && !implied; ++x) {
      const int k = candidates[x];
      if (k == j || k < 0) continue;
      bool subset_of_j = true;
      for (const GbaEdge* e : inner)
        if (!acceptance_implies(*e, k, j)) {
          subset_of_j = false;
          break;
        }
      implied = subset_of_j;
    }
    if (implied) candidates[i] = -1;  // dropped; later sets cannot rely on it
  }
  std::vector<int> kept;
  for (int k : candidates)
    if (k >= 0) kept.push_back(k);
  return kept;
}

SccCounts count_sets(const GeneralizedBuchi& gba, const std::vector<int>& order) {
  SccCounts out;
  std::uint32_t count = 0;
  out.scc = components(gba, count);
  const Bits all = Bits::first(gba.acceptance_sets);
  std::vector<Bits> some(count), every(count, all);
  std::vector<std::vector<const GbaEdge*>> inner(count);
  for (std::size_t s = 0; s < gba.edges.size(); ++s)
    for (const GbaEdge& e : gba.edges[s]) {
      const std::uint32_t c = out.scc[s];
      if (out.scc[e.target] != c) continue;
      some[c] |= e.acc;
      for (const auto& p : e.partial) some[c].set(static_cast<std::size_t>(p.set));
      every[c] &= e.acc;
      inner[c].push_back(&e);
    }
  out.levels.resize(count);
  out.rejecting.assign(count, false);
  for (std::uint32_t c = 0; c < count; ++c) {
    if (inner[c].empty() || !all.subset_of(some[c])) {
      out.rejecting[c] = true;
      continue;
    }
    std::vector<int> candidates;
    for (int k : order)
      if (!every[c].test(static_cast<std::size_t>(k))) candidates.push_back(k);
    out.levels[c] = without_implied(std::move(candidates), inner[c]);
  }
  return out;
}

/// The product automaton (state, level) under construction.
class Counter {
 public:
  Counter(const GeneralizedBuchi& gba, const SccCounts& counts, const std::vector<std::string>& propositions)
      : gba_(gba), counts_(counts) {
    ba_.propositions = propositions;
    for (const auto& lv : counts.levels) levels_ = std::max(levels_, lv.size() + 1);
    id_of_.assign(gba.edges.size() * levels_, kNoState);
  }

  BuchiAutomaton run() {
    // Entering an SCC (or staying in a rejecting one) starts its count at 0.
    ba_.initial = state_for(0, 0);
    for (std::size_t i = 0; i < todo_.size(); ++i) {
      const auto [q, level] = todo_[i];
      const std::uint32_t c = counts_.scc[q];
      for (const GbaEdge& e : gba_.edges[q]) {
        if (counts_.scc[e.target] == c && !counts_.rejecting[c]) {
          count_along(i, e, counts_.levels[c], level);
          continue;
        }
        const std::uint32_t t = state_for(e.target, 0);  // (before indexing edges: it may grow them)
        ba_.edges[i].push_back({t, e.label});
      }
    }
    return std::move(ba_);
  }

 private:
  std::uint32_t state_for(std::uint32_t q, std::uint32_t level) {
    std::uint32_t& id = id_of_[q * levels_ + level];
    if (id == kNoState) {
      id = static_cast<std::uint32_t>(todo_.size());
      todo_.emplace_back(q, level);
      const std::uint32_t c = counts_.scc[q];
      ba_.accepting.push_back(!counts_.rejecting[c] && level == counts_.levels[c].size());
      ba_.edges.emplace_back();
    }
    return id;
  }

  /// Edge e inside a counting SCC, from product state `from` at `level`: the
  /// letters that fulfil the awaited set move on to the next one, and so on;
  /// the others stay at their level.
  void count_along(std::size_t from, const GbaEdge& e, const std::vector<int>& lv, std::uint32_t level) {
    // Most edges are in each awaited set for all their letters or for none:
    // they move on by whole levels and keep their label.
    std::uint32_t l = level == lv.size() ? 0 : level;
    while (l < lv.size() && e.full(lv[l])) ++l;
    if (l == lv.size() || !e.any(lv[l])) {
      const std::uint32_t t = state_for(e.target, l);
      ba_.edges[from].push_back({t, e.label});
      return;
    }
    std::vector<std::pair<std::vector<Cube>, std::uint32_t>> pending{{{e.label}, level == lv.size() ? 0 : level}};
    const auto emit = [&](const std::vector<Cube>& letters, std::uint32_t at) {
      const std::uint32_t t = state_for(e.target, at);
      for (const Cube& cube : simplify_dnf(letters)) ba_.edges[from].push_back({t, cube});
    };
    while (!pending.empty()) {
      auto [letters, l] = std::move(pending.back());
      pending.pop_back();
      if (l == lv.size() || !e.any(lv[l])) {
        emit(letters, l);
        continue;
      }
      if (e.full(lv[l])) {
        pending.push_back({std::move(letters), l + 1});
        continue;
      }
      const std::vector<Cube>& in = *e.letters_in(lv[l]);
      std::vector<Cube> yes, no;
      for (const Cube& x : letters) {
        for (const Cube& y : in)
          if ((x & y).satisfiable()) yes.push_back(x & y);
        const auto rest = subtract(x, in);
        no.insert(no.end(), rest.begin(), rest.end());
      }
      if (!no.empty()) emit(no, l);
      if (!yes.empty()) pending.push_back({std::move(yes), l + 1});
    }
  }

  const GeneralizedBuchi& gba_;
  const SccCounts& counts_;
  BuchiAutomaton ba_;
  static constexpr std::uint32_t kNoState = UINT32_MAX;
  std::size_t levels_ = 1;            ///< most levels of an SCC, plus one
  std::vector<std::uint32_t> id_of_;  ///< product state of (q, level) at q·levels_ + level
  std::vector<std::pair<std::uint32_t, std::uint32_t>> todo_;
};

}  // namespace

BuchiAutomaton degeneralize(const GeneralizedBuchi& gba, const std::vector<std::string>& propositions,
                            const std::vector<int>& order) {
  const SccCounts counts = count_sets(gba, order);
  return Counter(gba, counts, propositions).run();
}

}  // namespace ltl2cbf::automata
