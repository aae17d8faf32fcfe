#include "ltl2cbf/automata/merge.hpp"

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "ltl2cbf/automata/postprocess.hpp"

namespace ltl2cbf::automata {
namespace {

constexpr std::uint32_t kNone = UINT32_MAX;

/// A partition of an automaton's states into merged classes, and the check of
/// one more merge against the complement's automaton. A class is named by
/// the index of its first state. The buffers of the product walk are kept
/// across checks, so a check allocates nothing once they have grown.
class MergeSearch {
 public:
  MergeSearch(const BuchiAutomaton& a, const BuchiAutomaton& negation, std::uint64_t work,
              const std::vector<char>& refuted)
      : a_(a),
        n_(negation),
        work_(work),
        class_of_(a.num_states()),
        members_(a.num_states()),
        accepting_(a.num_states()),
        failed_(refuted.size() == a.num_states() * a.num_states()
                    ? refuted
                    : std::vector<char>(a.num_states() * a.num_states(), 0)),
        id_(a.num_states() * negation.num_states(), kNone),
        step_begin_(a.num_states() * negation.num_states(), kNone),
        step_end_(a.num_states() * negation.num_states(), kNone) {
    for (std::uint32_t s = 0; s < a.num_states(); ++s) {
      class_of_[s] = s;
      members_[s] = {s};
      accepting_[s] = a.accepting[s];
    }
  }

  bool exhausted() const { return work_ == 0; }

  /// Merges the classes of q and r if the language stays the same; whether it did.
  bool try_merge(std::uint32_t q, std::uint32_t r) {
    const std::uint32_t x = std::min(class_of_[q], class_of_[r]), y = std::max(class_of_[q], class_of_[r]);
    if (x == y) return false;
    const std::size_t n = a_.num_states();
    for (std::uint32_t mx : members_[x])
      for (std::uint32_t my : members_[y])
        if (failed_[mx * n + my]) return false;
    x_ = x, y_ = y;
    const std::optional<bool> disjoint = candidate_disjoint();
    x_ = y_ = kNone;
    if (disjoint == true) {
      for (std::uint32_t m : members_[y]) class_of_[m] = x;
      members_[x].insert(members_[x].end(), members_[y].begin(), members_[y].end());
      members_[y].clear();
      accepting_[x] = accepting_[x] || accepting_[y];
      return true;
    }
    if (disjoint == false)  // fails for every coarser partition too
      for (std::uint32_t mx : members_[x])
        for (std::uint32_t my : members_[y]) failed_[mx * n + my] = failed_[my * n + mx] = 1;
    return false;
  }

  /// The quotient by the partition, pruned.
  BuchiAutomaton quotient() const {
    std::vector<std::uint32_t> new_id(a_.num_states(), kNone);
    std::uint32_t count = 0;
    for (std::uint32_t c = 0; c < a_.num_states(); ++c)
      if (!members_[c].empty()) new_id[c] = count++;
    BuchiAutomaton m;
    m.propositions = a_.propositions;
    m.initial = new_id[class_of_[a_.initial]];
    m.accepting.assign(count, false);
    m.edges.resize(count);
    for (std::uint32_t s = 0; s < a_.num_states(); ++s) {
      const std::uint32_t c = new_id[class_of_[s]];
      if (a_.accepting[s]) m.accepting[c] = true;
      for (const BuchiEdge& e : a_.edges[s]) {
        BuchiEdge moved{new_id[class_of_[e.target]], e.label};
        auto& out = m.edges[c];
        if (std::none_of(out.begin(), out.end(),
                         [&](const BuchiEdge& o) { return o.target == moved.target && o.label == moved.label; }))
          out.push_back(std::move(moved));
      }
    }
    return remove_useless_states(std::move(m));
  }

 private:
  /// The class of s in the candidate partition (class y_ joined to x_).
  std::uint32_t class_in_candidate(std::uint32_t s) const {
    const std::uint32_t c = class_of_[s];
    return c == y_ ? x_ : c;
  }

  /// Appends the successors of product node k (each a node, numbered when
  /// first seen); false when the work budget ran out.
  bool expand(std::uint32_t k) {
    successor_begin_[k] = static_cast<std::uint32_t>(successors_.size());
    const auto [c, m] = nodes_[k];
    for (std::uint32_t part : {c, c == x_ ? y_ : kNone}) {
      if (part == kNone) continue;
      for (std::uint32_t s : members_[part]) {
        if (!steps_known(s, m)) return false;
        const std::size_t at = s * n_.num_states() + m;
        if (work_ < step_end_[at] - step_begin_[at]) return false;
        work_ -= step_end_[at] - step_begin_[at];
        for (std::uint32_t i = step_begin_[at]; i < step_end_[at]; ++i)
          successors_.push_back(node(class_in_candidate(steps_[i].first), steps_[i].second));
      }
    }
    successor_end_[k] = static_cast<std::uint32_t>(successors_.size());
    return true;
  }

  /// The steps of the plain product from (s, m): pairs of targets of edges
  /// whose labels share a letter, the same for every candidate, so found once
  /// (and charged to the budget once); false when the budget runs out.
  bool steps_known(std::uint32_t s, std::uint32_t m) {
    const std::size_t at = s * n_.num_states() + m;
    if (step_begin_[at] != kNone) return true;
    const std::uint64_t cost = a_.edges[s].size() * n_.edges[m].size() + 1;
    if (work_ < cost) return false;
    work_ -= cost;
    step_begin_[at] = static_cast<std::uint32_t>(steps_.size());
    for (const BuchiEdge& e : a_.edges[s])
      for (const BuchiEdge& f : n_.edges[m])
        if (e.label.overlaps(f.label)) steps_.emplace_back(e.target, f.target);
    step_end_[at] = static_cast<std::uint32_t>(steps_.size());
    return true;
  }

