// Outcomes of the runtime's operations. The runtime carries no strings: the
// host-side to_string() is in ltl2cbf_rt/host/to_string.hpp.
#pragma once

namespace ltl2cbf::rt {

enum class QpStatus : unsigned char {
  kSolved = 0,          ///< optimal to tolerance
  kInfeasible = 1,      ///< the constraints have no common point (detected exactly by the dual method)
  kIterationLimit = 2,  ///< stopped after the iteration limit; the iterate is dual feasible, not optimal
  kInvalidInput = 3,    ///< sizes beyond the capacity given at setup, or non-finite data
};

}  // namespace ltl2cbf::rt
