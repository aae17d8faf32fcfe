// The search for accepting lassos of a (pruned) Büchi automaton whose letters
// the robots can realise, cheapest first: the product of the automaton's
// states with the letters its edges ask for, each step costing the travel
// between the letters' witness positions (plus a small cost per step, so that
// equal travel prefers fewer problems). build_plan tries the candidates in
// order until one passes the plan check.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/automata/cube.hpp"
#include "ltl2cbf/geometry/realizability.hpp"
#include "ltl2cbf/mission/mission.hpp"

namespace ltl2cbf::plan {

class LassoSearch {
 public:
  /// Builds the product graph reachable from `automaton`'s initial state by
  /// edges that `initial` (the letter that holds at the start) satisfies.
  /// `realizability` gives each letter's witness positions. Preconditions:
  /// the automaton, mission and realizability outlive the search. A move
  /// out of a letter that `initial` satisfies (the team has not moved yet)
  /// into a letter it does not, and that asks for every literal of one of
  /// `set_aside`, is left out of the graph: the goals the team stalled on.
  LassoSearch(const automata::BuchiAutomaton& automaton, const mission::Mission& mission,
              geometry::Realizability& realizability, const automata::Cube& initial,
              std::vector<automata::Cube> set_aside = {});

  /// A lasso as nodes of the product graph (letter(), state() read them).
  struct Candidate {
    std::vector<std::uint32_t> prefix;  ///< from an initial node to the entry
    std::vector<std::uint32_t> cycle;   ///< after the entry, ending at the entry
    double cost = 0;                    ///< the prefix's travel plus one cycle's (m, plus the step costs)
  };

  /// Candidate lassos, cheapest first: for each accepting node its shortest
  /// cycle, entered where the prefix is cheapest; a cycle through the same
  /// nodes is listed once. Empty when no accepting cycle is reachable.
  std::vector<Candidate> candidates() const;

  const automata::Cube& letter(std::uint32_t node) const { return letters_[nodes_[node].letter]; }
  std::uint32_t state(std::uint32_t node) const { return nodes_[node].state; }
  std::size_t num_nodes() const { return nodes_.size(); }

 private:
  struct Node {
    std::uint32_t state;
    std::uint32_t letter;
    friend bool operator<(const Node& a, const Node& b) {
      return a.state != b.state ? a.state < b.state : a.letter < b.letter;
    }
  };
  using Distances = std::pair<std::vector<double>, std::vector<std::uint32_t>>;  // distance, predecessor

  std::uint32_t letter_id(const automata::Cube& c);
  std::uint32_t node_id(Node n);
  double travel(std::uint32_t from, std::uint32_t to) const;
  void expand(std::size_t i);
  bool set_aside(std::uint32_t from, std::uint32_t to) const;
  Distances dijkstra(const std::vector<std::uint32_t>& sources) const;
  Distances dijkstra_from_successors(std::uint32_t n) const;

  const automata::BuchiAutomaton& a_;
  const mission::Mission& m_;
  geometry::Realizability& real_;
  std::vector<automata::Cube> set_aside_;
  std::vector<automata::Cube> letters_;
  std::map<automata::Cube, std::uint32_t> letter_index_;
  std::vector<std::vector<std::optional<mission::Vec2>>> positions_;
  std::vector<Node> nodes_;
  std::map<Node, std::uint32_t> index_;
  std::vector<std::vector<std::pair<std::uint32_t, double>>> succ_;
  std::vector<std::uint32_t> init_;
};

}  // namespace ltl2cbf::plan
