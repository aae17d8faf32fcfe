// Checks a run as `ltl2cbf simulate` does, one observation at a time, for
// runs made anywhere (the simulator, rps, a real testbed's logged poses):
// the trace of proposition sets (Definition 2) through the formula's
// automaton, every safety literal of the active problem, bodies against the
// regions they must avoid and the workspace, and gaps between bodies.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/run/run.hpp"
#include "ltl2cbf/sim/close_pairs.hpp"
#include "ltl2cbf/sim/host_plan.hpp"
#include "ltl2cbf/sim/monitor.hpp"
#include "ltl2cbf/sim/plant.hpp"

namespace ltl2cbf::sim {

using run::Violation;

class RunMonitor {
 public:
  /// `mission`, `plan` and `automata` (the formula's, over mission.propositions:
  /// driver::Compilation::automata) outlive the monitor.
  RunMonitor(const mission::Mission& mission, const HostPlan& plan,
             const std::vector<automata::BuchiAutomaton>& automata);

  /// Reads the agents as `plant` has them at time `t`, while problem `problem` is active.
  void observe(double t, const Plant& plant, std::size_t problem);
  /// From now on the active problems are `plan`'s, over `mission` (a plan
  /// made while the team runs, plan/replan.hpp: the same agents, the
  /// propositions of the first mission first). The trace, its letters and the
  /// automata stay the first mission's, so that the whole run is checked
  /// against the formula across the swap. Both outlive the monitor.
  void set_plan(const mission::Mission& mission, const HostPlan& plan);
  /// From now on the active problems are a plan the monitor does not have
  /// (a controller replanned, over DDS): the trace through the automaton,
  /// the workspace and the gaps between bodies are still checked, the
  /// problems' safety literals no longer.
  void forget_problems() { problems_known_ = false; }  ///< (until set_plan)

  /// Each kind of violation once, when it first happened.
  const std::vector<Violation>& violations() const { return violations_; }
  /// Every proposition's h at the last observation, and min/max over all.
  const std::vector<double>& h() const { return h_; }
  const std::vector<double>& min_h() const { return min_h_; }
  const std::vector<double>& max_h() const { return max_h_; }
  /// The letters where they changed (bit i: proposition i holds), with times.
  const std::vector<Bits>& trace() const { return trace_; }
  const std::vector<double>& trace_times() const { return trace_times_; }
  /// Whether the trace so far can still be extended to a model of the formula.
  bool trace_in_automaton() const { return trace_in_automaton_; }
  double min_body_gap() const { return min_body_gap_; }
  double min_body_gap_time() const { return min_body_gap_time_; }
  /// Observations with a body over a region it must avoid or outside the workspace; with bodies overlapping.
  int body_overlap_steps() const { return body_overlap_steps_; }
  int collision_steps() const { return collision_steps_; }

 private:
  const mission::Mission* mission_;
  const HostPlan* plan_;
  std::size_t letter_propositions_;  ///< the first mission's: the trace's letters
  bool problems_known_ = true;
  TraceMonitor automaton_;
  std::vector<double> h_, min_h_, max_h_;
  std::vector<Bits> trace_;
  std::vector<double> trace_times_;
  bool trace_in_automaton_ = true;
  std::vector<Violation> violations_;
  std::vector<bool> reported_;
  bool reported_overlap_ = false, reported_collision_ = false;
  double min_body_gap_ = 1e300, min_body_gap_time_ = 0;
  int body_overlap_steps_ = 0, collision_steps_ = 0;
  std::vector<mission::Vec2> centres_;  ///< the bodies' centres at this observation
  double max_radius_ = 0;               ///< the largest body
  ClosePairs close_pairs_;
};

}  // namespace ltl2cbf::sim
