// check / compile / inspect through the real binary; golden diagnostics for
// every tests/diagnostics/missions/<case>.ltl (stderr == <case>.expected).
#include <gtest/gtest.h>

#include "cli/run_cli.hpp"
#include "team_missions.hpp"

#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

using ltl2cbf::testing::expect_golden;
using ltl2cbf::testing::expect_golden_numbers;
using ltl2cbf::testing::slurp;
using Result = ltl2cbf::testing::CliResult;

Result run_in(const std::string& dir, const std::string& args) { return ltl2cbf::testing::run_cli(dir, args); }

// `check` of a compile that takes seconds draws a bar on a terminal's
// standard error (and erases it); into a pipe or a file, none.
TEST(MissionCli, LongCompilesShowProgressOnATerminal) {
  const auto file =
      std::filesystem::temp_directory_path() / ("ltl2cbf_progress_" + std::to_string(::getpid()) + ".ltl");
  std::ofstream(file) << ltl2cbf::testing::coverage_block(1000);
  int terminal = -1;
  const pid_t pid = ::forkpty(&terminal, nullptr, nullptr, nullptr);
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(LTL2CBF_BINARY, LTL2CBF_BINARY, "check", file.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::string seen;
  char buffer[4096];
  for (ssize_t got; (got = ::read(terminal, buffer, sizeof buffer)) > 0;)
    seen.append(buffer, static_cast<std::size_t>(got));
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  ::close(terminal);
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << seen;
  EXPECT_NE(seen.find("planning"), std::string::npos) << seen;
  EXPECT_NE(seen.find("/1000"), std::string::npos) << seen;
  EXPECT_NE(seen.find("\r\033[K"), std::string::npos) << "the bar was not erased";
  EXPECT_NE(seen.find(": ok: 1000 independent parts"), std::string::npos) << seen;
  const Result piped = run_in(file.parent_path().string(), "check " + file.filename().string());
  EXPECT_EQ(piped.status, 0);
  EXPECT_EQ(piped.err, "");
  std::filesystem::remove(file);
}

TEST(MissionCli, GoldenDiagnostics) {
  const std::string dir = std::string(LTL2CBF_TEST_DIAGNOSTICS) + "/missions";
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".ltl") continue;
    ++cases;
    const std::string name = entry.path().filename().string();
    const Result r = run_in(dir, "check " + name);
    std::filesystem::path golden = entry.path();
    golden.replace_extension(".expected");
    EXPECT_EQ(r.status, 1) << name;
    expect_golden(r.err, golden.string(), name);
  }
  EXPECT_GE(cases, 15);
}

TEST(MissionCli, CompileAndInspectThePaper) {
  const std::string root = std::string(LTL2CBF_SPECS) + "/..";
  const auto tmp = std::filesystem::temp_directory_path() / ("ltl2cbf_plan_" + std::to_string(::getpid()) + ".json");
  const Result c = run_in(root, "compile specs/paper.ltl -o '" + tmp.string() + "'");
  ASSERT_EQ(c.status, 0) << c.err;
  const Result i = run_in(root, "inspect '" + tmp.string() + "'");
  ASSERT_EQ(i.status, 0) << i.err;
  EXPECT_NE(i.out.find("goal  Γ: r1.A, r2.B\n    safe  Σ: link, !r1.O, !r2.O"), std::string::npos) << i.out;
  EXPECT_NE(i.out.find("goal  Γ: r1.C, r2.C\n    safe  Σ: link, !r1.O, !r2.O"), std::string::npos) << i.out;
  const Result k = run_in(root, "check specs/paper.ltl");
  EXPECT_EQ(k.status, 0);
  EXPECT_EQ(k.out, "specs/paper.ltl: ok: 3-state automaton, a plan of 1 + 2 problems (cycle)\n");
  // A team planned part by part says so, and its DOT file has one graph per part.
  const Result p = run_in(root, "check specs/patrol8.ltl");
  EXPECT_EQ(p.status, 0);
  EXPECT_EQ(p.out.find("specs/patrol8.ltl: ok: 8 independent parts (24 automaton states)"), 0u) << p.out;
  const auto dot = std::filesystem::temp_directory_path() / ("ltl2cbf_parts_" + std::to_string(::getpid()) + ".dot");
  const Result d = run_in(root, "compile specs/patrol8.ltl -o '" + tmp.string() + "' --dot '" + dot.string() + "'");
  ASSERT_EQ(d.status, 0) << d.err;
  std::ifstream in(dot);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t graphs = 0;
  for (std::size_t at = text.find("digraph"); at != std::string::npos; at = text.find("digraph", at + 1)) ++graphs;
  EXPECT_EQ(graphs, 8u);
  EXPECT_NE(text.find("part 8 of 8"), std::string::npos);
  std::filesystem::remove(dot);
}

