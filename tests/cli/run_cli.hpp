// Test helper: run the ltl2cbf binary as a user would and capture its stdout,
// stderr and exit status.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

/// Whether goldens are being rewritten: LTL2CBF_UPDATE_GOLDENS=1 ctest -R ...
/// writes each golden from what the test saw (review the diff before
/// committing it) instead of comparing.
inline bool updating_goldens() {
  const char* v = std::getenv("LTL2CBF_UPDATE_GOLDENS");
  return v != nullptr && *v != '\0' && std::string(v) != "0";
}

/// `actual` is what `golden` (a file) holds, or, when updating, becomes it.
/// Returns whether they agreed (always true when updating).
inline bool expect_golden(const std::string& actual, const std::string& golden, const std::string& what) {
  if (updating_goldens()) {
    std::ofstream(golden, std::ios::binary) << actual;
    return true;
  }
  const std::string expected = slurp(golden);
  EXPECT_EQ(actual, expected) << what << " (golden " << golden << "; LTL2CBF_UPDATE_GOLDENS=1 rewrites it)";
  return actual == expected;
}

/// The words of a text with the numbers in it apart: numbers compare within
/// `relative` (and `absolute` near zero), every other character exactly.
struct NumberedText {
  std::string words;            ///< the text with each number replaced by '#'
  std::vector<double> numbers;  ///< the numbers, in order
};
inline NumberedText numbered_text(const std::string& text) {
  NumberedText out;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const bool starts =
        std::isdigit(static_cast<unsigned char>(c)) ||
        ((c == '-' || c == '.') && i + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[i + 1])));
    const bool inside_word = i > 0 && (std::isalpha(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_');
    if (starts && !inside_word) {
      char* end = nullptr;
      const double v = std::strtod(text.c_str() + i, &end);
      const std::size_t used = static_cast<std::size_t>(end - (text.c_str() + i));
      if (used > 0) {
        out.numbers.push_back(v);
        out.words += '#';
        i += used;
        continue;
      }
    }
    out.words += c;
    ++i;
  }
  return out;
}

/// As expect_golden, for reports whose printed figures may move in their last
/// digits between compilers and machines: the text must match exactly but for
/// its numbers, each within `relative` of the golden's (or `absolute`).
inline void expect_golden_numbers(const std::string& actual, const std::string& golden, const std::string& what,
                                  double relative, double absolute) {
  if (updating_goldens()) {
    std::ofstream(golden, std::ios::binary) << actual;
    return;
  }
  const NumberedText a = numbered_text(actual), e = numbered_text(slurp(golden));
  if (a.words != e.words || a.numbers.size() != e.numbers.size()) {
    EXPECT_EQ(actual, slurp(golden)) << what << " (golden " << golden << "; LTL2CBF_UPDATE_GOLDENS=1 rewrites it)";
    return;
  }
  for (std::size_t k = 0; k < a.numbers.size(); ++k) {
    const double x = a.numbers[k], y = e.numbers[k];
    EXPECT_LE(std::abs(x - y), std::max(absolute, relative * std::max(std::abs(x), std::abs(y))))
        << what << ": number " << k << " of the report is " << x << ", the golden's " << y << "\n"
        << actual;
  }
}

/// Runs `ltl2cbf ARGS` in `dir` (so that file names in messages are relative),
/// with `stdin_text` on standard input.
inline CliResult run_cli(const std::string& dir, const std::string& args, const std::string& stdin_text = "") {
  const auto tmp = std::filesystem::temp_directory_path() / ("ltl2cbf_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(tmp);
  const std::string in = (tmp / "in").string(), out = (tmp / "out").string(), err = (tmp / "err").string();
  std::ofstream(in, std::ios::binary) << stdin_text;
  const std::string cmd =
      "cd '" + dir + "' && '" + LTL2CBF_BINARY + "' " + args + " <'" + in + "' >'" + out + "' 2>'" + err + "'";
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

}  // namespace ltl2cbf::testing
