// The paper's closed loop, shared by the firmware (examples/firmware/main.cpp)
// and its host twin (tests/firmware/host_reference.cpp), so that both run the
// same code: the runtime's executor on the generated plan, single integrators
// integrated exactly (x ← x + dt·u), until `cycles` cycles are complete.
//
// Precision: double on both sides. The Cortex-M4F's FPU is single precision,
// so doubles are done in software there; in exchange, both builds compute the
// same IEEE-754 operations (with -ffp-contract=off), so the switching steps
// match exactly and the controls agree to rounding (the only difference is
// the C libraries' pow and sqrt, which are correctly rounded or within 1 ulp).
// A float build would need a Scalar parameter in the runtime: future work.
#pragma once

#include <cstdint>

#include "ltl2cbf_rt/executor.hpp"
#include "plan_data.hpp"

namespace firmware {

using Plan = ltl2cbf::generated::paper::Plan;

struct Summary {
  std::uint32_t steps = 0;
  std::uint32_t cycles = 0;
  std::uint32_t switches = 0;
  std::uint32_t switch_steps[32] = {};  ///< the first 32 switching steps
  std::uint64_t checksum = 1469598103934665603ull;  ///< FNV-1a over the controls rounded to 1e-9
  double control_sum = 0;                          ///< Σ|u| over all steps
};

/// Runs until `cycles` cycles are complete or `max_steps` steps; `on_step`
/// (if not null) sees every step's index and controls.
template <class OnStep>
Summary run_paper(std::uint32_t cycles, std::uint32_t max_steps, OnStep&& on_step) {
  const Plan plan{};
  ltl2cbf::rt::Executor<Plan> exec(plan);
  double x[Plan::kStateDim], u[Plan::kStateDim];
  for (std::size_t i = 0; i < Plan::kNumAgents; ++i) {
    x[2 * i] = Plan::agent(i).x0;
    x[2 * i + 1] = Plan::agent(i).y0;
  }
  const double dt = Plan::parameters().dt;
  Summary s;
  while (exec.cycles_completed() < cycles && s.steps < max_steps) {
    const auto status = exec.step(x, u);
    if (status == ltl2cbf::rt::StepStatus::kSwitched) {
      if (s.switches < 32) s.switch_steps[s.switches] = s.steps;
      ++s.switches;
    }
    for (std::size_t k = 0; k < Plan::kStateDim; ++k) {
      x[k] += dt * u[k];
      const double q = u[k] * 1e9;
      const std::int64_t rounded = static_cast<std::int64_t>(q < 0 ? q - 0.5 : q + 0.5);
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

inline constexpr std::uint32_t kControlSamplePeriod = 500;

/// Writes `label` then `v` in decimal and a newline into `out` (no printf on
/// the firmware side); returns the length.
inline int format_line(char* out, const char* label, std::uint64_t v) {
  int k = 0;
  for (const char* p = label; *p; ++p) out[k++] = *p;
  char digits[24];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v);
  while (n) out[k++] = digits[--n];
  out[k++] = '\n';
  out[k] = 0;
  return k;
}

/// "u STEP HEX HEX HEX HEX": a step's controls as the bits of each double.
template <class Write>
void print_controls(std::uint32_t step, const double* u, Write&& write) {
  static const char* hex = "0123456789abcdef";
  char line[16 + 17 * Plan::kStateDim];
  int k = 0;
  line[k++] = 'u';
  line[k++] = ' ';
  char digits[12];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + step % 10);
    step /= 10;
  } while (step);
  while (n) line[k++] = digits[--n];
  for (std::size_t c = 0; c < Plan::kStateDim; ++c) {
    std::uint64_t bits;
    __builtin_memcpy(&bits, &u[c], sizeof bits);
    line[k++] = ' ';
    for (int b = 15; b >= 0; --b) line[k++] = hex[(bits >> (4 * b)) & 15];
  }
  line[k++] = '\n';
  line[k] = 0;
  write(line);
}

/// The summary as text lines, identical on both sides: "steps N", "cycles N",
/// "switch K at step N", "checksum HEX", "control_sum_e6 N" (Σ|u|·10⁶, rounded).
template <class Write>
void print_summary(const Summary& s, Write&& write) {
  char line[64];
  auto dec = [&](const char* label, std::uint64_t v) {
    format_line(line, label, v);
    write(line);
  };
  dec("steps ", s.steps);
  dec("cycles ", s.cycles);
  for (std::uint32_t i = 0; i < s.switches && i < 32; ++i) {
    char label[40];
    const int k = format_line(label, "switch ", i + 1) - 1;  // drop the newline
    const char* tail = " at step ";
    for (int j = 0; tail[j]; ++j) label[k + j] = tail[j];
    label[k + 9] = 0;
    dec(label, s.switch_steps[i]);
  }
  static const char* hex = "0123456789abcdef";
  int k = 0;
  for (const char* p = "checksum "; *p; ++p) line[k++] = *p;
  for (int b = 15; b >= 0; --b) line[k++] = hex[(s.checksum >> (4 * b)) & 15];
  line[k++] = '\n';
  line[k] = 0;
  write(line);
  dec("control_sum_e6 ", static_cast<std::uint64_t>(s.control_sum * 1e6 + 0.5));
}

}  // namespace firmware