// Bad and tampered plan files: inspect and simulate refuse them with the same message.
TEST(MissionCli, BadPlanFilesGolden) {
  const std::string dir = std::string(LTL2CBF_TEST_DIAGNOSTICS) + "/plans";
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    const std::string name = entry.path().filename().string();
    const std::string golden = (entry.path().parent_path() / (entry.path().stem().string() + ".expected")).string();
    for (const char* command : {"inspect ", "simulate "}) {
      const Result r = run_in(dir, command + name);
      EXPECT_EQ(r.status, 1) << command << name;
      expect_golden(r.err, golden, command + name);
      EXPECT_EQ(r.out, "") << command << name;
    }
    ++cases;
  }
  EXPECT_GE(cases, 8);
}

TEST(MissionCli, InspectRejectsOtherFiles) {
  const std::string root = std::string(LTL2CBF_SPECS);
  const Result r = run_in(root, "inspect paper.ltl");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cannot read plan 'paper.ltl'"), std::string::npos) << r.err;
}

}  // namespace

namespace {

// Every mission in specs/ compiles to a checked plan, except the two that
// demonstrate errors, whose diagnostics are golden.
TEST(MissionCli, EverySpec) {
  const std::string specs = LTL2CBF_SPECS;
  const std::string expected_dir = std::string(LTL2CBF_TEST_DIAGNOSTICS) + "/specs/";
  int compiled = 0, failing = 0;
  for (const auto& entry : std::filesystem::directory_iterator(specs)) {
    if (entry.path().extension() != ".ltl") continue;
    const std::string name = entry.path().filename().string();
    const std::string golden = expected_dir + entry.path().stem().string() + ".expected";
    const Result r = run_in(specs, "check " + name);
    if (std::filesystem::exists(golden)) {
      ++failing;
      EXPECT_EQ(r.status, 1) << name;
      expect_golden(r.err, golden, name);
    } else {
      ++compiled;
      EXPECT_EQ(r.status, 0) << name << "\n" << r.err;
      EXPECT_NE(r.out.find(": ok: "), std::string::npos) << name;
    }
  }
  EXPECT_GE(compiled, 9);
  EXPECT_EQ(failing, 3);  // unsatisfiable, unrealizable, coupled_infeasible
}

}  // namespace

