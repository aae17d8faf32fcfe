// The plan: an accepting lasso of letters and its constrained reachability
// problems R(Σ_j, Γ_j) (the paper's Definitions 3–5). Built by build_plan.hpp,
// checked against the formula by check_plan.hpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/geometry/realizability.hpp"
#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::plan {

/// Proposition `proposition` (an index into the mission's propositions) must
/// be (or become) true when `positive`, false otherwise.
struct Literal {
  std::uint32_t proposition = 0;
  bool positive = true;
  friend bool operator==(Literal, Literal) = default;
};

/// A partial valuation (the paper's letters): the propositions in `pos` are
/// true, those in `neg` false, the others free. Both lists are sorted and
/// disjoint. Independent of the translator's label type, so that plans are
/// not limited by it.
struct Letter {
  std::vector<std::uint32_t> pos, neg;

  friend bool operator==(const Letter&, const Letter&) = default;
  std::size_t size() const { return pos.size() + neg.size(); }
  bool empty() const { return pos.empty() && neg.empty(); }
  bool requires_true(std::uint32_t i) const;
  bool requires_false(std::uint32_t i) const;
  /// Every literal, by proposition.
  std::vector<Literal> literals() const;
  /// The literals over the propositions in `keep`.
  Letter restricted_to(const Bits& keep) const;
  /// A letter from literals (any order; duplicates merged). Precondition: no
  /// proposition is both true and false.
  static Letter of(const std::vector<Literal>& literals);
};

/// The path one agent follows during a problem (plan/routes.hpp): straight
/// legs through its free space from `start` (where the plan expects it) to
/// each waypoint in turn, the last inside its goal.
struct Route {
  std::uint32_t agent = 0;
  /// true: the agent has goals in this problem, and each leg gets a reach row
  /// (Theorem 1 with ℓ = tolerance − |p − waypoint|); false: the agent only
  /// makes room (a coupled constraint), so the route is a nominal input.
  bool required = true;
  mission::Vec2 start;
  std::vector<mission::Vec2> waypoints;
  double length() const;
  friend bool operator==(const Route&, const Route&) = default;
};

/// One step R_j from letter a_j to a_{j+1} (Definition 4): Γ_j = what a_{j+1}
/// adds (`goal`), Σ_j = what both keep (`safe`).
struct ReachProblem {
  Letter from, to;
  Letter goal;
  Letter safe;
  /// Goal literals that the problem's other goals imply geometrically (a
  /// region to leave that the region to enter lies outside): the runtime
  /// builds no row for them (their gradient would fight the others') but
  /// still waits for them, so the plan check is unchanged.
  Letter implied;
  std::vector<Route> routes;  ///< at most one per agent, by agent
  /// s: the slowest agent's shortest path (its body clear of what it avoids,
  /// other robots ignored) from the planned start to its goals at its speed
  /// limit (γ for agents without one): what the problem would take at best.
  double shortest_time = 0;
};

/// Definition 4 alone: goal = to \ from, safe = to ∩ from (literal-wise).
ReachProblem make_problem(const Letter& from, const Letter& to);

struct Plan {
  std::size_t automaton_states = 0, automaton_edges = 0;
  std::size_t pruned_edges = 0;  ///< edges whose labels no realizable valuation satisfies
  /// edges set aside because no joint configuration was found for their coupled
  /// constraints (plan/routes.hpp; not proven unrealizable)
  std::size_t doubtful_edges = 0;
  Letter initial_letter;  ///< the full valuation at the start positions
  /// The lasso's letters: the word is prefix · cycle^ω. prefix[0] is the
  /// initial letter; the cycle ends with the prefix's last letter (its entry).
  std::vector<Letter> prefix, cycle;
  std::vector<ReachProblem> prefix_problems, cycle_problems;
  double cost = 0;          ///< estimated travel (m) of the prefix and one cycle
  int lassos_rejected = 0;  ///< candidate lassos that failed the plan check

  std::size_t num_problems() const { return prefix_problems.size() + cycle_problems.size(); }
  /// Problem j of prefix then cycle. Precondition: j < num_problems().
  const ReachProblem& problem(std::size_t j) const {
    return j < prefix_problems.size() ? prefix_problems[j] : cycle_problems[j - prefix_problems.size()];
  }
};

/// What a region is to a plan, for figures and the viewer: some problem's
/// goal enters it (Goal), else some problem's Σ keeps a robot out (Avoid),
/// else Free.
enum class RegionRole { Goal, Avoid, Free };
/// Per mission region.
std::vector<RegionRole> region_roles(const mission::Mission& mission, const Plan& plan);

/// "1 prefix and 2 cycle problems": the plan's size, as reports say it.
std::string problems_text(const Plan& plan);
/// The plan's lasso by its problems' goals, and the literals every problem
/// keeps (the first 12), for a run's timeline:
/// "r1.Goal; cycle: r1.Home, r1.Goal; always: !r1.WallLow & !r1.DoorLow"
/// (a goal of several literals joined by " & ").
std::string lasso_text(const mission::Mission& mission, const Plan& plan);

/// The same literals as a cube of the automata's alphabet, and back.
automata::Cube to_cube(const Letter& letter);
Letter to_letter(const automata::Cube& cube);

}  // namespace ltl2cbf::plan
