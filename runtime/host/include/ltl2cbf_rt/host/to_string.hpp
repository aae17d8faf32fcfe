// Host-side names of the runtime's status values (not for firmware builds).
#pragma once

#include "ltl2cbf_rt/status.hpp"

namespace ltl2cbf::rt {

inline const char* to_string(QpStatus s) {
  switch (s) {
    case QpStatus::kSolved: return "solved";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kIterationLimit: return "iteration limit";
    case QpStatus::kInvalidInput: return "invalid input";
  }
  return "unknown";
}

/// A step status's name and what it means, in value order: the one list of
/// step statuses' names. The CSV and the viewer print the names; the C
/// interface's enum is LTL2CBF_STEP_ + the name in capitals, with the meaning
/// as its comment (emit/plan_c.cpp); the Python module's Status takes its
/// members from it; portable.py, a single file by design, is held to it by a
/// test.
struct StepStatusName {
  const char* name;
  const char* meaning;
};
inline constexpr StepStatusName kStepStatusNames[kStepStatusCount] = {
    {"tracking", "the QP was solved as stated"},
    {"switched", "the previous problem's goal was reached; the next one is active"},
    {"reach_relaxed", "the reach rows were relaxed (safety kept)"},
    {"safety_infeasible", "no input satisfies even the relaxed rows; u = 0"},
    {"stalled", "no progress for the stall time"},
    {"safety_relaxed", "safety rows conflicted; least-violation recovery input"},
    {"invalid_input", "a non-finite state, or no init() yet; u = 0"},
};

inline const char* to_string(StepStatus s) {
  const int k = static_cast<int>(s);
  return k >= 0 && k < kStepStatusCount ? kStepStatusNames[k].name : "unknown";
}

}  // namespace ltl2cbf::rt