namespace {

TEST(MissionCli, EmitCppAndDot) {
  const std::string root = std::string(LTL2CBF_SPECS) + "/..";
  const auto dir = std::filesystem::temp_directory_path() / ("ltl2cbf_emit_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string dot = (dir / "paper.dot").string();
  const Result r = run_in(
      root, "compile specs/paper.ltl -o /dev/null --emit-cpp '" + (dir / "gen").string() + "' --dot '" + dot + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp((dir / "gen" / "plan_data.hpp").string()), slurp(root + "/generated/paper/plan_data.hpp"));
  EXPECT_EQ(slurp((dir / "gen" / "plan_config.hpp").string()), slurp(root + "/generated/paper/plan_config.hpp"));
  const std::string graph = slurp(dot);
  EXPECT_EQ(graph.rfind("digraph", 0), 0u);
  // The lasso's edges are drawn in red: at least the cycle's two.
  std::size_t red = 0;
  for (std::size_t at = 0; (at = graph.find("color=\"#d62728\"", at)) != std::string::npos; ++at) ++red;
  EXPECT_GE(red, 2u);
}

TEST(MissionCli, CompileErrorsExitWithOne) {
  const std::string root = std::string(LTL2CBF_SPECS);
  EXPECT_EQ(run_in(root, "compile").status, 1);
  EXPECT_EQ(run_in(root, "compile nonexistent.ltl").status, 1);
  EXPECT_EQ(run_in(root, "compile unsatisfiable.ltl -o /dev/null").status, 1);
  EXPECT_EQ(run_in(root, "compile paper.ltl --bogus").status, 1);
}

}  // namespace

namespace {

TEST(SimulateCli, PaperOneCycleWithCsv) {
  const std::string root = std::string(LTL2CBF_SPECS) + "/..";
  const auto csv = std::filesystem::temp_directory_path() / ("ltl2cbf_sim_" + std::to_string(::getpid()) + ".csv");
  const Result r = run_in(root, "simulate specs/paper.ltl --cycles 1 --csv '" + csv.string() + "'");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(": 1 of 1 cycles completed\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("with its last cycle repeated it satisfies the formula"), std::string::npos) << r.out;
  const std::string text = slurp(csv.string());
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "t,r1.x,r1.y,r2.x,r2.y,problem,plan,h_r1.A,h_r2.B,h_r1.C,h_r2.C,h_link,h_r1.O,h_r2.O,status,replan");
  EXPECT_GT(std::count(text.begin(), text.end(), '\n'), 1000);
}

TEST(SimulateCli, ThePaperPlanJsonRunsLikeTheMission) {
  const std::string root = std::string(LTL2CBF_SPECS) + "/..";
  const Result from_json = run_in(root, "simulate generated/paper/plan.json --cycles 2");
  const Result from_ltl = run_in(root, "simulate specs/paper.ltl --cycles 2");
  EXPECT_EQ(from_json.status, 0) << from_json.out << from_json.err;
  EXPECT_EQ(from_json.out, from_ltl.out);
}

TEST(SimulateCli, EveryShapeSurvivesTheJsonRoundTrip) {
  const std::string root = std::string(LTL2CBF_SPECS) + "/..";
  const auto json = std::filesystem::temp_directory_path() / ("ltl2cbf_shapes_" + std::to_string(::getpid()) + ".json");
  ASSERT_EQ(run_in(root, "compile specs/shapes.ltl -o '" + json.string() + "'").status, 0);
  const Result from_json = run_in(root, "simulate '" + json.string() + "' --cycles 1");
  const Result from_ltl = run_in(root, "simulate specs/shapes.ltl --cycles 1");
  EXPECT_EQ(from_json.status, 0) << from_json.out << from_json.err;
  EXPECT_EQ(from_json.out, from_ltl.out);
}

TEST(SimulateCli, StallIsAFailureWithAReason) {
  const Result r =
      run_in(std::string(LTL2CBF_SPECS) + "/..", "simulate tests/data/missions/patrol_without_routes.ltl --cycles 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("violation at"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("stalled: the composite progress"), std::string::npos) << r.out;
}

TEST(SimulateCli, BadOptions) {
  const std::string root = std::string(LTL2CBF_SPECS);
  EXPECT_EQ(run_in(root, "simulate").status, 1);
  EXPECT_EQ(run_in(root, "simulate paper.ltl --dt -1").status, 1);
  EXPECT_EQ(run_in(root, "simulate paper.ltl --cycles x").status, 1);
  EXPECT_EQ(run_in(root, "simulate unsatisfiable.ltl").status, 1);
  const Result json = run_in(root, "simulate paper.ltl.json");
  EXPECT_EQ(json.status, 1);
  EXPECT_NE(json.err.find("cannot read 'paper.ltl.json'"), std::string::npos) << json.err;
  const Result not_plan = run_in(std::string(LTL2CBF_SPECS) + "/..", "simulate tests/data/qp/README.md.json");
  EXPECT_EQ(not_plan.status, 1);
  const Result noise = run_in(root, "simulate paper.ltl --noise -0.5");
  EXPECT_EQ(noise.status, 1);
  EXPECT_NE(noise.err.find("position_noise must be in [0, 1] m, not -0.5"), std::string::npos) << noise.err;
  EXPECT_EQ(run_in(root, "simulate paper.ltl --noise-kind pink").status, 1);
  EXPECT_EQ(run_in(root, "simulate paper.ltl --drop 2").status, 1);
}

TEST(SweepCli, RatesWithIntervalsAndEveryRunWritten) {
  const std::string root = std::string(LTL2CBF_SPECS);
  const auto json = std::filesystem::temp_directory_path() / ("ltl2cbf_sweep_" + std::to_string(::getpid()) + ".json");
  const Result r = run_in(root,
                          "sweep paper_unicycles.ltl --runs 6 --jobs 2 --noise 0.01 --heading-noise 0.0175 "
                          "--delay 0.033 --disturbance 0.02 --robust --json '" +
                              json.string() + "'");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("6 runs: 6 kept every safety literal and body gap (100.00 %, Wilson 95 % [60.97 %, 100.00 %])"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("rows robust to 0.0141 m position error"), std::string::npos) << r.out;
  EXPECT_NE(slurp(json.string()).find("\"wilson_low\""), std::string::npos);
  const Result both = run_in(root, "sweep paper_unicycles.ltl --runs 2 --noise 0.01 --robust --param position_error=0");
  EXPECT_EQ(both.status, 1);
  EXPECT_NE(both.err.find("--robust declares position_error from the injected faults, and --param sets it too"),
            std::string::npos)
      << both.err;
  EXPECT_EQ(run_in(root, "sweep paper_unicycles.ltl --runs 0").status, 1);
  // A parameter grid: a sweep per point, every combination, in the JSON, the CSV and the report.
  const auto csv = std::filesystem::temp_directory_path() / ("ltl2cbf_grid_" + std::to_string(::getpid()) + ".csv");
  const Result grid = run_in(root,
                             "sweep paper_unicycles.ltl --runs 3 --noise 0.01 --start-noise 0.01 "
                             "--grid position_error=0,0.0142 --grid disturbance=0,0.005 --json '" +
                                 json.string() + "' --csv '" + csv.string() + "'");
  EXPECT_EQ(grid.status, 0) << grid.err;
  EXPECT_NE(grid.out.find("grid point disturbance=0.005, position_error=0.0142:\nfaults: uniform ±0.01 m position, "
                          "starts displaced up to ±0.01 m (seed 1); rows robust to 0.0142 m position error, 0.005 m/s "
                          "disturbance (declared)\n3 runs: 3 kept every safety literal and body gap"),
            std::string::npos)
      << grid.out;
  EXPECT_EQ(std::count(grid.out.begin(), grid.out.end(), ':') >= 4, true);
  const std::string grid_json = slurp(json.string());
  EXPECT_NE(grid_json.find("\"grid\""), std::string::npos);
  EXPECT_EQ(std::count(grid_json.begin(), grid_json.end(), '\n') > 20, true);
  const std::string grid_csv = slurp(csv.string());
  EXPECT_EQ(std::count(grid_csv.begin(), grid_csv.end(), '\n'), 1 + 4 * 3) << grid_csv;
  EXPECT_EQ(grid_csv.substr(0, 10), "grid,seed,");
  std::filesystem::remove(csv);
  const Result bad_grid = run_in(root, "sweep paper_unicycles.ltl --runs 2 --grid position_error");
  EXPECT_EQ(bad_grid.status, 1);
  EXPECT_NE(bad_grid.err.find("--grid expects NAME=V1,V2,..., not 'position_error'"), std::string::npos)
      << bad_grid.err;
  const Result bad_value = run_in(root, "sweep paper_unicycles.ltl --runs 2 --grid position_error=0,-1");
  EXPECT_EQ(bad_value.status, 1);
  EXPECT_NE(bad_value.err.find("position_error must be in [0, 10] m, not -1"), std::string::npos) << bad_value.err;
  EXPECT_EQ(run_in(root, "sweep paper_unicycles.ltl --noise -1").status, 1);
}

TEST(SimulateCli, FaultsAreInjectedAndReported) {
  const std::string root = std::string(LTL2CBF_SPECS);
  const std::string faults =
      "simulate paper_unicycles.ltl --cycles 1 --noise 0.01 --heading-noise 0.0175 "
      "--delay 0.033 --disturbance 0.02 --drop 0.05 --seed 3";
  const Result a = run_in(root, faults), b = run_in(root, faults);
  EXPECT_NE(a.out.find("faults injected: uniform ±0.01 m position, uniform ±0.0175 rad heading, 0.033 s delay, "
                       "disturbance up to 0.02 m/s, 0.05 of the control steps lost (seed 3); "),
            std::string::npos)
      << a.out;
  EXPECT_EQ(a.out, b.out);  // the same seed, the same run
}

}  // namespace

namespace {

// The viewer from a plan file and a run CSV; a run of another mission, a
// damaged run and an unwritable page are errors with exit status 1.
TEST(ViewCli, PlanFileWithRunAndBadRuns) {
  const std::string root = std::string(LTL2CBF_SPECS) + "/..";
  const auto dir = std::filesystem::temp_directory_path() / ("ltl2cbf_view_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string plan = (dir / "plan.json").string(), csv = (dir / "run.csv").string(),
                    page = (dir / "page.html").string();
  ASSERT_EQ(run_in(root, "compile specs/paper_unicycles.ltl -o '" + plan + "'").status, 0);
  ASSERT_EQ(run_in(root, "simulate '" + plan + "' --cycles 1 --csv '" + csv + "'").status, 0);
  const Result ok = run_in(root, "view '" + plan + "' --run '" + csv + "' -o '" + page + "'");
  ASSERT_EQ(ok.status, 0) << ok.err;
  std::ifstream in(page);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"switches\""), std::string::npos);
  // A run of another mission.
  const std::string other = (dir / "other.csv").string();
  ASSERT_EQ(run_in(root, "simulate specs/prefix.ltl --cycles 1 --csv '" + other + "'").status, 0);
  const Result wrong = run_in(root, "view '" + plan + "' --run '" + other + "' -o '" + page + "'");
  EXPECT_EQ(wrong.status, 1);
  EXPECT_NE(wrong.err.find(other + ":1:1: error: this is not a run of mission 'paper_unicycles'"), std::string::npos)
      << wrong.err;
  EXPECT_NE(wrong.err.find("^"), std::string::npos);
  // A damaged line.
  {
    std::ifstream good(csv);
    std::string header, first;
    std::getline(good, header);
    std::getline(good, first);
    std::ofstream bad(other);
    bad << header << "\n" << first.substr(0, first.find(',')) << ",oops\n";
  }
  const Result damaged = run_in(root, "view '" + plan + "' --run '" + other + "' -o '" + page + "'");
  EXPECT_EQ(damaged.status, 1);
  EXPECT_NE(damaged.err.find(":2:"), std::string::npos) << damaged.err;
  // An unwritable page.
  const Result unwritable = run_in(root, "view '" + plan + "' -o /nonexistent/dir/page.html");
  EXPECT_EQ(unwritable.status, 1);
  EXPECT_NE(unwritable.err.find("/nonexistent/dir/page.html"), std::string::npos) << unwritable.err;
  std::filesystem::remove_all(dir);
}

TEST(Cli, HelpAndVersionForEveryCommand) {
  const std::string root = std::string(LTL2CBF_SPECS);
  for (const char* command :
       {"translate", "check", "compile", "inspect", "simulate", "view", "run", "fleet", "monitor"}) {
    const Result r = run_in(root, std::string(command) + " --help");
    EXPECT_EQ(r.status, 0) << command << r.err;
    EXPECT_NE(r.out.find(std::string("Usage: ltl2cbf ") + command), std::string::npos) << command << r.out;
  }
  const Result v = run_in(root, "--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("ltl2cbf ", 0), 0u);
  EXPECT_EQ(run_in(root, "").status, 1);
}

TEST(Cli, BadValuesAreUsageErrors) {
  const std::string root = std::string(LTL2CBF_SPECS);
  for (const char* args :
       {"simulate paper.ltl --cycles -1", "simulate paper.ltl --cycles 2.5", "simulate paper.ltl --cycles 1e12",
        "simulate paper.ltl --dt 0", "simulate paper.ltl --dt 1e-9", "simulate paper.ltl --dt 0.01x",
        "simulate paper.ltl --time -5", "compile paper.ltl --bogus", "check", "check paper.ltl other.ltl",
        "translate -f a --dot --stats",
        // The DDS commands refuse bad values before any DDS entity exists.
        "run paper.ltl --domain 233", "run paper.ltl --domain -1", "run paper.ltl --stale-after nan",
        "run paper.ltl --stale-after 0", "run paper.ltl --pose-error inf", "run paper.ltl --pose-qos reliable",
        "run paper.ltl --sim-wait -1", "fleet paper.ltl --drop 1.5", "fleet paper.ltl --delay nan",
        "fleet paper.ltl --outage r1", "fleet paper.ltl --outage r1:x --loopback --domain 230",
        "fleet paper.ltl --outage r1:5:2 --loopback --domain 230", "fleet paper.ltl --publish-clock",
        "fleet paper.ltl --agents nobody --loopback --domain 230", "monitor paper.ltl --cycles 2.5",
        "run paper.ltl --pose-topic /a//b --loopback --domain 230"}) {
    const Result r = run_in(root, args);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_EQ(r.err.rfind("ltl2cbf: error: ", 0), 0u) << args << ": " << r.err;
    EXPECT_EQ(r.out, "") << args;
  }
  EXPECT_EQ(run_in(root, "simulate paper.ltl --cycles 1e3")
                .err.rfind("ltl2cbf: error: --cycles: expected a whole number, not '1e3'", 0),
            0u);
  EXPECT_EQ(run_in(root, "simulate paper.ltl --cycles 0x10").status, 1);
  EXPECT_EQ(run_in(root, "simulate paper.ltl --dt 0.01x")
                .err.rfind("ltl2cbf: error: --dt: expected a number, not '0.01x'", 0),
            0u);
  // NaN and infinities are numbers to strtod, and fail every comparison with a range's bounds.
  for (const char* option : {"--dt", "--time"})
    for (const char* value : {"nan", "-nan", "inf", "-inf", "NAN", "infinity"}) {
      const Result r = run_in(root, std::string("simulate paper.ltl ") + option + " " + value);
      EXPECT_EQ(r.status, 1) << option << " " << value;
      EXPECT_EQ(
          r.err.rfind(std::string("ltl2cbf: error: ") + option + ": expected a finite number, not '" + value + "'", 0),
          0u)
          << r.err;
      EXPECT_EQ(r.out, "") << option << " " << value;
    }
}

TEST(Cli, OutputThatCannotBeWrittenIsAnError) {
  const std::string root = std::string(LTL2CBF_SPECS);
  for (const char* args :
       {"translate -f 'G F a' > /dev/full", "compile paper.ltl > /dev/full", "compile paper.ltl -o /dev/full",
        "check paper.ltl > /dev/full", "compile paper.ltl -o /nonexistent/dir/plan.json"}) {
    const int status = std::system(("cd '" + root + "' && '" + LTL2CBF_BINARY + "' " + args + " 2>/dev/null").c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << args;
  }
}

}  // namespace

namespace {

// Hostile and odd inputs: each gives exactly its located error, exit status 1,
// and never a crash or a hang (tests/diagnostics/hostile/<case>.ltl + .expected).
TEST(MissionCli, HostileMissionsGolden) {
  const std::string dir = std::string(LTL2CBF_TEST_DIAGNOSTICS) + "/hostile";
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".ltl") continue;
    const std::string name = entry.path().filename().string();
    const Result r = run_in(dir, "check " + name);
    EXPECT_EQ(r.status, 1) << name;
    expect_golden(r.err, (entry.path().parent_path() / (entry.path().stem().string() + ".expected")).string(), name);
    ++cases;
  }
  EXPECT_GE(cases, 30);
}

// Valid missions at the edges of the language are accepted.
TEST(MissionCli, OddButValidMissionsCompile) {
  const std::string dir = std::string(LTL2CBF_TEST_DATA) + "/valid_missions";
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const Result r = run_in(dir, "check " + name);
    EXPECT_EQ(r.status, 0) << name << "\n" << r.err;
    EXPECT_EQ(r.out.rfind(name + ": ok: ", 0), 0u) << name << ": " << r.out;
    ++cases;
  }
  EXPECT_GE(cases, 4);
}

TEST(MissionCli, DevicesDirectoriesAndFifosAreRefused) {
  const std::string root = std::string(LTL2CBF_SPECS);
  for (const char* args :
       {"check /dev/zero", "check /dev/urandom", "check .", "compile /dev/null/x", "inspect /dev/zero", "simulate ."}) {
    const Result r = run_in(root, args);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_NE(r.err.find("error: "), std::string::npos) << args;
  }
}

}  // namespace

