// Missions for teams of any size, generated: for tests and benchmarks of
// large teams (compile time against team size).
#pragma once

#include <cstdio>
#include <string>

namespace ltl2cbf::testing {

/// n single integrators, each in its own square of the workspace with two
/// cells: visit A, then stay in B for ever (F(A ∧ F G B)). Independent
/// parts: the whole formula's automaton has 3^n states, each part's 3.
inline std::string sequencing_team(int n) {
  std::string s = "workspace [-3.0, 3.0] x [-3.0, 3.0]\n";
  int cols = 1;
  while (cols * cols < n) ++cols;
  const double pitch = 5.4 / cols;
  std::string spec;
  char line[256];
  for (int i = 0; i < n; ++i) {
    const double x = -2.7 + pitch * (i % cols + 0.5), y = -2.7 + pitch * (i / cols + 0.5);
    std::snprintf(line, sizeof line, "agent r%d single_integrator at (%.3f, %.3f)\n", i, x - 0.3 * pitch,
                  y - 0.3 * pitch);
    s += line;
    std::snprintf(line, sizeof line, "region A%d circle center (%.3f, %.3f) radius %.3f\n", i, x + 0.25 * pitch,
                  y - 0.25 * pitch, 0.12 * pitch);
    s += line;
    std::snprintf(line, sizeof line, "region B%d circle center (%.3f, %.3f) radius %.3f\n", i, x + 0.25 * pitch,
                  y + 0.25 * pitch, 0.12 * pitch);
    s += line;
    std::snprintf(line, sizeof line, "%sF(r%d.A%d & F G r%d.B%d)", i ? " & " : "", i, i, i, i);
    spec += line;
  }
  return s + "spec: " + spec + "\n";
}

/// n GRITSbots packed in a block at the left that spread over a grid of n
/// cells, one each, visited again and again (G F r_i.C_i), as
/// specs/coverage100.ltl for n = 100.
inline std::string coverage_team(int n) {
  std::string s = "workspace [-3.0, 3.0] x [-3.0, 3.0]\nparam dt = 0.033\n";
  int cols = 1;
  while (cols * cols < n) ++cols;
  const double pitch = 5.4 / cols, radius = pitch * 0.27 < 0.15 ? pitch * 0.27 : 0.15;
  std::string spec;
  char line[256];
  for (int i = 0; i < n; ++i) {
    std::snprintf(line, sizeof line, "agent r%d unicycle at (%.3f, %.3f) heading 0.0 speed 0.2\n", i,
                  -2.7 + 0.3 * (i % cols), -0.15 * (cols - 1) + 0.3 * (i / cols));
    s += line;
    std::snprintf(line, sizeof line, "region C%d circle center (%.3f, %.3f) radius %.3f\n", i,
                  -2.7 + pitch * (i % cols + 0.5), -2.7 + pitch * (i / cols + 0.5), radius);
    s += line;
    std::snprintf(line, sizeof line, "%sG F r%d.C%d", i ? " & " : "", i, i);
    spec += line;
  }
  return s + "spec: " + spec + "\n";
}

/// n GRITSbots as in coverage_team(), at any n: the workspace grows with the
/// team (0.6 m of side per column of the block, so the block fills its left
/// half whatever n), the robots 0.3 m apart, the cells of radius 0.15 m on a
/// grid over the workspace less a 0.25 m border; for n = 100 the mission of
/// specs/coverage100.ltl.
inline std::string coverage_block(int n) {
  int cols = 1;
  while (cols * cols < n) ++cols;
  const double half = 0.3 * cols, pitch = (2 * half - 0.5) / cols;
  char line[256];
  std::snprintf(line, sizeof line, "workspace [%.3f, %.3f] x [%.3f, %.3f]\nparam dt = 0.033\n", -half, half, -half,
                half);
  std::string s = line, spec;
  for (int i = 0; i < n; ++i) {
    std::snprintf(line, sizeof line, "agent r%d unicycle at (%.3f, %.3f) heading 0.0 speed 0.2\n", i,
                  -half + 0.3 + 0.3 * (i % cols), -0.15 * (cols - 1) + 0.3 * (i / cols));
    s += line;
    std::snprintf(line, sizeof line, "region C%d circle center (%.3f, %.3f) radius 0.150\n", i,
                  -half + 0.25 + pitch * (i % cols + 0.5), -half + 0.25 + pitch * (i / cols + 0.5));
    s += line;
    std::snprintf(line, sizeof line, "%sG F r%d.C%d", i ? " & " : "", i, i);
    spec += line;
  }
  return s + "spec: " + spec + "\n";
}

}  // namespace ltl2cbf::testing
