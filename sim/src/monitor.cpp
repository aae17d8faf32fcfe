#include "ltl2cbf/sim/monitor.hpp"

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
    const auto& a = automata_[k];
    std::vector<bool> next(a.num_states(), false);
    bool any = false;
    for (std::size_t q = 0; q < states_[k].size(); ++q)
      if (states_[k][q])
        for (const auto& e : a.edges[q])
          if (e.label.contains(letter)) next[e.target] = any = true;
    states_[k] = std::move(next);
    alive_ = any;
  }
  return alive_;
}

}  // namespace ltl2cbf::sim