// Every mission of specs/ on the Robotarium (GRITSbots, 0.033 s, their
// wheel limits and bodies): it completes its cycles with no violation — every
// safety literal kept at every sample and between samples, no body in a
// region to avoid or in another body, no wheel beyond its limit, no frozen
// step — or stops with a stall report naming the robot, its position, the
// problem and the rows that block it. The reports are goldens
// (tests/robotarium/<spec>.expected: stdout then stderr).
TEST(SimulateCli, EverySpecOnTheRobotariumGolden) {
  const std::string specs = LTL2CBF_SPECS;
  const std::string goldens = std::string(LTL2CBF_TEST_ROBOTARIUM);
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(specs)) {
    if (entry.path().extension() != ".ltl") continue;
    ++cases;
    const std::string name = entry.path().stem().string();
    const Result r = run_in(specs, "simulate --robotarium " + name + ".ltl");
    // Printed figures may move in their last digits between compilers and
    // machines: the text is compared exactly, its numbers to 1e-3 relative
    // (1e-6 absolute), as docs/runtime.md states.
    expect_golden_numbers(r.out + r.err, goldens + "/" + name + ".expected", name, 1e-3, 1e-6);
    if (r.status == 0) {
      EXPECT_NE(r.out.find(" 0 frozen"), std::string::npos) << name;
      EXPECT_NE(r.out.find("actuators: 0 of"), std::string::npos) << name;
      EXPECT_NE(
          r.out.find(": 0 substeps with a body in a region it must avoid or outside the workspace, 0 with bodies"),
          std::string::npos)
          << name;
      EXPECT_EQ(r.out.find("violation"), std::string::npos) << name;
    } else if (r.out.find("cycles completed") != std::string::npos) {
      // Not completed: only a stall, with its report.
      const auto v = r.out.find("violation at ");
      ASSERT_NE(v, std::string::npos) << name;
      EXPECT_NE(r.out.find("stalled: the composite progress", v), std::string::npos) << name << r.out;
      EXPECT_EQ(r.out.find("violation at ", v + 1), std::string::npos) << name << ": more than the stall";
      EXPECT_NE(r.out.find("blocked by:", v), std::string::npos) << name;
      EXPECT_NE(r.out.find(" at (", v), std::string::npos) << name;
    }
  }
  EXPECT_GE(cases, 11);
}

