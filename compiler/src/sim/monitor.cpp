#include "ltl2cbf/sim/monitor.hpp"

namespace ltl2cbf::sim {

TraceMonitor::TraceMonitor(const automata::BuchiAutomaton& a) : automaton_(a), states_(a.num_states(), false) {
  states_[a.initial] = true;
}

bool TraceMonitor::read(const Bits& letter) {
  if (!alive_) return false;
  std::vector<bool> next(automaton_.num_states(), false);
  bool any = false;
  for (std::size_t q = 0; q < states_.size(); ++q)
    if (states_[q])
      for (const auto& e : automaton_.edges[q])
        if (e.label.contains(letter)) next[e.target] = any = true;
  states_ = std::move(next);
  alive_ = any;
  return any;
}

}  // namespace ltl2cbf::sim
