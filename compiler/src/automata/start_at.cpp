#include "ltl2cbf/automata/start_at.hpp"

#include <cstdint>

namespace ltl2cbf::automata {

BuchiAutomaton start_at(const BuchiAutomaton& a, const std::vector<bool>& states, const Cube& restrict) {
  BuchiAutomaton out;
  out.propositions = a.propositions;
  out.accepting = a.accepting;
  out.edges.resize(a.num_states());
  for (std::size_t s = 0; s < a.num_states(); ++s)
    for (const BuchiEdge& e : a.edges[s]) {
      Cube label = e.label& restrict;
      if (label.satisfiable()) out.edges[s].push_back({e.target, std::move(label)});
    }
  const auto fresh = static_cast<std::uint32_t>(out.num_states());
  std::vector<BuchiEdge> first;
  for (std::size_t s = 0; s < a.num_states() && s < states.size(); ++s)
    if (states[s]) first.insert(first.end(), out.edges[s].begin(), out.edges[s].end());
  out.accepting.push_back(false);
  out.edges.push_back(std::move(first));
  out.initial = fresh;
  return out;
}

std::vector<bool> step(const BuchiAutomaton& a, const std::vector<bool>& states, const Letter& letter) {
  std::vector<bool> next(a.num_states(), false);
  for (std::size_t q = 0; q < states.size() && q < a.num_states(); ++q)
    if (states[q])
      for (const BuchiEdge& e : a.edges[q])
        if (e.label.contains(letter)) next[e.target] = true;
  return next;
}

std::vector<bool> states_after(const BuchiAutomaton& a, const std::vector<Letter>& trace) {
  std::vector<bool> states(a.num_states(), false);
  states[a.initial] = true;
  for (const Letter& letter : trace) states = step(a, states, letter);
  return states;
}

}  // namespace ltl2cbf::automata
