// Progress of a computation that may take seconds (a compile of a large
// team), for a display: the driver and the planner call it between units of
// work; the CLI draws a bar. Library code never prints: it only calls this.
#pragma once

#include <cstddef>
#include <functional>

namespace ltl2cbf {

/// Called with the stage's name ("translating", "planning", "proving"), the
/// units done and the units in the stage (done ≤ total; done == total once
/// the stage ends). May be empty (no display).
using Progress = std::function<void(const char* stage, std::size_t done, std::size_t total)>;

/// Calls `progress` if set.
inline void report_progress(const Progress& progress, const char* stage, std::size_t done, std::size_t total) {
  if (progress) progress(stage, done, total);
}

}  // namespace ltl2cbf
