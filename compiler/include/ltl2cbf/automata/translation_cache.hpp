// Translations a compilation repeats, done once: parts of a mission that
// differ only in their propositions (G F r1.C1, G F r2.C2, ...) share one
// translation, relabelled, and a formula's unreduced
// construction, built while translating φ, serves as the negation's
// automaton when ¬φ is translated (and the other way round).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/automata/translate.hpp"
#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::automata {

class TranslationCache {
 public:
  /// Formulas given to translate() must come from `factory`.
  explicit TranslationCache(ltl::FormulaFactory& factory) : factory_(factory) {}

  /// translate(factory, formula, propositions, ...) through the cache. The
  /// first formula of a shape (its propositions renamed in the order the
  /// shape gives them) is translated as it is, so its automaton is the one
  /// translate() makes; a later formula of that shape gets that automaton
  /// relabelled. Errors are not kept: a formula that failed is tried again.
  /// One list of propositions per cache (a call with another list bypasses it).
  std::optional<BuchiAutomaton> translate(ltl::Formula formula, const std::vector<std::string>& propositions,
                                          Diagnostics& diagnostics, TranslateOptions options = {}, SourceSite at = {});

  /// Translations answered from the cache, and made.
  std::size_t hits() const { return hits_; }
  std::size_t misses() const { return misses_; }

  /// The unreduced construction of `simplified` (translate() with every
  /// reduction off), if one was kept; used by translate() itself when
  /// TranslateOptions::cache is set.
  const BuchiAutomaton* unreduced(ltl::Formula simplified) const;
  void keep_unreduced(ltl::Formula simplified, const BuchiAutomaton& automaton);

 private:
  using Key = std::tuple<ltl::Formula, bool, bool, bool, bool, bool, bool, std::size_t, std::uint64_t>;
  struct Kept {
    BuchiAutomaton automaton;
    std::vector<ltl::Formula> propositions;  ///< of the formula translated, in shape order
  };
  ltl::FormulaFactory& factory_;
  std::optional<std::vector<std::string>> propositions_;
  std::unordered_map<std::string, std::size_t> position_;  ///< of each proposition in propositions_
  std::map<Key, Kept> results_;
  std::unordered_map<ltl::Formula, BuchiAutomaton> unreduced_;
  std::size_t hits_ = 0, misses_ = 0;
};

}  // namespace ltl2cbf::automata