namespace {

// Robots pushed against what they must keep — the workspace's sides and
// corner, a half-plane they must stay in, a wall with the smallest avoidance
// margin — keep it at every checked substep: the runtime keeps a margin that
// neither rounding nor the QP's tolerance can cross, and the monitor checks
// the exact sets (tests/data/boundary_missions).
TEST(SimulateCli, BoundariesHoldExactlyWhereRobotsPushAgainstThem) {
  const std::string dir = std::string(LTL2CBF_TEST_DATA) + "/boundary_missions";
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    for (const char* dt : {"0.01", "0.033", "0.1"}) {
      const Result r = run_in(dir, "simulate " + name + " --dt " + dt);
      EXPECT_EQ(r.status, 0) << name << " --dt " << dt << "\n" << r.out << r.err;
      EXPECT_EQ(r.out.find("violation"), std::string::npos) << name << " --dt " << dt << "\n" << r.out;
      EXPECT_NE(r.out.find("3 of 3 cycles completed"), std::string::npos) << name << " --dt " << dt;
      EXPECT_NE(r.out.find(" 0 substeps with a body in a region it must avoid or outside the workspace, 0 with"),
                std::string::npos)
          << name << " --dt " << dt;
    }
    ++cases;
  }
  EXPECT_GE(cases, 3);
}

