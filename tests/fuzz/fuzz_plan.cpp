// libFuzzer harness: the plan-file reader and the plan check (ltl2cbf inspect / simulate plan.json).
#include <cstddef>
#include <cstdint>
#include <string>

#include "ltl2cbf/driver.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ltl2cbf;
  const driver::Compilation c =
      driver::load_plan_text("fuzz.json", std::string(reinterpret_cast<const char*>(data), size));
  if (!c.ok() && !c.diagnostics.has_errors()) __builtin_trap();
  (void)format_diagnostics(c.diagnostics);
  return 0;
}
