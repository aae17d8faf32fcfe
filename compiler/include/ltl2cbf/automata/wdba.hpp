// Minimal weak deterministic Büchi automata for obligation languages
// (Dax, Eisinger & Klaedtke, "Mechanizing the powerset construction for
// restricted classes of ω-automata", ATVA 2007; Löding, "Efficient
// minimization of deterministic weak ω-automata", IPL 2001).
//
// The powerset automaton of a Büchi automaton, each of its SCCs accepting
// when one of its cycles is accepted from there, recognises the same
// language whenever that language is an obligation (a Boolean combination of
// safety and guarantee properties). Colouring the SCCs as Löding does makes
// minimisation of that automaton as a DFA give the minimal weak
// deterministic one. Whether the language is an obligation is not decided
// here: wdba_equivalent() checks the result against the automaton and the
// automaton of the negation, and translate() keeps it only then.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "ltl2cbf/automata/buchi.hpp"

namespace ltl2cbf::automata {

struct WdbaLimits {
  /// The powerset construction enumerates letters over the propositions the
  /// labels mention: at most this many of them.
  std::size_t max_variables = 6;
  /// Subsets built before giving up.
  std::size_t max_subsets = 128;
  /// Edge visits (per letter) of the powerset construction, and of each
  /// product of wdba_equivalent(), before giving up: a bound on the time
  /// whatever the automata's sizes.
  std::uint64_t max_work = 4'000'000;
  /// The automaton is built only when it has fewer states that accept some
  /// word than this (its size once the rejecting sink is pruned); else
  /// nothing is returned. By default always.
  std::size_t fewer_useful_states_than = SIZE_MAX;
};

/// A complete weak deterministic Büchi automaton: every SCC's states are all
/// accepting or all rejecting, every state has exactly one edge per letter.
/// Its language is that of `a` when L(a) is an obligation language.
/// Returns nothing when a limit is exceeded (fewer_useful_states_than
/// included), or when two cycles of one SCC
/// of the powerset automaton (the one found first and a self-loop) get
/// different verdicts from `a`: the result could not be exact then.
std::optional<BuchiAutomaton> minimize_wdba(const BuchiAutomaton& a, const WdbaLimits& limits = {});

/// Whether `w` (from minimize_wdba: complete, weak, deterministic) accepts
/// every word of L(a): whether L(a) ∖ L(w) is empty. The half of the
/// equivalence that needs no automaton of the complement, asked first. A
/// product over letters of the propositions both mention: returns nothing
/// past `limits.max_variables + 2` of them or `limits.max_work` edge visits.
std::optional<bool> wdba_includes(const BuchiAutomaton& w, const BuchiAutomaton& a, const WdbaLimits& limits = {});

/// Whether `w` (as above) accepts no word of L(not_a): whether
/// L(w) ∩ L(not_a) is empty. Limits as for wdba_includes().
std::optional<bool> wdba_excludes(const BuchiAutomaton& w, const BuchiAutomaton& not_a, const WdbaLimits& limits = {});

/// Whether `w` (as above) accepts exactly L(a), given `not_a` accepting the
/// complement of L(a): wdba_includes() and wdba_excludes(), nothing when
/// either could not tell.
std::optional<bool> wdba_equivalent(const BuchiAutomaton& w, const BuchiAutomaton& a, const BuchiAutomaton& not_a,
                                    const WdbaLimits& limits = {});

}  // namespace ltl2cbf::automata
