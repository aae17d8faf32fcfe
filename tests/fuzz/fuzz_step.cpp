// libFuzzer harness: the command path that the Python module, simulate and
// the DDS-free hosts call — HostExecutor::step and step_unicycle on the
// paper's mission on GRITSbots — fed arbitrary poses, points and nominal
// inputs (the bytes as doubles, NaN and infinities included). Every command
// must be finite, and zero whenever the step reports kInvalidInput.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/sim/host_plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ltl2cbf;
  static const driver::Compilation plan = [] {
    driver::CompileOptions o;
    o.robotarium = true;
    return driver::compile_mission_file(LTL2CBF_SPECS "/paper.ltl", o);
  }();
  if (!plan.ok()) __builtin_trap();
  static const sim::HostPlan host(*plan.mission, *plan.plan, plan.mission->params.dt);
  static sim::HostExecutor exec(host);
  const std::size_t n = plan.mission->agents.size();
  // Poses (3n), then points (2n) and a nominal input (2n); missing values are the start poses.
  std::vector<double> values(7 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = plan.mission->agents[i];
    for (double* p : {&values[3 * i], &values[3 * n + 2 * i]}) p[0] = a.start.x, p[1] = a.start.y;
    values[3 * i + 2] = a.heading;
  }
  std::memcpy(values.data(), data, std::min(size, values.size() * sizeof(double)));
  if (size > 0 && data[0] % 8 == 0) exec.reset();
  auto check = [&](rt::StepStatus status, const std::vector<double>& u) {
    for (double v : u) {
      if (!std::isfinite(v)) __builtin_trap();
      if (status == rt::StepStatus::kInvalidInput && v != 0) __builtin_trap();
    }
  };
  std::vector<double> dxu(2 * n), u(2 * n);
  check(exec.step_unicycle(values.data(), dxu.data()), dxu);
  check(exec.step(values.data() + 3 * n, u.data(), values.data() + 5 * n), u);
  check(exec.step(values.data() + 3 * n, u.data()), u);
  return 0;
}
