// The events file of `simulate --events`: changes of the world while the
// team runs, one per line, `TIME EVENT NAME`:
//
//   # the door closes at 40 s and opens again at 90 s; r3 is lost at 41.2 s
//   40    block DoorB
//   41.2  lose  r3
//   90    open  DoorB
//
// TIME in seconds (≥ 0; lines in any order, applied by time, ties in file
// order); EVENT `block` or `open` with a region's name (a blocked region is
// an obstacle for every agent), `lose` with an agent's name, or `obstacle`
// with a new region written as the mission file writes one after `region`
// (`12 obstacle Crate circle center (0.5, 0.2) radius 0.1`; `open Crate` on
// a later line clears it). `#` starts a comment; blank lines are ignored.
#pragma once

#include <optional>
#include <vector>

#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/sim/simulate.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::sim {

/// The events of `source`, sorted by time, or nothing with every bad line
/// reported (located: line and column of the bad word).
std::optional<std::vector<WorldEvent>> parse_events(const SourceBuffer& source, const mission::Mission& mission,
                                                    Diagnostics& diagnostics);

/// `changes` with event `e` in force: a region blocked or opened again, an agent lost.
void apply_event(const WorldEvent& e, plan::WorldChanges& changes);

}  // namespace ltl2cbf::sim
