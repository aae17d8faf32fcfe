// Follows a run's trace of proposition sets (Definition 2: a new letter only
// when some proposition changes) through the formula's Büchi automata (one,
// or one per independent part, plan/parts.hpp): per automaton the set of
// states the trace so far can be in. One empty set means no model of the
// formula starts with this trace.
#pragma once

#include <cstdint>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"

namespace ltl2cbf::sim {

class TraceMonitor {
 public:
  /// `automata` outlive the monitor; their propositions index the letters'
  /// members. Precondition: not empty.
  explicit TraceMonitor(const std::vector<automata::BuchiAutomaton>& automata);
  /// Reads one letter (bit i set: proposition i holds). Returns whether some
  /// run can still read the trace; once false it stays false.
  bool read(const Bits& letter);
  bool alive() const { return alive_; }

 private:
  const std::vector<automata::BuchiAutomaton>& automata_;
  std::vector<std::vector<bool>> states_;  ///< per automaton
  bool alive_ = true;
};

}  // namespace ltl2cbf::sim
