// LTL → state-based Büchi automaton, after Gastin & Oddoux, "Fast LTL to
// Büchi automata translation" (CAV 2001): the formula becomes a very weak
// alternating automaton (one state per temporal subformula), then a
// transition-based generalized Büchi automaton (one state per set of those,
// built on the fly, with their dominance simplifications), then a state-based
// Büchi automaton by an SCC-aware degeneralization; postprocess.hpp reduces it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::automata {

class TranslationCache;

/// The parts of a translation, in the order they run, for TranslationProfile.
enum class TranslationStage {
  Simplify,      ///< formula rewriting (ltl::simplify)
  Construction,  ///< the alternating and generalized automata, both constructions
  Reduction,     ///< degeneralization and direct simulation of each candidate
  Reverse,       ///< reverse-simulation quotient, and the reduction after it
  Transient,     ///< the reduction with transient states non-accepting
  Negation,      ///< the negation's unreduced automaton (for the obligation check and merging)
  Obligation,    ///< WDBA minimisation and its check
  Containment,   ///< containment-based rewriting and its translation
  Merge,         ///< state merging against the negation, and the reduction after it
};
inline constexpr std::size_t kTranslationStages = 9;
/// The stage's name as `translate --profile` prints it ("construction", ...).
std::string_view stage_name(TranslationStage stage);

/// Where a translation's time went, summed over the translations that share
/// it (the inner translations of the negation and of containment count in
/// their caller's stage). Filled only when TranslateOptions::profile is set.
struct TranslationProfile {
  std::array<double, kTranslationStages> microseconds{};
  std::array<std::uint64_t, kTranslationStages> runs{};  ///< times the stage ran
};

struct TranslateOptions {
  bool simplify_formula = true;  ///< rewrite with ltl::simplify first
  /// Direct-simulation reduction, and the smaller of two constructions (with
  /// and without absorbed obligations); without it, SCC pruning of the first
  /// construction only.
  bool postprocess = true;
  bool reverse_simulation = true;  ///< with postprocess: also reverse-simulation quotients
  /// When the language is an obligation (checked against the negation's
  /// automaton), the minimal weak deterministic automaton if it is smaller
  /// (wdba.hpp).
  bool minimize_obligations = true;
  /// Also translate the formula rewritten by language-containment checks
  /// (containment.hpp) and keep the smaller automaton.
  bool containment = true;
  /// Last, on automata of 4 to 40 states: merge_states() (merge.hpp)
  /// against the unreduced automaton of the negation, which merges states
  /// that no simulation relates when the language stays the same (then
  /// reduced again with postprocess).
  bool merge_states = true;
  /// Limit on generalized-automaton states; beyond it translation fails with
  /// an error instead of exhausting time or memory.
  std::size_t max_states = 200000;
  /// Limit on elementary steps (terms built and compared) of the construction,
  /// so that translation time is bounded whatever the formula (about a second
  /// at most); beyond it translation fails with an error. Deterministic.
  std::uint64_t max_work = 300'000'000;
  /// When set, each stage's time is added to it (costs two clock reads per stage).
  TranslationProfile* profile = nullptr;
  /// When set, unreduced constructions are kept there and taken from there.
  /// Set only by TranslationCache::translate(), whose formulas use canonical
  /// propositions (translation_cache.hpp), so that indices agree.
  TranslationCache* cache = nullptr;
};

/// Translates `formula` (any next-free formula of `factory`) into a Büchi
/// automaton over `propositions`, which must list every atomic proposition of
/// the formula (extra ones are kept and unused). The automaton accepts exactly
/// the words that satisfy the formula.
/// Any number of propositions and temporal subformulas. Fails with an error
/// at `at` in `diagnostics` (and returns nothing) only when
/// `options.max_states` or `options.max_work` is exceeded.
std::optional<BuchiAutomaton> translate(ltl::FormulaFactory& factory, ltl::Formula formula,
                                        const std::vector<std::string>& propositions, Diagnostics& diagnostics,
                                        const TranslateOptions& options = {}, SourceSite at = {});

/// Whether some word satisfies `formula` (propositions as for translate()):
/// the generalized automaton of the construction, tested for an SCC that
/// meets every acceptance set, without degeneralization or reduction.
/// Nothing when the construction exceeds `max_work` steps.
std::optional<bool> satisfiable(ltl::FormulaFactory& factory, ltl::Formula formula,
                                const std::vector<std::string>& propositions, std::uint64_t max_work);

}  // namespace ltl2cbf::automata
