// The plan as C++17 headers for the runtime and firmware: constexpr tables
// (sizes, parameters, agents, propositions, problems) and every barrier
// function's value and gradient as generated code. No heap, no exceptions,
// <cmath> only; byte-for-byte deterministic (no time stamps; numbers printed
// to round-trip exactly).
#pragma once

#include <string>
#include <vector>

#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/plan.hpp"

namespace ltl2cbf::emit {

struct GeneratedFile {
  std::string name;  ///< "plan_config.hpp", "plan_data.hpp"
  std::string text;
};

/// `name` made a C and C++ identifier (other characters become '_', a leading
/// digit or an empty name gets "m_"): the generated namespace, the C
/// interface's prefix and the barrier functions' names.
std::string identifier(const std::string& name);

/// The headers for `mission`'s plan, in namespace ltl2cbf::generated::<name>
/// (the mission's name, made a C++ identifier). `source_name` is quoted in
/// the banner.
std::vector<GeneratedFile> emit_cpp(const mission::Mission& mission, const plan::Plan& plan,
                                    const std::string& source_name);

}  // namespace ltl2cbf::emit
