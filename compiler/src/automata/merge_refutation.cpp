#include "ltl2cbf/automata/merge_refutation.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <utility>

namespace ltl2cbf::automata {
namespace {

constexpr std::uint32_t kNone = UINT32_MAX;

/// Shortest paths from one state, breadth first: per state, the state before
/// it and the label of the edge into it; `back` is the state whose edge
/// closes a shortest cycle through the source (kNone: none).
struct PathTree {
  std::uint32_t source = kNone;
  std::vector<std::uint32_t> before, distance;
  std::vector<Cube> label;
  std::uint32_t back = kNone;
  Cube back_label;
};

PathTree paths_from(const BuchiAutomaton& a, std::uint32_t source) {
  PathTree t;
  t.source = source;
  t.before.assign(a.num_states(), kNone);
  t.distance.assign(a.num_states(), kNone);
  t.label.resize(a.num_states());
  t.distance[source] = 0;
  std::vector<std::uint32_t> queue{source};
  for (std::size_t k = 0; k < queue.size(); ++k) {
    const std::uint32_t s = queue[k];
    for (const BuchiEdge& e : a.edges[s]) {
      if (e.target == source && t.back == kNone) t.back = s, t.back_label = e.label;
      if (t.distance[e.target] != kNone) continue;
      t.distance[e.target] = t.distance[s] + 1;
      t.before[e.target] = s;
      t.label[e.target] = e.label;
      queue.push_back(e.target);
    }
  }
  return t;
}

/// Appends the labels of the tree's path to `target` (reached) to `out`.
void append_path(const PathTree& t, std::uint32_t target, std::vector<Cube>& out) {
  const std::size_t from = out.size();
  for (std::uint32_t s = target; s != t.source; s = t.before[s]) out.push_back(t.label[s]);
  std::reverse(out.begin() + static_cast<std::ptrdiff_t>(from), out.end());
}

/// Whether a state on the tree's path to `target`, after the source, is accepting.
bool path_accepts(const BuchiAutomaton& a, const PathTree& t, std::uint32_t target) {
  for (std::uint32_t s = target; s != t.source; s = t.before[s])
    if (a.accepting[s]) return true;
  return false;
}

/// A lasso of labels; the words read one letter of each.
struct LabelLasso {
  std::vector<Cube> prefix, cycle;
};

class Refuter {
 public:
  // Trees and lassos are found when first asked for: the pairs tried often
  // stop at the first one no word refutes.
  explicit Refuter(const BuchiAutomaton& a)
      : a_(a), every_(Bits::first(a.propositions.size())), trees_(a.num_states()), lassos_(a.num_states()) {}

  /// Whether some word of the families in the header refutes merging q and
  /// r: each family with the smallest letter of every label (its positive
  /// literals), then with the largest (all but its negative ones).
  bool refutes(std::uint32_t q, std::uint32_t r) {
    const std::pair<std::uint32_t, std::uint32_t> orders[] = {{q, r}, {r, q}};
    for (const auto& [x, y] : orders)
      if (!reached(x)) return false;
    for (bool largest : {false, true}) {
      largest_ = largest;
      for (const auto& [x, y] : orders)
        if (!lasso(y).cycle.empty() && rejected(x, lasso(y).prefix, lasso(y).cycle)) return true;
      if (refuted_by_cycles(q, r)) return true;
    }
    return false;
  }

 private:
  const PathTree& tree(std::uint32_t s) {
    if (!trees_[s]) trees_[s] = paths_from(a_, s);
    return *trees_[s];
  }
  const LabelLasso& lasso(std::uint32_t y) {
    if (!lassos_[y]) lassos_[y] = accepting_lasso(y);
    return *lassos_[y];
  }
  bool reached(std::uint32_t s) { return tree(a_.initial).distance[s] != kNone; }