// An opening narrower than the body: the compiler says no route exists for
// the body and names the opening (its two regions, the width available and
// the width needed); the stall report does not suggest a setting in force.
TEST(MissionCli, AClosedPassageIsNamed) {
  const std::string dir = std::string(LTL2CBF_TEST_DATA);
  const Result c = run_in(dir, "check narrow_opening.ltl");
  EXPECT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.err.find("warning: no route exists for r1's body to r1.Goal in problem R1 from (-1.2, 0): the opening "
                       "between region WallLow and region WallHigh near (0.1, 0.6) is 0.3 m wide, and the body needs "
                       "0.4 m"),
            std::string::npos)
      << c.err;
  EXPECT_NE(c.err.find("note: region WallLow is declared here"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("note: region WallHigh is declared here"), std::string::npos) << c.err;
  const Result s = run_in(dir, "simulate narrow_opening.ltl --cycles 1");
  EXPECT_EQ(s.status, 1);
  EXPECT_NE(s.out.find("stalled"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("the compiler found none for its body"), std::string::npos) << s.out;
  EXPECT_EQ(s.out.find("param routes = 1"), std::string::npos) << s.out;  // routes are on already
}

}  // namespace

namespace {

// simulate --events: a bad events file is a located error with exit status 1,
// and the run does not start; a good one replans and says so.
TEST(MissionCli, SimulateEvents) {
  const std::string dir = ::testing::TempDir() + "/cli_events";
  std::filesystem::create_directories(dir);
  const std::string mission = std::string(LTL2CBF_TEST_REPLAN) + "/two_doors.ltl";
  { std::ofstream(dir + "/bad.events") << "1 block DoorLow\n2 shut DoorHigh\n"; }
  const Result bad = run_in(dir, "simulate " + mission + " --events bad.events");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("bad.events:2:3: error: unknown event 'shut': expected block, open, lose or obstacle"),
            std::string::npos)
      << bad.err;
  EXPECT_EQ(bad.out.find("simulated"), std::string::npos);
  const Result good = run_in(
      dir, "simulate " + mission + " --cycles 1 --events " + std::string(LTL2CBF_TEST_REPLAN) + "/two_doors.events");
  EXPECT_EQ(good.status, 0) << good.out << good.err;
  EXPECT_NE(good.out.find("replanned at 3.00 s (3 block DoorLow)"), std::string::npos) << good.out;
}

}  // namespace
