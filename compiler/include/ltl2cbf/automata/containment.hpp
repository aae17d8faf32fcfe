// LTL simplification by language containment (Somenzi & Bloem, "Efficient
// Büchi automata from LTL formulae", CAV 2000, §3; as Spot's "containment
// checks" do): a ⇒ b is decided by translating a ∧ ¬b and testing the
// automaton for emptiness, and the rewrites below apply where it holds.
// Lives with the automata because it needs the translator; ltl/simplify.hpp
// holds the purely syntactic rules.
#pragma once

#include <cstddef>
#include <vector>

#include "ltl2cbf/automata/translate.hpp"

namespace ltl2cbf::automata {

struct ContainmentOptions {
  /// Language-containment checks (translations) at most; the remaining
  /// subformulas are left as they are.
  std::size_t max_checks = 8;
  /// Work budget of each check's construction (satisfiable()); a check that
  /// exceeds it counts as "no".
  std::uint64_t check_work = 200'000;
};

/// An equivalent formula, rewritten bottom-up where containment holds
/// (checks only between two temporal sides: a Boolean side rarely gains and
/// a check costs a construction; Boolean sides are left to the syntactic
/// rules):
///  - a ∨ b = b and a ∧ b = a when a ⇒ b;
///  - a U b = b and a W b = b when a ⇒ b; a U b = F b and a W b = true when ¬b ⇒ a;
///  - a R b = b and a M b = b when b ⇒ a; a R b = G b and a M b = false when b ⇒ ¬a.
/// `f` must be in negation normal form (ltl::to_nnf, ltl::simplify).
ltl::Formula simplify_by_containment(ltl::FormulaFactory& factory, ltl::Formula f,
                                     const std::vector<std::string>& propositions,
                                     const ContainmentOptions& options = {});

}  // namespace ltl2cbf::automata
