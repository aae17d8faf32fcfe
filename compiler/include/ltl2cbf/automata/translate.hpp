// LTL → state-based Büchi automaton, after Gastin & Oddoux, "Fast LTL to
// Büchi automata translation" (CAV 2001): the formula becomes a very weak
// alternating automaton (one state per temporal subformula), then a
// transition-based generalized Büchi automaton (one state per set of those,
// built on the fly, with their dominance simplifications), then a state-based
// Büchi automaton by an SCC-aware degeneralization; postprocess.hpp reduces it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/ltl/formula.hpp"

namespace ltl2cbf::automata {

struct TranslateOptions {
  bool simplify_formula = true;  ///< rewrite with ltl::simplify first
  bool postprocess = true;       ///< SCC pruning and direct-simulation reduction
  /// Limit on generalized-automaton states; beyond it translation fails with
  /// an error instead of exhausting time or memory.
  std::size_t max_states = 200000;
};

struct TranslationResult {
  std::optional<BuchiAutomaton> automaton;  ///< empty on error
  std::string error;                        ///< why, when there is no automaton
};

/// Translates `formula` (any next-free formula of `factory`) into a Büchi
/// automaton over `propositions`, which must list every atomic proposition of
/// the formula (extra ones are kept and unused). The automaton accepts exactly
/// the words that satisfy the formula.
/// Fails (with `error` set) when there are more than 64 propositions or more
/// than 64 temporal subformulas, or when `max_states` is exceeded.
TranslationResult translate(ltl::FormulaFactory& factory, ltl::Formula formula,
                            const std::vector<std::string>& propositions,
                            const TranslateOptions& options = {});

}  // namespace ltl2cbf::automata
