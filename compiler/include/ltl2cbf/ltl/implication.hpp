// Implications between LTL formulas, and the rewrites they allow (Somenzi &
// Bloem, "Efficient Büchi automata from LTL formulae", CAV 2000, §3; the
// rules of Spot's simplifier under "synt_impl" and "containment_checks").
#pragma once

#include <functional>
#include <utility>

#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/support/flat_map.hpp"

namespace ltl2cbf::ltl {

/// Decides a ⇒ b from the formulas' shapes: Boolean sides by their truth
/// tables (when together they mention at most 8 propositions), temporal ones
/// by structural rules (a ⇒ F b when a ⇒ b; a U b ⇒ c U d when a ⇒ c and
/// b ⇒ d; ...). Sound, not complete: false means "not shown". Inputs in
/// negation normal form. Results are memoised for the object's lifetime, and
/// the structural rules take at most 200 000 steps over it (then nothing
/// more is shown): time stays bounded on huge formulas.
class SyntacticImplication {
 public:
  bool operator()(Formula a, Formula b);

 private:
  bool compute(Formula a, Formula b);
  static constexpr std::size_t kMaxSteps = 200000;
  struct PairHash {
    std::size_t operator()(const std::pair<Formula, Formula>& p) const;
  };
  FlatMap<std::pair<Formula, Formula>, bool, PairHash> memo_;
  std::size_t steps_ = 0;  ///< structural steps taken (past kMaxSteps nothing more is shown)
};

/// One node of `f` (in negation normal form) rewritten by implications
/// between its operands, decided by `implies` (each call a ⇒ b):
/// a ∨ b = b and a ∧ b = a when a ⇒ b; a ∨ b = true when ¬a ⇒ b and
/// a ∧ b = false when a ⇒ ¬b; a U b = a W b = b when a ⇒ b, a U b = F b and
/// a W b = true when ¬b ⇒ a, a U b = F b also when F b ⇒ a; a R b = a M b = b
/// when b ⇒ a, a R b = G b and a M b = false when b ⇒ ¬a, a R b = G b also
/// when a ⇒ G b. Returns `f` when no rule applies; the result
/// is never larger than `f`. `negation` gives a formula's negation in
/// negation normal form (to_nnf of its negation; callers that rewrite many
/// nodes pass a memoised one).
Formula rewrite_by_implication(FormulaFactory& factory, Formula f, const std::function<bool(Formula, Formula)>& implies,
                               const std::function<Formula(Formula)>& negation);

}  // namespace ltl2cbf::ltl
