// The firmware's closed loop on the host, in C++ over the runtime's Executor
// directly (not through the C interface the firmware uses), in double: the
// same loop as examples/firmware/mission_loop.c, printed by its functions.
//
//   host_reference                 prints the summary (exit 1 unless 2 cycles)
//   host_reference OUT             OUT: a double run (firmware, or the host C
//                                  program tests/firmware/c_loop_host.c). The
//                                  same steps, cycles, switching steps and
//                                  proposition trace; every sampled control
//                                  within 1e-9 (both sides compute in IEEE
//                                  double; only the C libraries' sqrt/hypot may
//                                  differ in the last bits).
//   host_reference --float OUT REF OUT: a float run on a board, REF: the same
//                                  float program on the host. OUT and REF agree
//                                  line for line (steps, switching steps,
//                                  checksum of every control's bits, trace);
//                                  OUT's proposition trace (the sets, in order)
//                                  is this double run's; and at every step each
//                                  safety literal of the active problem keeps
//                                  its sign.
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

std::uint32_t holding(const double* x) {
  std::uint32_t mask = 0;
  for (std::size_t k = 0; k < Plan::kNumPropositions; ++k)
    if (Plan::value(k, x) >= 0) mask |= std::uint32_t{1} << k;
  return mask;
}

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
    on_step(s.steps, u);
    if (status == ltl2cbf::rt::StepStatus::kSwitched) {
      if (s.switches < MISSION_MAX_SWITCHES) s.switch_steps[s.switches] = s.steps;
      ++s.switches;
    } else if (status != ltl2cbf::rt::StepStatus::kTracking) {
      ++s.bad_status;
    }
    const std::uint32_t holds = holding(x), problem = static_cast<std::uint32_t>(exec.problem());
    const std::uint32_t n = s.trace_length;
    if (n == 0 || (n <= MISSION_MAX_TRACE && (s.trace_holds[n - 1] != holds || s.trace_problem[n - 1] != problem))) {
      if (n < MISSION_MAX_TRACE) {
        s.trace_step[n] = s.steps;
        s.trace_holds[n] = holds;
        s.trace_problem[n] = problem;
      }
      ++s.trace_length;
    }
    for (std::size_t k = 0; k < Plan::kStateDim; ++k) {
      x[k] += dt * u[k];
      unsigned char bytes[sizeof(double)];
      std::memcpy(bytes, &u[k], sizeof bytes);
      for (unsigned char b : bytes) {
        s.checksum ^= b;
        s.checksum *= 1099511628211ull;
      }
      s.control_sum += u[k] < 0 ? -u[k] : u[k];
    }
    ++s.steps;
  }
  s.cycles = static_cast<std::uint32_t>(exec.cycles_completed());
  return s;
}

std::string summary_text;
void append_line(const char* line) { summary_text += line; }

bool starts(const std::string& line, const char* prefix) { return line.rfind(prefix, 0) == 0; }
std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}
// The board's own measurements, which no other run shares.
bool measurement(const std::string& line) {
  return starts(line, "stack_") || starts(line, "instructions_") || starts(line, "precision ");
}

struct TraceEntry {
  std::uint32_t holds, step, problem;
};
std::vector<TraceEntry> trace_of(const std::vector<std::string>& lines) {
  std::vector<TraceEntry> out;
  for (const auto& line : lines) {
    TraceEntry e{};
    if (std::sscanf(line.c_str(), "trace %x at step %u in problem %u", &e.holds, &e.step, &e.problem) == 3)
      out.push_back(e);
  }
  return out;
}

