// The firmware's closed loop (examples/firmware/mission_loop.hpp) on the
// host. Prints the same summary; given the firmware's output, also checks
// that the switching steps are the same and that every sampled control
// agrees to within 1e-9 (the stated tolerance: both sides compute in IEEE
// double; only the C libraries' pow/sqrt/hypot may differ in the last bits).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "mission_loop.hpp"

int main(int argc, char** argv) {
  std::map<std::uint32_t, std::vector<double>> host_controls;
  const firmware::Summary s = firmware::run_paper(2, 200000, [&](std::uint32_t step, const double* u) {
    if (step % firmware::kControlSamplePeriod == 0) host_controls[step].assign(u, u + firmware::Plan::kStateDim);
  });
  std::string summary;
  firmware::print_summary(s, [&](const char* line) { summary += line; });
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
      for (std::size_t c = 0; c < firmware::Plan::kStateDim; ++c) {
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
