// The plan behind a C interface, for robot firmware written in C: a C header
// `ltl2cbf_<mission>.h` (C99, no C++ knowledge needed) and the C++ file that
// implements it over the runtime's Executor and the generated Plan
// (plan_data.hpp). One controller per mission, in static storage: no heap, no
// exceptions, no static constructors (init() constructs it in place, so C
// start-up code that never runs C++ constructors is fine).
#pragma once

#include <string>
#include <vector>

#include "ltl2cbf/emit/plan_cpp.hpp"
#include "ltl2cbf/mission/mission.hpp"

namespace ltl2cbf::emit {

/// The arithmetic behind the interface: its `ltl2cbf_<id>_real` type.
enum class CScalar { kDouble, kFloat };

/// `ltl2cbf_<id>.h` and `ltl2cbf_<id>.cpp`, id = the mission's name made a C
/// identifier (as the C++ namespace). `source_name` is quoted in the banner.
/// Every function is prefixed `ltl2cbf_<id>_`, every constant
/// `LTL2CBF_<ID>_`; the status enums are shared by all missions' headers.
/// kFloat: states, inputs and times are float and the controller is
/// rt::FloatExecutor (LTL2CBF_<ID>_SINGLE_PRECISION is 1).
std::vector<GeneratedFile> emit_c_interface(const mission::Mission& mission, const std::string& source_name,
                                            CScalar scalar = CScalar::kDouble);

}  // namespace ltl2cbf::emit
