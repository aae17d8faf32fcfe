// The firmware's closed loop on the host, in C++ over the runtime's Executor
// directly (not through the C interface the firmware uses): the same loop as
// examples/firmware/mission_loop.c, printed by its functions. Given the
// firmware's output (or the host C program's, tests/firmware/c_loop_host.c),
// also checks that the switching steps are the same and that every sampled
// control agrees to within 1e-9 (the stated tolerance: both sides compute in
// IEEE double; only the C libraries' pow/sqrt/hypot may differ in the last bits).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ltl2cbf_rt/executor.hpp"
#include "mission_loop.h"
#include "plan_data.hpp"

namespace {

using Plan = ltl2cbf::generated::paper::Plan;

// As mission_run(), with the Executor in C++.
template <class OnStep>
mission_summary run_paper(std::uint32_t cycles, std::uint32_t max_steps, OnStep&& on_step) {
  const Plan plan{};
  ltl2cbf::rt::Executor<Plan> exec(plan);
  double x[Plan::kStateDim], u[Plan::kStateDim];
  for (std::size_t i = 0; i < Plan::kNumAgents; ++i) {
    x[2 * i] = Plan::agent(i).x0;
    x[2 * i + 1] = Plan::agent(i).y0;
  }
  const double dt = Plan::parameters().dt;
  mission_summary s{};
  s.checksum = 1469598103934665603ull;
  while (exec.cycles_completed() < cycles && s.steps < max_steps) {
    const auto status = exec.step(x, u);
    if (status == ltl2cbf::rt::StepStatus::kSwitched) {
      if (s.switches < MISSION_MAX_SWITCHES) s.switch_steps[s.switches] = s.steps;
      ++s.switches;
    } else if (status != ltl2cbf::rt::StepStatus::kTracking) {
      ++s.bad_status;
    }
    for (std::size_t k = 0; k < Plan::kStateDim; ++k) {
      const double q = u[k] * 1e9;
      const std::int64_t rounded = static_cast<std::int64_t>(q < 0 ? q - 0.5 : q + 0.5);
      x[k] += dt * u[k];
      for (int b = 0; b < 8; ++b) {
        s.checksum ^= static_cast<std::uint8_t>(static_cast<std::uint64_t>(rounded) >> (8 * b));
        s.checksum *= 1099511628211ull;
      }
      s.control_sum += u[k] < 0 ? -u[k] : u[k];
    }
    on_step(s.steps, u);
    ++s.steps;
  }
  s.cycles = static_cast<std::uint32_t>(exec.cycles_completed());
  return s;
}

std::string summary_text;
void append_line(const char* line) { summary_text += line; }

}  // namespace

int main(int argc, char** argv) {
  std::map<std::uint32_t, std::vector<double>> host_controls;
  const mission_summary s = run_paper(2, 200000, [&](std::uint32_t step, const double* u) {
    if (step % MISSION_CONTROL_SAMPLE_PERIOD == 0) host_controls[step].assign(u, u + Plan::kStateDim);
  });
  mission_print_summary(&s, append_line);
  const std::string& summary = summary_text;
  std::fputs(summary.c_str(), stdout);
  if (argc < 2) return s.cycles == 2 ? 0 : 1;
  // Compare with the firmware's output.
  std::ifstream in(argv[1]);
  std::string line, fw_summary;
  double worst = 0, fw_control_sum = -1;
  std::size_t compared = 0;
  while (std::getline(in, line)) {
    if (line.rfind("u ", 0) == 0) {
      std::istringstream fields(line.substr(2));
      std::uint32_t step = 0;
      fields >> step;
      auto it = host_controls.find(step);
      if (it == host_controls.end()) {
        std::printf("firmware sampled step %u, the host did not reach it\n", step);
        return 1;
      }
      for (std::size_t c = 0; c < Plan::kStateDim; ++c) {
        std::string hex;
        fields >> hex;
        const std::uint64_t bits = std::stoull(hex, nullptr, 16);
        double v;
        std::memcpy(&v, &bits, sizeof v);
        worst = std::fmax(worst, std::fabs(v - it->second[c]));
      }
      ++compared;
    } else if (line.rfind("control_sum_e6 ", 0) == 0) {
      fw_control_sum = std::stod(line.substr(15));
    } else if (line.rfind("checksum ", 0) != 0 && line.rfind("stack_", 0) != 0 && line.rfind("instructions_", 0) != 0) {
      fw_summary += line + "\n";
    }
  }
  std::string expected;
  for (std::istringstream lines(summary); std::getline(lines, line);)
    if (line.rfind("checksum ", 0) != 0 && line.rfind("control_sum_e6 ", 0) != 0) expected += line + "\n";
  // Σ|u| over ~2e5 values, in units of 1e-6: equal to within rounding of the last unit.
  const double host_control_sum = s.control_sum * 1e6;
  if (!(std::fabs(fw_control_sum - host_control_sum) <= 2)) {
    std::printf("control sums differ: firmware %.0f, host %.1f (units of 1e-6)\n", fw_control_sum, host_control_sum);
    return 1;
  }
  std::printf("compared %zu sampled steps; largest control difference %.3g\n", compared, worst);
  if (fw_summary != expected) {
    std::printf("the steps, cycles or switching steps differ:\n--- firmware\n%s--- host\n%s",
                fw_summary.c_str(), expected.c_str());
    return 1;
  }
  if (compared < 90 || !(worst <= 1e-9)) {
    std::printf("controls differ beyond 1e-9 (or too few samples)\n");
    return 1;
  }
  return 0;
}
