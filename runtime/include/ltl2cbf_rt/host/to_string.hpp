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

}  // namespace ltl2cbf::rt
