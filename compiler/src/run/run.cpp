#include "ltl2cbf/run/run.hpp"

namespace ltl2cbf::run {

const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::kCyclesCompleted: return "cycles_completed";
    case StopReason::kTimeLimit: return "time_limit";
    case StopReason::kStepLimit: return "step_limit";
    case StopReason::kStalled: return "stalled";
    case StopReason::kNoPlan: return "no_plan";
  }
  return "?";
}

}  // namespace ltl2cbf::run
