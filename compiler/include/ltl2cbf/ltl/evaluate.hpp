// Direct semantics of LTL on ultimately periodic words, independent of any
// automaton: the oracle the translator is tested against, and the monitor
// that checks simulated traces.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/support/bits.hpp"

namespace ltl2cbf::ltl {

/// An ultimately periodic word prefix · cycle^ω. A letter is the set of true
/// propositions (member i: proposition i holds). Precondition for evaluation: `cycle` is not empty.
struct LassoWord {
  std::vector<Bits> prefix;
  std::vector<Bits> cycle;
};

/// Whether `word` satisfies `f` (at position 0). `propositions[i]` names bit
/// i; a proposition not listed is false everywhere. U, F, M are least and R,
/// G, W greatest fixpoints, computed exactly over the lasso's positions.
bool evaluate(Formula f, const LassoWord& word, const std::vector<std::string>& propositions);

}  // namespace ltl2cbf::ltl
