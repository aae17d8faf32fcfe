#include "ltl2cbf/sim/monitor.hpp"

#include <algorithm>

#include "ltl2cbf/automata/start_at.hpp"

namespace ltl2cbf::sim {

TraceMonitor::TraceMonitor(const std::vector<automata::BuchiAutomaton>& automata) : automata_(automata) {
  for (const auto& a : automata) {
    states_.emplace_back(a.num_states(), false);
    states_.back()[a.initial] = true;
  }
}

bool TraceMonitor::read(const Bits& letter) {
  if (!alive_) return false;
  for (std::size_t k = 0; k < automata_.size() && alive_; ++k) {
    states_[k] = automata::step(automata_[k], states_[k], letter);
    alive_ = std::find(states_[k].begin(), states_[k].end(), true) != states_[k].end();
  }
  return alive_;
}

}  // namespace ltl2cbf::sim
