// Test helper: run the ltl2cbf binary as a user would and capture its stdout,
// stderr and exit status.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ltl2cbf::testing {

struct CliResult {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `ltl2cbf ARGS` in `dir` (so that file names in messages are relative),
/// with `stdin_text` on standard input.
inline CliResult run_cli(const std::string& dir, const std::string& args, const std::string& stdin_text = "") {
  const auto tmp = std::filesystem::temp_directory_path() / ("ltl2cbf_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(tmp);
  const std::string in = (tmp / "in").string(), out = (tmp / "out").string(), err = (tmp / "err").string();
  std::ofstream(in, std::ios::binary) << stdin_text;
  const std::string cmd = "cd '" + dir + "' && '" + LTL2CBF_BINARY + "' " + args + " <'" + in + "' >'" + out +
                          "' 2>'" + err + "'";
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

}  // namespace ltl2cbf::testing
