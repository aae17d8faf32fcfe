// The barrier function behind each atomic proposition of a mission, over the
// team's stacked state (state_layout.hpp): "agent in region" is the region's
// h at the agent's point; a global constraint is its expression.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <span>
#include <string>

#include "ltl2cbf/barrier/region_barrier.hpp"
#include "ltl2cbf/mission/mission.hpp"

namespace ltl2cbf::barrier {

/// Stacked start positions [x0, y0, x1, y1, ...].
std::vector<double> start_state(const mission::Mission& mission);

/// h of proposition `i` at the stacked state `x` (size state_dim(agents)).
double proposition_value(const mission::Mission& mission, std::size_t i, std::span<const double> x);
/// Whether proposition `i` holds at `x` (h ≥ 0).
inline bool proposition_holds(const mission::Mission& mission, std::size_t i, std::span<const double> x) {
  return proposition_value(mission, i, x) >= 0;
}
/// ∇h of proposition `i` at `x`, into `g` (same size as x; zero outside the
/// agent's slice for region propositions).
void proposition_gradient(const mission::Mission& mission, std::size_t i, std::span<const double> x,
                          std::span<double> g);

/// The C++17 functions `h_<id>(const double* x)` and `grad_h_<id>(const
/// double* x, double* g)` of a global constraint over the stacked state.
void emit_constraint_cpp(std::ostream& out, const mission::Constraint& constraint, std::size_t state_dim,
                         const std::string& id);

}  // namespace ltl2cbf::barrier
