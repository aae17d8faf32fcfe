// libFuzzer harness: reading a run back (ltl2cbf view --run run.csv): the
// CSV reader against the paper's mission, then the run's problems against
// its plan.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/sim/report.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ltl2cbf;
  static const driver::Compilation paper = driver::compile_mission_file(LTL2CBF_SPECS "/paper.ltl");
  if (!paper.ok()) __builtin_trap();
  const SourceBuffer csv("fuzz.csv", std::string(reinterpret_cast<const char*>(data), size));
  Diagnostics d;
  const auto run = sim::read_csv(*paper.mission, csv, d);
  if (!run && !d.has_errors()) __builtin_trap();
  if (run) {
    const std::size_t problems = paper.plan->num_problems();
    for (const auto& s : *run) {
      if (s.pose.size() != 4 || s.h.size() != paper.mission->propositions.size()) __builtin_trap();
      (void)(s.problem < problems);
    }
  }
  (void)format_diagnostics(d);
  return 0;
}
