// A readable summary of a plan (ltl2cbf inspect): the mission's size, the
// formula, the automaton, the lasso and each reachability problem with its
// QP rows and Theorem 1's time bound.
#pragma once

#include <iosfwd>

#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/plan.hpp"

namespace ltl2cbf::emit {

void write_plan_summary(std::ostream& out, const mission::Mission& mission, const plan::Plan& plan);

}  // namespace ltl2cbf::emit
