// State-based Büchi automata with cube-labelled edges, and the algorithms on
// them that every later pass shares (SCCs, emptiness on a lasso word).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ltl2cbf/automata/cube.hpp"
#include "ltl2cbf/ltl/evaluate.hpp"

namespace ltl2cbf::automata {

struct BuchiEdge {
  std::uint32_t target = 0;
  Cube label;
  friend bool operator==(const BuchiEdge&, const BuchiEdge&) = default;
};

/// A Büchi automaton over the letters 2^AP, AP = `propositions` (bit i of a
/// letter is proposition i). A run is accepting when it visits accepting
/// states infinitely often.
/// Invariants: `accepting.size() == edges.size() >= 1`, `initial` is a valid
/// state, every edge target is a valid state, every label is satisfiable.
/// Several edges may join the same two states (their labels are or-ed).
struct BuchiAutomaton {
  std::vector<std::string> propositions;
  std::uint32_t initial = 0;
  std::vector<bool> accepting;
  std::vector<std::vector<BuchiEdge>> edges;  ///< outgoing edges, per state

  std::size_t num_states() const { return accepting.size(); }
  /// Number of (source, target) pairs joined by at least one edge, as Spot
  /// and ltl2ba count edges.
  std::size_t num_edges() const;
  /// The or-ed label of every (source, target) pair, simplified; targets in
  /// increasing order.
  std::vector<std::pair<std::uint32_t, std::vector<Cube>>> merged_edges(std::uint32_t state) const;
  /// Whether at most one edge is enabled for each state and letter.
  bool is_deterministic() const;
  /// Whether every state has an enabled edge for every letter.
  bool is_complete() const;
  /// Same states, numbering, acceptance and edges in the same order.
  friend bool operator==(const BuchiAutomaton&, const BuchiAutomaton&) = default;
};

/// An automaton that accepts nothing (one non-accepting state, no edges).
BuchiAutomaton empty_automaton(std::vector<std::string> propositions);

/// Strongly connected components (Tarjan, iterative). Component ids are
/// returned per state; ids are in reverse topological order (an edge never
/// goes from a lower id to a higher one).
std::vector<std::uint32_t> strongly_connected_components(const BuchiAutomaton& a, std::uint32_t& component_count);

/// Ultimately periodic words, shared with the LTL evaluator.
using LassoWord = ltl::LassoWord;

/// Whether the automaton accepts the word: an accepting cycle in its product
/// with the lasso, reachable from the initial pair.
bool accepts(const BuchiAutomaton& a, const LassoWord& word);

/// accepts()' buffers, for a caller that checks many words: the check then
/// allocates nothing once they have grown.
struct LassoWorkspace {
  std::vector<Bits> step, live, reaching;
};
bool accepts(const BuchiAutomaton& a, const LassoWord& word, LassoWorkspace& work);

}  // namespace ltl2cbf::automata