  std::uint32_t node(std::uint32_t c, std::uint32_t m) {
    std::uint32_t& k = id_[c * n_.num_states() + m];
    if (k == kNone) {
      k = static_cast<std::uint32_t>(nodes_.size());
      nodes_.emplace_back(c, m);
      successor_begin_.push_back(0);
      successor_end_.push_back(0);
      index_.push_back(kNone);
      low_.push_back(0);
      on_stack_.push_back(0);
    }
    return k;
  }

  /// Whether the candidate quotient and the complement's automaton share no
  /// word; nothing when the work budget runs out. Tarjan's SCCs over their
  /// product, built as the search reaches it, stopping at the first SCC that
  /// has a cycle, a state accepting in the quotient and one accepting in the
  /// complement's automaton (most candidates fail, and fail early).
  std::optional<bool> candidate_disjoint() {
    nodes_.clear();
    successors_.clear();
    successor_begin_.clear();
    successor_end_.clear();
    index_.clear();
    low_.clear();
    on_stack_.clear();
    stack_.clear();
    calls_.clear();
    const std::optional<bool> answer = search();
    for (const auto& [c, m] : nodes_) id_[c * n_.num_states() + m] = kNone;
    return answer;
  }

  std::optional<bool> search() {
    std::uint32_t next_index = 0;
    const auto enter = [&](std::uint32_t v) {
      index_[v] = low_[v] = next_index++;
      stack_.push_back(v);
      on_stack_[v] = 1;
      calls_.emplace_back(v, 0);
      return expand(v);
    };
    if (!enter(node(class_in_candidate(a_.initial), n_.initial))) return std::nullopt;
    while (!calls_.empty()) {
      const std::uint32_t v = calls_.back().first;
      const std::uint32_t pos = successor_begin_[v] + calls_.back().second;
      if (pos < successor_end_[v]) {
        ++calls_.back().second;
        const std::uint32_t w = successors_[pos];
        if (index_[w] == kNone) {
          if (!enter(w)) return std::nullopt;
        } else if (on_stack_[w]) {
          low_[v] = std::min(low_[v], index_[w]);
        }
        continue;
      }
      calls_.pop_back();
      if (!calls_.empty()) low_[calls_.back().first] = std::min(low_[calls_.back().first], low_[v]);
      if (low_[v] == index_[v] && component_accepts(v)) return false;
    }
    return true;
  }

  bool accepting_in_candidate(std::uint32_t c) const { return accepting_[c] || (c == x_ && accepting_[y_]); }

  /// Pops the component rooted at `root` off the stack; whether it has a
  /// cycle and both kinds of accepting states.
  bool component_accepts(std::uint32_t root) {
    bool accepting_a = false, accepting_n = false, cyclic = false;
    std::size_t size = 0;
    std::uint32_t w = kNone;
    do {
      w = stack_.back();
      stack_.pop_back();
      on_stack_[w] = 0;
      ++size;
      accepting_a = accepting_a || accepting_in_candidate(nodes_[w].first);
      accepting_n = accepting_n || n_.accepting[nodes_[w].second];
      for (std::uint32_t p = successor_begin_[w]; p < successor_end_[w] && !cyclic; ++p) cyclic = successors_[p] == w;
    } while (w != root);
    return (cyclic || size > 1) && accepting_a && accepting_n;
  }

  const BuchiAutomaton& a_;
  const BuchiAutomaton& n_;
  std::uint64_t work_;
  std::vector<std::uint32_t> class_of_;
  std::vector<std::vector<std::uint32_t>> members_;  ///< per class (empty once merged into another)
  std::vector<char> accepting_;                      ///< per class
  std::vector<char> failed_;                         ///< pairs of states no merge may join
  std::uint32_t x_ = kNone, y_ = kNone;              ///< the candidate merge: class y_ into x_
  // The product walk: nodes (class, state of the complement's automaton),
  // their successors in one array (node k's at successor_begin_[k] ...
  // successor_end_[k]), and Tarjan's buffers; calls_ holds (node, successors
  // visited).
  std::vector<std::uint32_t> id_;
  // Steps of the plain product per (state, complement state), in steps_.
  std::vector<std::uint32_t> step_begin_, step_end_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> steps_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> nodes_;
  std::vector<std::uint32_t> successors_, successor_begin_, successor_end_;
  std::vector<std::uint32_t> index_, low_, stack_;
  std::vector<char> on_stack_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> calls_;
};

}  // namespace

BuchiAutomaton merge_states(const BuchiAutomaton& a, const BuchiAutomaton& negation, std::uint64_t max_work,
                            const std::vector<char>& refuted) {
  // The walk's table has a slot per pair of states.
  if (a.num_states() < 2 || a.num_states() * negation.num_states() > (std::size_t{1} << 20)) return a;
  MergeSearch search(a, negation, max_work, refuted);
  bool merged = false;
  for (std::uint32_t q = 0; q < a.num_states() && !search.exhausted(); ++q)
    for (std::uint32_t r = q + 1; r < a.num_states() && !search.exhausted(); ++r)
      merged = search.try_merge(q, r) || merged;
  return merged ? search.quotient() : a;
}

}  // namespace ltl2cbf::automata
