// Where the CLI's output goes: diagnostics to standard error, results to files
// or standard output, every write checked.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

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

Progress terminal_progress() {
  if (!::isatty(STDERR_FILENO)) return {};
  using Clock = std::chrono::steady_clock;
  struct Bar {
    Clock::time_point start = Clock::now(), drawn{};
    bool shown = false;
  };
  auto bar = std::make_shared<Bar>();
  return [bar](const char* stage, std::size_t done, std::size_t total) {
    const auto now = Clock::now();
    if (done >= total) {  // the stage is over: erase its bar
      if (bar->shown) std::fprintf(stderr, "\r\033[K");
      bar->shown = false;
      return;
    }
    // Not for compiles that end within half a second; at most ten redraws a second.
    if (now - bar->start < std::chrono::milliseconds(500) || now - bar->drawn < std::chrono::milliseconds(100)) return;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * static_cast<double>(done) / static_cast<double>(total));
    std::fprintf(stderr, "\r\033[K%-12s [%.*s%*s] %zu/%zu", stage, filled, "##############################",
                 kWidth - filled, "", done, total);
    std::fflush(stderr);
    bar->drawn = now;
    bar->shown = true;
  };
}

void add_compile_options(CLI::App* cmd, driver::CompileOptions& options) {
  options.progress = terminal_progress();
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
