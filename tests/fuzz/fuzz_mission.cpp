// libFuzzer harness: the mission parser, resolver and plan builder (ltl2cbf check).
#include <cstddef>
#include <cstdint>
#include <string>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/plan/plan_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ltl2cbf;
  driver::Compilation c =
      driver::compile_mission_text("fuzz.ltl", std::string(reinterpret_cast<const char*>(data), size));
  if (!c.ok() && !c.diagnostics.has_errors()) __builtin_trap();
  (void)format_diagnostics(c.diagnostics);
  if (c.ok()) {
    // What compiles must write a plan that reads back, proven, to the same bytes.
    const std::string json = plan::write_plan_json(*c.mission, *c.plan);
    const driver::Compilation back = driver::load_plan_text("fuzz.json", json);
    if (!back.ok() || plan::write_plan_json(*back.mission, *back.plan) != json) __builtin_trap();
  }
  return 0;
}