int compare_float(const std::vector<std::string>& board, const std::vector<std::string>& host_float,
                  const mission_summary& host_double) {
  std::vector<std::string> a, b;
  for (const auto& l : board)
    if (!measurement(l)) a.push_back(l);
  for (const auto& l : host_float)
    if (!measurement(l)) b.push_back(l);
  if (a.empty() || a != b) {
    std::printf("the float runs on the board and on the host differ (%zu and %zu lines)\n", a.size(), b.size());
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
      if (a[i] != b[i]) {
        std::printf("first difference:\n  board: %s\n  host:  %s\n", a[i].c_str(), b[i].c_str());
        break;
      }
    return 1;
  }
  const auto trace = trace_of(board);
  std::uint32_t length = 0;
  for (const auto& l : board) std::sscanf(l.c_str(), "trace_length %u", &length);
  if (trace.empty() || length != trace.size() || length > MISSION_MAX_TRACE) {
    std::printf("the float trace is incomplete (%u entries, %zu recorded)\n", length, trace.size());
    return 1;
  }
  // The same sets of propositions in the same order as in double.
  if (host_double.trace_length != trace.size()) {
    std::printf("proposition traces differ in length: float %zu, double %u\n", trace.size(), host_double.trace_length);
    return 1;
  }
  for (std::size_t i = 0; i < trace.size(); ++i)
    if (trace[i].holds != host_double.trace_holds[i] || trace[i].problem != host_double.trace_problem[i]) {
      std::printf("proposition traces differ at entry %zu: float %x in problem %u, double %x in problem %u\n", i,
                  trace[i].holds, trace[i].problem, host_double.trace_holds[i], host_double.trace_problem[i]);
      return 1;
    }
  // Each entry covers every step until the next: the safety literals of the
  // active problem hold (or fail) as their sense asks at every step.
  for (const auto& e : trace) {
    const auto& p = Plan::problem(e.problem);
    for (std::size_t k = 0; k < p.safe_count; ++k) {
      const bool holds = (e.holds >> p.safe[k].proposition) & 1;
      if (holds != (p.safe[k].sense > 0)) {
        std::printf("step %u: safety literal %zu of problem %u lost its sign\n", e.step, k, e.problem);
        return 1;
      }
    }
  }
  std::printf("float: board and host agree on all %zu lines; %zu trace entries as in double; safety kept\n", a.size(),
              trace.size());
  return 0;
}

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
  if (std::strcmp(argv[1], "--float") == 0) {
    if (argc != 4) {
      std::fprintf(stderr, "usage: host_reference --float BOARD_OUTPUT HOST_FLOAT_OUTPUT\n");
      return 1;
    }
    return compare_float(lines_of(argv[2]), lines_of(argv[3]), s);
  }
  // Compare with a double run's output.
  std::string fw_summary;
  double worst = 0, fw_control_sum = -1;
  std::size_t compared = 0;
  for (const std::string& line : lines_of(argv[1])) {
    if (starts(line, "u ")) {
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
    } else if (starts(line, "control_sum_e3 ")) {
      fw_control_sum = std::stod(line.substr(15));
    } else if (!starts(line, "checksum ") && !measurement(line)) {
      fw_summary += line + "\n";
    }
  }
  std::string expected, line;
  for (std::istringstream lines(summary); std::getline(lines, line);)
    if (!starts(line, "checksum ") && !starts(line, "control_sum_e3 ")) expected += line + "\n";
  // Σ|u| over ~8e5 values, in units of 1e-3: equal to within rounding of the last unit.
  const double host_control_sum = s.control_sum * 1e3;
  if (!(std::fabs(fw_control_sum - host_control_sum) <= 1)) {
    std::printf("control sums differ: firmware %.0f, host %.1f (units of 1e-3)\n", fw_control_sum, host_control_sum);
    return 1;
  }
  std::printf("compared %zu sampled steps; largest control difference %.3g\n", compared, worst);
  if (fw_summary != expected) {
    std::printf("the steps, cycles, switching steps or traces differ:\n--- firmware\n%s--- host\n%s",
                fw_summary.c_str(), expected.c_str());
    return 1;
  }
  if (compared < 90 || !(worst <= 1e-9)) {
    std::printf("controls differ beyond 1e-9 (or too few samples)\n");
    return 1;
  }
  return 0;
}
