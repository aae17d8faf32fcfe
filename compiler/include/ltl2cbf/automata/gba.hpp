// Transition-based generalized Büchi automata: what the translation
// (translate.hpp) builds from the alternating automaton before it
// degeneralizes them (degeneralize.hpp). An edge is in acceptance set k for
// all of its letters, for some of them (a DNF within the label), or for none.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ltl2cbf/automata/cube.hpp"
#include "ltl2cbf/support/bits.hpp"

namespace ltl2cbf::automata {

/// Acceptance set `set`'s letters on one edge, when only some of the label's
/// letters fulfil its eventuality.
struct PartialAcceptance {
  int set;
  std::vector<Cube> letters;
  friend bool operator==(const PartialAcceptance&, const PartialAcceptance&) = default;
};

struct GbaEdge {
  Cube label;
  std::uint32_t target;
  Bits acc;                                ///< member k: every letter of the label is in acceptance set k
  std::vector<PartialAcceptance> partial;  ///< sets that only some letters are in (sorted by set)
  friend bool operator==(const GbaEdge&, const GbaEdge&) = default;

  /// The letters of this edge in set k: all (full), some (a DNF) or none.
  const std::vector<Cube>* letters_in(int k) const {
    for (const auto& p : partial)
      if (p.set == k) return &p.letters;
    return nullptr;
  }
  bool full(int k) const { return acc.test(static_cast<std::size_t>(k)); }
  bool any(int k) const { return full(k) || letters_in(k) != nullptr; }
};

/// State 0 is initial; edges[s] leave state s.
struct GeneralizedBuchi {
  std::vector<std::vector<GbaEdge>> edges;
  std::size_t acceptance_sets = 0;
};

/// Whether on edge e every letter in set k is also in set j.
bool acceptance_implies(const GbaEdge& e, int k, int j);

/// Whether on edge i's letters edge j accepts at least what i accepts, in each
/// of the first `sets` acceptance sets.
bool acceptance_covers(const GbaEdge& j, const GbaEdge& i, std::size_t sets);

}  // namespace ltl2cbf::automata
