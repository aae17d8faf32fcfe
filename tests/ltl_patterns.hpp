// Test and benchmark helper: the 146 formulas of tests/data/ltl_patterns.csv
// with the reference columns measured for Spot 2.12 and ltl2ba 1.1.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ltl2cbf::testing {

struct Pattern {
  std::string id, family, formula;
  int spot_states = 0, ltl2ba_states = 0;
  double spot_us = 0, ltl2ba_us = 0;
};

/// Reads `dir`/ltl_patterns.csv (the formula column has no commas).
inline std::vector<Pattern> load_patterns(const std::string& dir) {
  std::ifstream in(dir + "/ltl_patterns.csv");
  std::vector<Pattern> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) c.push_back(cell);
    out.push_back({c[0], c[1], c[2], std::stoi(c[3]), std::stoi(c[7]), std::stod(c[9]), std::stod(c[10])});
  }
  return out;
}

}  // namespace ltl2cbf::testing
