// Edge labels: conjunctions of literals (cubes) over any number of atomic
// propositions, and disjunctions of cubes. A cube stands for every letter
// that agrees with its literals, so a label over 100 propositions is one
// cube, not 2^100 letters. Small and fast instead of BDDs: labels of
// LTL-derived automata are short disjunctions, and sets of at most 64
// propositions never allocate.
#pragma once

#include <bit>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ltl2cbf/support/bits.hpp"

namespace ltl2cbf::automata {

/// A letter: the set of propositions that are true.
using Letter = Bits;

/// A conjunction of literals: proposition i is required true when i is in
/// `pos`, required false when i is in `neg`. The empty cube is `true`; a cube
/// with pos ∩ neg ≠ ∅ is unsatisfiable (never stored).
struct Cube {
  Bits pos;
  Bits neg;

  /// The cube of one literal.
  static Cube literal(std::size_t proposition, bool positive) {
    Cube c;
    (positive ? c.pos : c.neg).set(proposition);
    return c;
  }
  friend bool operator==(const Cube&, const Cube&) = default;
  bool satisfiable() const { return !pos.intersects(neg); }
  /// Whether some letter satisfies both cubes (each satisfiable).
  bool overlaps(const Cube& o) const { return !pos.intersects(o.neg) && !neg.intersects(o.pos); }
  bool is_true() const { return pos.none() && neg.none(); }
  /// The propositions the cube mentions.
  Bits variables() const { return pos | neg; }
  Cube operator&(const Cube& o) const { return {pos | o.pos, neg | o.neg}; }
  /// Every letter of this cube is a letter of `o`.
  bool implies(const Cube& o) const { return o.pos.subset_of(pos) && o.neg.subset_of(neg); }
  /// Whether `letter` (the true propositions) satisfies the cube.
  bool contains(const Letter& letter) const { return pos.subset_of(letter) && !neg.intersects(letter); }
  bool operator<(const Cube& o) const { return pos != o.pos ? pos < o.pos : neg < o.neg; }
};

/// Cubes over the first six propositions have their letters as one 64-bit
/// truth table (bit ℓ: letter ℓ, proposition i true when bit i of ℓ is):
/// then implication, cover and overlap are word operations.
inline constexpr std::size_t kTablePropositions = 6;
/// Whether `c` mentions only propositions below kTablePropositions.
inline bool has_table(const Cube& c) {
  return c.pos.words() == 1 && c.neg.words() == 1 && ((c.pos.word(0) | c.neg.word(0)) >> kTablePropositions) == 0;
}
/// The truth table of `c`; precondition has_table(c). Bits above bit 2^k − 1
/// repeat the pattern, so tables over k < 6 propositions compare as they are.
inline std::uint64_t truth_table(const Cube& c) {
  std::uint64_t t = ~std::uint64_t{0};
  for (std::uint64_t w = c.pos.word(0); w; w &= w - 1) t &= kTruthTableColumns[std::countr_zero(w)];
  for (std::uint64_t w = c.neg.word(0); w; w &= w - 1) t &= ~kTruthTableColumns[std::countr_zero(w)];
  return t;
}

/// Whether every letter of `c` satisfies some cube of `dnf` (c ⇒ ∨dnf).
/// Shannon expansion on the propositions the cubes mention; exact.
bool implies(const Cube& c, std::span<const Cube> dnf);
/// implies() within a work limit: `work` is decreased by the cubes it visits;
/// when it runs out the answer is unknown (nothing). For optional reductions
/// that may give up, never for a decision that must be exact.
std::optional<bool> implies_within(const Cube& c, std::span<const Cube> dnf, std::uint64_t& work);
/// Whether ∨dnf is valid.
inline bool is_tautology(std::span<const Cube> dnf) { return implies(Cube{}, dnf); }
/// Whether the cubes share no letter pairwise.
bool pairwise_disjoint(std::span<const Cube> cubes);
/// An equivalent, shorter disjunction: subsumed cubes removed, and cubes that
/// differ in one literal's sign merged (a&b | a&!b = a), to a fixpoint.
std::vector<Cube> simplify_dnf(std::vector<Cube> dnf);

/// Every prime implicant of ∨dnf (its Blake canonical form: the same letters,
/// each cube as large as it can be, and the same cubes however the letters
/// were written), by iterated consensus and absorption (Quine 1955); sorted.
/// Nothing when more than `most` cubes would be needed on the way (a function
/// can have exponentially many primes).
std::optional<std::vector<Cube>> prime_implicants(std::vector<Cube> dnf, std::size_t most);

/// The letters of `c` that no cube of `cover` has, as disjoint cubes.
std::vector<Cube> subtract(const Cube& c, const std::vector<Cube>& cover);

/// HOA label text over proposition indices: "0&!1 | 2", "t" for true.
std::string hoa_label(std::span<const Cube> dnf);
/// Readable label over names: "a & !b | c", "1" for true.
std::string named_label(std::span<const Cube> dnf, std::span<const std::string> names);

}  // namespace ltl2cbf::automata
