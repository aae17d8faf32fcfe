// Which combinations of region propositions can hold at once, as the runtime
// makes them hold: for one agent, is {p in the workspace shrunk by the
// agent's clearance radius : h_r(p) ≥ visit level for r in `inside`,
// h_r(p) > avoid level (the body and ε outside) for r in `outside`} non-empty?
// (barrier::visit_level, avoid_level.) Answered with CGAL's exact Boolean
// operations on polygons (Polygon_set_2 over an exact kernel); CGAL stays in one TU.
//
// Curved regions are approximated soundly: by inscribed polygons where they
// must hold and circumscribed ones where they must not, so "realizable" is
// never claimed for an empty set. (The converse can err only for sets thinner
// than the approximation, 1 − cos(π/segments) of a radius.)
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "ltl2cbf/automata/cube.hpp"
#include "ltl2cbf/mission/mission.hpp"

namespace ltl2cbf::geometry {

class Realizability {
 public:
  /// Precondition: `mission` outlives this object. Regions no proposition
  /// names are ignored.
  explicit Realizability(const mission::Mission& mission, int segments = 48);
  ~Realizability();
  Realizability(const Realizability&) = delete;
  Realizability& operator=(const Realizability&) = delete;

  /// Region sets over the used regions: member k is mission.regions[region_of_slot(k)]
  /// (slots follow the regions' order; when every region is used, slot r is region r).
  bool realizable(int agent, const Bits& inside, const Bits& outside);
  std::size_t region_of_slot(std::size_t slot) const { return used_regions_[slot]; }
  std::size_t num_slots() const { return used_regions_.size(); }
  /// The slot of a region that some proposition names, or -1.
  int slot_of(std::size_t region) const { return slot_[region]; }
  /// A point deep inside that set (for travel estimates), if realizable.
  std::optional<mission::Vec2> witness(int agent, const Bits& inside, const Bits& outside);
  /// Whether agent `agent` can ever count as visiting slot `slot`'s region:
  /// some point of its workspace lies the visit margin inside.
  bool visitable(int agent, std::size_t slot);

  /// The set as polygons for route planning, every boundary moved `extra`
  /// metres further into the set (workspace and regions to stay in shrunk,
  /// regions to avoid grown): agent `agent` with the visit level of the
  /// regions in `visit`, h ≥ 0 in `stay`, outside the avoid level of those in
  /// `outside` (slot sets). Rings as doubles, outer boundaries
  /// counter-clockwise and holes clockwise, so the set lies to the left of
  /// every edge; curved regions at `segments` sides, inscribed where the set
  /// must be inside and circumscribed where outside (sound for the set).
  std::vector<std::vector<mission::Vec2>> polygons(int agent, const Bits& visit, const Bits& stay, const Bits& outside,
                                                   double extra, int segments = 24) const;

  /// Whether cube `c` over the mission's propositions (member i is
  /// mission.propositions[i]) admits a realizable full valuation: each agent's
  /// region literals realizable, and no constraint literal refuted by
  /// coupled_conflict (constraints are otherwise left free).
  bool realizable(const automata::Cube& c);
  /// A constraint literal of `c` that cannot hold while the agents are where
  /// c's region literals put them: the interval enclosure of its h over the
  /// boxes around each agent's sets (barrier::constraint_range) lies below 0
  /// for "c" or at or above 0 for "!c". Sound, not complete: nothing is
  /// claimed when the boxes are too loose.
  struct CoupledConflict {
    std::size_t proposition = 0;
    bool positive = true;
    double lo = 0, hi = 0;  ///< the enclosure
  };
  std::optional<CoupledConflict> coupled_conflict(const automata::Cube& c);
  /// Whether every point where agent `agent` visits the regions in `visit`
  /// (their visit levels) has its body out of slot `slot`'s region (its avoid
  /// level): a goal "leave it" that the goal "enter those" implies.
  bool visit_implies_outside(int agent, const Bits& visit, std::size_t slot);
  /// The region slot sets of agent `agent`'s literals in `c`.
  std::pair<Bits, Bits> agent_literals(const automata::Cube& c, int agent) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const mission::Mission& mission_;
  std::vector<std::size_t> used_regions_;  ///< slot → region index
  std::vector<int> slot_;                  ///< region index → slot, or -1
  Bits constraint_bits_;                   ///< propositions that are global constraints
  /// Memo keys: an agent and its inside and outside slot sets (hashed: large
  /// teams ask millions of times, and ordered keys of bit sets compare slowly).
  struct SetsKey {
    int agent;
    Bits inside, outside;
    friend bool operator==(const SetsKey&, const SetsKey&) = default;
  };
  struct SetsKeyHash {
    std::size_t operator()(const SetsKey& k) const {
      return k.inside.hash() * 31 + k.outside.hash() * 17 + static_cast<std::size_t>(k.agent);
    }
  };
  std::unordered_map<SetsKey, bool, SetsKeyHash> memo_;
  /// witness() by the same key: the lasso search and the coupled-constraint
  /// checks ask for the same sets many times.
  std::unordered_map<SetsKey, std::optional<mission::Vec2>, SetsKeyHash> witness_memo_;
};

}  // namespace ltl2cbf::geometry
