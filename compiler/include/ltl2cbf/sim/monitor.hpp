// Follows a run's trace of proposition sets (Definition 2: a new letter only
// when some proposition changes) through the formula's Büchi automaton: the
// set of states the trace so far can be in. Empty means no model of the
// formula starts with this trace.
#pragma once

#include <cstdint>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"

namespace ltl2cbf::sim {

class TraceMonitor {
 public:
  /// `automaton` outlives the monitor; its propositions index the letters' bits.
  explicit TraceMonitor(const automata::BuchiAutomaton& automaton);
  /// Reads one letter (bit i set: proposition i holds). Returns whether some
  /// run can still read the trace; once false it stays false.
  bool read(const Bits& letter);
  bool alive() const { return alive_; }

 private:
  const automata::BuchiAutomaton& automaton_;
  std::vector<bool> states_;
  bool alive_ = true;
};

}  // namespace ltl2cbf::sim
