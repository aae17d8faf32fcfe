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

/// What one control step did. Its names (the CSV's, the viewer's, the C
/// interface's LTL2CBF_STEP_*, the Python module's Status) are written once,
/// in ltl2cbf_rt/host/to_string.hpp.
enum class StepStatus : unsigned char {
  kTracking = 0,          ///< the QP was solved as stated
  kSwitched = 1,          ///< the previous problem's goal was reached; the next one is active
  kReachRelaxed = 2,      ///< the reach rows were relaxed (safety kept)
  kSafetyInfeasible = 3,  ///< no input satisfies even the relaxed rows (non-finite data); u = 0
  kStalled = 4,           ///< no composite progress for stall_time
  kSafetyRelaxed = 5,     ///< safety rows conflicted; least-violation recovery input
  kInvalidInput = 6,      ///< the state is not finite; u = 0
};
inline constexpr int kStepStatusCount = 7;

}  // namespace ltl2cbf::rt
