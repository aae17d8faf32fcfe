// Where the CLI's output goes: diagnostics to standard error, results to files
// or standard output, every write checked.
#include <cstdio>
#include <fstream>
#include <iostream>

#include "commands.hpp"

namespace ltl2cbf::cli {

int report(const Diagnostics& diagnostics) {
  format_diagnostics(std::cerr, diagnostics);
  return diagnostics.has_errors() ? 1 : 0;
}

int fail(const std::string& message) {
  std::cerr << "ltl2cbf: error: " << message << "\n";
  return 1;
}

bool write_output(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text;
    std::cout.flush();
    if (!std::cout) {
      fail("cannot write to standard output");
      return false;
    }
    return true;
  }
  std::ofstream f(path, std::ios::binary);
  if (!f) {
    fail("cannot write '" + path + "'");
    return false;
  }
  f << text;
  f.close();
  if (!f) {
    fail("cannot write '" + path + "'");
    return false;
  }
  return true;
}

}  // namespace ltl2cbf::cli
