// Edge labels: conjunctions of literals (cubes) over at most 64 atomic
// propositions, and disjunctions of cubes. Small and fast instead of BDDs:
// missions have a handful of propositions.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace ltl2cbf::automata {

/// The maximum number of atomic propositions of one automaton.
inline constexpr std::size_t kMaxPropositions = 64;

/// A conjunction of literals: proposition i is required true when bit i of
/// `pos` is set, required false when bit i of `neg` is set. The empty cube is
/// `true`; a cube with pos & neg != 0 is unsatisfiable (never stored).
struct Cube {
  std::uint64_t pos = 0;
  std::uint64_t neg = 0;

  friend bool operator==(Cube, Cube) = default;
  bool satisfiable() const { return (pos & neg) == 0; }
  bool is_true() const { return pos == 0 && neg == 0; }
  Cube operator&(Cube o) const { return {pos | o.pos, neg | o.neg}; }
  /// Every letter of this cube is a letter of `o`.
  bool implies(Cube o) const { return (o.pos & ~pos) == 0 && (o.neg & ~neg) == 0; }
  /// `letter` has bit i set when proposition i is true.
  bool contains(std::uint64_t letter) const { return (pos & ~letter) == 0 && (neg & letter) == 0; }
  bool operator<(Cube o) const { return pos != o.pos ? pos < o.pos : neg < o.neg; }
};

/// Whether every letter of `c` satisfies some cube of `dnf` (c ⇒ ∨dnf).
/// Shannon expansion on the propositions the cubes mention; exact.
bool implies(Cube c, std::span<const Cube> dnf);
/// Whether ∨dnf is valid.
inline bool is_tautology(std::span<const Cube> dnf) { return implies(Cube{}, dnf); }
/// Whether the cubes share no letter pairwise.
bool pairwise_disjoint(std::span<const Cube> cubes);
/// An equivalent, shorter disjunction: subsumed cubes removed, and cubes that
/// differ in one literal's sign merged (a&b | a&!b = a), to a fixpoint.
std::vector<Cube> simplify_dnf(std::vector<Cube> dnf);

/// The letters of `c` that no cube of `cover` has, as disjoint cubes.
std::vector<Cube> subtract(Cube c, const std::vector<Cube>& cover);

/// HOA label text over proposition indices: "0&!1 | 2", "t" for true.
std::string hoa_label(std::span<const Cube> dnf);
/// Readable label over names: "a & !b | c", "1" for true.
std::string named_label(std::span<const Cube> dnf, std::span<const std::string> names);

}  // namespace ltl2cbf::automata
