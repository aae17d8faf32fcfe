// The CLI as users run it: the real binary, its stdout, stderr and exit status.
// Golden diagnostics: every tests/diagnostics/<case>.formulas is translated
// with -F and its stderr must equal <case>.expected (exit status 1).
#include <gtest/gtest.h>

#include "cli/run_cli.hpp"

#include <sys/wait.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace {

using ltl2cbf::testing::slurp;
using CliRun = ltl2cbf::testing::CliResult;

CliRun run(const std::string& args, const std::string& stdin_text = "") {
  return ltl2cbf::testing::run_cli(".", args, stdin_text);
}

TEST(TranslateCli, PaperFormulaPrintsHoa) {
  const CliRun r = run("translate -f 'G(F((r1.A & r2.B) & F(r1.C & r2.C))) & G(link & !r1.O & !r2.O)'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("HOA: v1\n", 0), 0u);
  EXPECT_NE(r.out.find("AP: 7 \"r1.A\" \"r2.B\" \"r1.C\" \"r2.C\" \"link\" \"r1.O\" \"r2.O\"\n"), std::string::npos);
  EXPECT_NE(r.out.find("acc-name: Buchi\nAcceptance: 1 Inf(0)\n"), std::string::npos);
  EXPECT_NE(r.out.find("--END--\n"), std::string::npos);
  EXPECT_EQ(r.err, "");
}

TEST(TranslateCli, StatsOneLinePerFormulaFromStdin) {
  const CliRun r = run("translate -F - --stats", "GFa\n\nFa & Gb\n");
  EXPECT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    ++count;
    int states = 0, edges = 0;
    long long micros = -1;
    ASSERT_EQ(std::sscanf(line.c_str(), "%d,%d,%lld", &states, &edges, &micros), 3) << line;
    EXPECT_GT(states, 0);
    EXPECT_GE(micros, 0);
  }
  EXPECT_EQ(count, 2);
}

// Each reduction can be switched off: "F a U F(!F b W b)" is valid, which the
// obligation minimisation sees (one state) and the construction alone does not.
TEST(TranslateCli, WithoutSwitchesReductionsOff) {
  const auto states = [](const CliRun& r) { return std::atoi(r.out.c_str()); };
  const CliRun all = run("translate -f 'F a U F(!F b W b)' --stats");
  EXPECT_EQ(all.status, 0) << all.err;
  EXPECT_EQ(states(all), 1);
  const CliRun without = run("translate -f 'F a U F(!F b W b)' --stats --without wdba --without containment");
  EXPECT_EQ(without.status, 0) << without.err;
  EXPECT_GT(states(without), 1);
  for (const char* r : {"simplify", "simulation", "reverse"})
    EXPECT_EQ(run(std::string("translate -f 'F a' --stats --without ") + r).status, 0) << r;
  const CliRun bad = run("translate -f a --without everything");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("everything"), std::string::npos) << bad.err;
}

// --profile: one line per stage after the automata, the shares summing to
// 100; a merge runs for the five-state automaton of G F !b | F !a, and the
// stages never reached ran zero times. An unwritable file is an error.
TEST(TranslateCli, ProfileWritesEachStagesTime) {
  const CliRun r = run("translate -f 'GF!b | F!a' -f 'Ga' --stats --profile -");
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  std::getline(lines, line);
  std::getline(lines, line);
  std::getline(lines, line);
  EXPECT_EQ(line, "stage,runs,microseconds,share");
  std::map<std::string, long long> runs;
  double shares = 0;
  while (std::getline(lines, line)) {
    char name[32];
    long long count = 0, micros = 0;
    double share = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%31[a-z],%lld,%lld,%lf", name, &count, &micros, &share), 4) << line;
    runs[name] = count;
    shares += share;
  }
  EXPECT_EQ(runs.size(), 9u);
  EXPECT_EQ(runs["simplify"], 2);
  EXPECT_GE(runs["construction"], 2);
  EXPECT_EQ(runs["merge"], 1);
  EXPECT_NEAR(shares, 100, 0.5);
  const CliRun unwritable = run("translate -f a --stats --profile /nonexistent/dir/p.csv");
  EXPECT_EQ(unwritable.status, 1);
  EXPECT_NE(unwritable.err.find("/nonexistent/dir/p.csv"), std::string::npos) << unwritable.err;
}

TEST(TranslateCli, DotOutput) {
  const CliRun r = run("translate -f 'a U b' --dot");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("digraph", 0), 0u);
}

TEST(TranslateCli, UsageErrors) {
  EXPECT_EQ(run("translate").status, 1);
  EXPECT_EQ(run("translate -f").status, 1);
  EXPECT_EQ(run("translate --bogus -f a").status, 1);
  EXPECT_EQ(run("frobnicate").status, 1);
  const CliRun missing = run("translate -F /nonexistent/file.ltl");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("cannot read '/nonexistent/file.ltl'"), std::string::npos);
}

TEST(TranslateCli, BadFormulaOnTheCommandLine) {
  const CliRun r = run("translate -f 'G(a -> X b)'");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("<formula>:1:8: error: the next operator 'X' is not supported", 0), 0u) << r.err;
}

TEST(TranslateCli, GoldenDiagnostics) {
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(LTL2CBF_TEST_DIAGNOSTICS)) {
    if (entry.path().extension() != ".formulas") continue;
    ++cases;
    const std::string name = entry.path().filename().string();
    // CliRun from the diagnostics folder so that file names in messages are relative.
    const CliRun r = run("translate -F '" + entry.path().string() + "' --stats");
    std::filesystem::path golden = entry.path();
    golden.replace_extension(".expected");
    // The golden files name the input by its file name only.
    std::string err = r.err;
    const std::string prefix = entry.path().parent_path().string() + "/";
    for (std::size_t at; (at = err.find(prefix)) != std::string::npos;) err.erase(at, prefix.size());
    EXPECT_EQ(r.status, 1) << name;
    ltl2cbf::testing::expect_golden(err, golden.string(), name);
  }
  EXPECT_GE(cases, 3);
}

}  // namespace