  /// The path from y to the nearest accepting state on a cycle, then that
  /// cycle; an empty cycle when there is none.
  LabelLasso accepting_lasso(std::uint32_t y) {
    const PathTree& from_y = tree(y);
    // Accepting states by distance from y, the first on a cycle.
    std::vector<std::uint32_t> candidates;
    for (std::uint32_t s = 0; s < a_.num_states(); ++s)
      if (a_.accepting[s] && from_y.distance[s] != kNone) candidates.push_back(s);
    std::stable_sort(candidates.begin(), candidates.end(),
                     [&](std::uint32_t s, std::uint32_t t) { return from_y.distance[s] < from_y.distance[t]; });
    LabelLasso lasso;
    for (std::uint32_t s : candidates) {
      const PathTree& from_s = tree(s);
      if (from_s.back == kNone) continue;
      append_path(tree(y), s, lasso.prefix);
      append_path(from_s, from_s.back, lasso.cycle);
      lasso.cycle.push_back(from_s.back_label);
      break;
    }
    return lasso;
  }

  void append_letters(const std::vector<Cube>& labels, std::vector<Letter>& out) const {
    for (const Cube& c : labels) out.push_back(largest_ ? every_ - c.neg : c.pos);
  }

  /// Whether `a` rejects u_x · prefix · cycle^ω, a letter of each label.
  bool rejected(std::uint32_t x, const std::vector<Cube>& prefix, const std::vector<Cube>& cycle) {
    labels_.clear();
    append_path(tree(a_.initial), x, labels_);
    labels_.insert(labels_.end(), prefix.begin(), prefix.end());
    word_.prefix.clear();
    word_.cycle.clear();
    append_letters(labels_, word_.prefix);
    append_letters(cycle, word_.cycle);
    return !accepts(a_, word_, work_);
  }

  /// u_x · (the shortest path from x into the merged state)^ω, for x and
  /// the target each of q and r: accepted by the merged automaton when the
  /// merged state or a state on the path is accepting (a cycle from x to
  /// itself only matters when the other state makes the merged one so).
  bool refuted_by_cycles(std::uint32_t q, std::uint32_t r) {
    const bool merged_accepting = a_.accepting[q] || a_.accepting[r];
    const std::pair<std::uint32_t, std::uint32_t> paths[] = {{q, r}, {r, q}, {q, q}, {r, r}};
    for (const auto& [x, y] : paths) {
      const PathTree& t = tree(x);
      cycle_.clear();
      if (x == y) {
        if (a_.accepting[x] || !merged_accepting || t.back == kNone) continue;
        append_path(t, t.back, cycle_);
        cycle_.push_back(t.back_label);
      } else {
        if (t.distance[y] == kNone || !(merged_accepting || path_accepts(a_, t, y))) continue;
        append_path(t, y, cycle_);
      }
      if (rejected(x, {}, cycle_)) return true;
    }
    return false;
  }

  const BuchiAutomaton& a_;
  const Bits every_;  ///< every proposition
  std::vector<std::optional<PathTree>> trees_;
  std::vector<std::optional<LabelLasso>> lassos_;
  bool largest_ = false;              ///< the letters read: each label's largest, or its smallest
  std::vector<Cube> labels_, cycle_;  ///< the labels of the word being built
  LassoWord word_;                    ///< the word being tried
  LassoWorkspace work_;
};

}  // namespace

MergeRefutations refute_merges_by_words(const BuchiAutomaton& a) {
  const std::size_t n = a.num_states();
  MergeRefutations out;
  out.refuted.assign(n * n, 0);
  if (n < 2) return out;
  Refuter refuter(a);
  for (std::uint32_t q = 0; q < n; ++q)
    for (std::uint32_t r = q + 1; r < n; ++r) {
      if (!refuter.refutes(q, r)) return out;
      out.refuted[q * n + r] = out.refuted[r * n + q] = 1;
    }
  out.all = true;
  return out;
}

}  // namespace ltl2cbf::automata
