// Printing Büchi automata: HOA v1 (the Hanoi Omega-Automata format that Spot's
// autfilt reads) and Graphviz DOT.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"

namespace ltl2cbf::automata {

struct PrintOptions {
  std::string name;               ///< `name:` header (HOA) / graph label (DOT); usually the formula
  bool stutter_invariant = true;  ///< true for automata of next-free formulas
  /// DOT: (source, target) pairs drawn bold and colored (a lasso, say).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> highlight;
};

/// HOA v1 with `acc-name: Buchi`, `Acceptance: 1 Inf(0)`, state-based
/// acceptance and explicit labels; `deterministic`, `complete` and
/// `stutter-invariant` are listed when they hold.
void print_hoa(std::ostream& out, const BuchiAutomaton& a, const PrintOptions& options = {});
/// Graphviz digraph; accepting states are double circles.
void print_dot(std::ostream& out, const BuchiAutomaton& a, const PrintOptions& options = {});

/// A string in HOA/DOT double quotes, with \ and " escaped.
std::string quoted(const std::string& s);

}  // namespace ltl2cbf::automata
