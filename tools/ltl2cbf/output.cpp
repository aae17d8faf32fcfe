// Where the CLI's output goes: diagnostics to standard error, results to files
// or standard output, every write checked.
#include <cstdio>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "ltl2cbf/sim/events.hpp"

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

void add_compile_options(CLI::App* cmd, driver::CompileOptions& options) {
  cmd->add_flag("--robotarium", options.robotarium,
                "plan for the Robotarium: every agent a GRITSbot unicycle (0.2 m/s, its wheel limits and body) at "
                "0.033 s");
  cmd->add_option_function<std::vector<std::string>>(
         "--param",
         [&options](const std::vector<std::string>& items) {
           for (const std::string& item : items) {
             const auto eq = item.find('=');
             options.parameters[item.substr(0, eq)] = eq == std::string::npos ? std::string() : item.substr(eq + 1);
           }
         },
         "set a mission parameter, replacing the file's (e.g. --param dt=0.033 --param formulation=distance)")
      ->type_name("NAME=VALUE")
      ->check(CLI::Validator(
          [](std::string& s) {
            const auto eq = s.find('=');
            return eq == std::string::npos || eq == 0 || eq + 1 == s.size() ? "expected NAME=VALUE, not '" + s + "'"
                                                                            : std::string();
          },
          ""));
}

std::optional<std::vector<sim::WorldEvent>> read_events(const std::string& path, const mission::Mission& m) {
  Diagnostics d;
  auto text = driver::read_input_file(path, d);
  if (!text) {
    report(d);
    return std::nullopt;
  }
  const SourceBuffer source(path, std::move(*text));
  auto events = sim::parse_events(source, m, d);
  report(d);
  return events;
}

}  // namespace ltl2cbf::cli
