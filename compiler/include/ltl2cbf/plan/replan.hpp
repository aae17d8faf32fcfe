// Replanning while the team runs: a new plan from where the team is — the
// automaton states the observed trace has reached and the robots' positions
// now — under changed facts (a region blocked, a robot lost), proved as
// compiled plans are proved. The trace w observed so far takes φ's automaton
// to a set of states S and ¬φ's to a set S̄; a plan whose every trace v is
// rejected by ¬φ's automaton from S̄ makes w·v a model of φ. (v starts with
// the letter that holds now, which w ends with; φ is next-free, so its models
// are closed under that stutter.)
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/build_plan.hpp"
#include "ltl2cbf/plan/parts.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::plan {

/// What changed since the plan was made (indices into the mission's lists).
struct WorldChanges {
  /// Regions no agent may enter from now on (a closed door, an area declared
  /// off-limits): every letter of the new plan keeps every agent out.
  std::vector<std::size_t> blocked;
  /// Regions reported while the team runs (a new obstacle), each blocked
  /// like those above: appended to the mission's regions, after them.
  std::vector<mission::Region> obstacles;
  /// Agents lost (no pose for long, or declared failed): their propositions
  /// keep the values they have now; the executor holds them where they are.
  std::vector<std::size_t> lost;
  /// s, when each agent of `lost` was lost, in the same order (for the
  /// report; shorter when not known).
  std::vector<double> lost_since;
  /// The goals of problems the team stalled on where it is now: the new
  /// plan's first move asks for none of them (PlanOptions::set_aside).
  std::vector<Letter> set_aside;
};

struct ReplanRequest {
  /// The letters observed so far (a new one only when some proposition
  /// changed, Definition 2), over the mission's propositions; the last is the
  /// letter that holds now. Not empty.
  std::vector<automata::Letter> trace;
  std::vector<double> poses;  ///< x, y, θ per agent, now
  WorldChanges changes;
};

struct Replanned {
  /// The mission from here: each agent starts at its pose now; for a blocked
  /// region, the propositions "agent in it" the formula did not have are
  /// appended (the plan keeps them false).
  mission::Mission mission;
  /// Per part, φ's and ¬φ's automata started where the trace is (over the
  /// new mission's propositions), φ's restricted to what the changes allow.
  std::vector<PartAutomata> parts;
  PlanResult result;
};

/// A replanning service, as hosts that run plans take it (driver::replanner
/// makes one from a compilation): nothing, with `why` set, when no plan can
/// be proved from here.
using Replanner = std::function<std::optional<Replanned>(const ReplanRequest& request, std::string& why)>;

/// " since 41.2 s" for the k-th lost agent of `changes`, or "" when its time is not known.
std::string lost_since_text(const WorldChanges& changes, std::size_t k);

/// Plans from the request's state. `parts` are the mission's (φ_i, ¬φ_i)
/// per independent part (driver::Compilation::automata and ::negated).
/// Diagnostics as build_plan's (at the formula: unrealizable from here,
/// violated now, no plan passed the proof), or a note that no run of the
/// formula reads the trace. Preconditions: the trace is not empty; poses has
/// 3 values per agent; the changes' indices are valid.
std::optional<Replanned> replan(const mission::Mission& mission, const std::vector<PartAutomata>& parts,
                                const ReplanRequest& request, const SourceBuffer& source, Diagnostics& diagnostics,
                                const PlanOptions& options = {});

}  // namespace ltl2cbf::plan
