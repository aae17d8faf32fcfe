// The driver API alone, as another program (or the Python module) uses it.
#include "ltl2cbf/driver.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ltl2cbf/plan/plan_file.hpp"
#include "team_missions.hpp"

namespace ltl2cbf::driver {
namespace {

const std::string kSpecs = LTL2CBF_SPECS;

// A compile in parts reports its stages in order, each unit once, each
// stage ended (done == total), for a display to draw.
TEST(Driver, ReportsProgressStageByStage) {
  CompileOptions options;
  std::vector<std::string> stages;
  std::size_t last = 0, calls = 0;
  options.progress = [&](const char* stage, std::size_t done, std::size_t total) {
    ++calls;
    EXPECT_LE(done, total) << stage;
    if (stages.empty() || stages.back() != stage) {
      EXPECT_TRUE(stages.empty() || last == total) << "a stage before " << stage << " did not end";
      EXPECT_EQ(done, 0u) << stage;
      stages.push_back(stage);
    } else {
      EXPECT_EQ(done, last + 1) << stage;
    }
    last = done;
  };
  const Compilation c = compile_mission_text("coverage30.ltl", testing::coverage_block(30), options);
  ASSERT_TRUE(c.ok()) << format_diagnostics(c.diagnostics);
  EXPECT_EQ(stages, (std::vector<std::string>{"translating", "planning", "proving"}));
  EXPECT_EQ(calls, 3u * 31u);  // 0 … 30 in each
}

TEST(Driver, CompilesThePaperFromAFile) {
  const Compilation c = compile_mission_file(kSpecs + "/paper.ltl");
  ASSERT_TRUE(c.ok()) << format_diagnostics(c.diagnostics);
  EXPECT_TRUE(c.diagnostics.empty());
  EXPECT_EQ(c.input, Compilation::Input::Mission);
  EXPECT_EQ(c.mission->name, "paper");
  ASSERT_EQ(c.automata.size(), 1u);
  EXPECT_EQ(c.automata[0].num_states(), 3u);
  EXPECT_EQ(c.plan->automaton_states, 3u);
  EXPECT_EQ(c.plan->prefix_problems.size(), 1u);
  EXPECT_EQ(c.plan->cycle_problems.size(), 2u);
  ASSERT_EQ(c.searches.size(), 1u);
  EXPECT_FALSE(c.searches[0].lasso_edges.empty());
  EXPECT_EQ(c.proposition_names(), (std::vector<std::string>{"r1.A", "r2.B", "r1.C", "r2.C", "link", "r1.O", "r2.O"}));
}

TEST(Driver, ErrorsAreDiagnosticsWithTheSource) {
  const Compilation c = compile_mission_text("bad.ltl",
                                             "workspace [0, 1] x [0, 1]\nagent r single_integrator at (0.5, 0.5)\n"
                                             "spec: G F r.Nowhere\n");
  EXPECT_FALSE(c.ok());
  const std::string text = format_diagnostics(c.diagnostics);
  EXPECT_EQ(text.rfind("bad.ltl:3:11: error: unknown atomic proposition 'r.Nowhere'", 0), 0u) << text;
}

TEST(Driver, ReadsOnlyRegularFiles) {
  Diagnostics d;
  EXPECT_FALSE(read_input_file(kSpecs, d));
  EXPECT_NE(format_diagnostics(d).find("is a directory, not a file"), std::string::npos);
  Diagnostics d2;
  EXPECT_FALSE(read_input_file("/dev/zero", d2));
  EXPECT_NE(format_diagnostics(d2).find("is not a regular file"), std::string::npos);
  Diagnostics d3;
  EXPECT_FALSE(read_input_file("/nonexistent/x.ltl", d3));
  EXPECT_NE(format_diagnostics(d3).find("cannot read '/nonexistent/x.ltl'"), std::string::npos);
  const Compilation c = compile_mission_file(kSpecs);
  EXPECT_FALSE(c.ok());
  EXPECT_TRUE(c.diagnostics.has_errors());
}

TEST(Driver, APlanFileLoadsProvenAndMatchesTheCompilation) {
  const Compilation c = compile_mission_file(kSpecs + "/paper.ltl");
  ASSERT_TRUE(c.ok());
  const std::string json = plan::write_plan_json(*c.mission, *c.plan);
  const Compilation l = load_plan_text("paper.json", json);
  ASSERT_TRUE(l.ok()) << format_diagnostics(l.diagnostics);
  EXPECT_EQ(l.input, Compilation::Input::PlanFile);
  ASSERT_EQ(l.automata.size(), 1u);
  EXPECT_EQ(l.automata[0].num_states(), c.automata[0].num_states());
  EXPECT_EQ(plan::write_plan_json(*l.mission, *l.plan), json);
  EXPECT_TRUE(l.searches.empty());
}

TEST(Driver, OpenFileTellsPlansFromMissionsByContent) {
  const Compilation c = compile_mission_file(kSpecs + "/paper.ltl");
  ASSERT_TRUE(c.ok());
  const auto path = std::filesystem::temp_directory_path() / "ltl2cbf_driver_plan.ltl";  // a plan, whatever its name
  std::ofstream(path) << plan::write_plan_json(*c.mission, *c.plan);
  const Compilation o = open_file(path.string());
  EXPECT_TRUE(o.ok()) << format_diagnostics(o.diagnostics);
  EXPECT_EQ(o.input, Compilation::Input::PlanFile);
  EXPECT_EQ(open_file(kSpecs + "/paper.ltl").input, Compilation::Input::Mission);
}

// A plan is proven again when it is read: edits that let a trace violate the
// formula are refused with the reason.
TEST(Driver, TamperedPlansAreRefused) {
  const Compilation c = compile_mission_file(kSpecs + "/paper.ltl");
  ASSERT_TRUE(c.ok());
  const auto& m = *c.mission;
  auto refused = [&](const plan::Plan& p) {
    const Compilation l = load_plan_text("edited.json", plan::write_plan_json(m, p));
    EXPECT_FALSE(l.ok());
    return format_diagnostics(l.diagnostics);
  };
  // Drop the obstacle literals from every safety set.
  plan::Plan no_obstacle = *c.plan;
  for (auto* list : {&no_obstacle.prefix_problems, &no_obstacle.cycle_problems})
    for (auto& p : *list) p.safe.neg.clear();
  EXPECT_NE(refused(no_obstacle).find("edited.json: error: the plan does not prove its formula"), std::string::npos);
  // Flip a sense: link must become false.
  plan::Plan flipped = *c.plan;
  std::swap(flipped.cycle_problems[0].safe.pos, flipped.cycle_problems[0].safe.neg);
  EXPECT_NE(refused(flipped).find("does not prove its formula"), std::string::npos);
  // A lasso whose goal is inside the obstacle.
  plan::Plan into = *c.plan;
  into.cycle_problems[0].goal = plan::Letter{{0, 1, 5}, {}};  // r1.A, r2.B, r1.O
  into.cycle_problems[0].to = into.cycle_problems[0].goal;
  EXPECT_NE(refused(into).find("does not prove its formula"), std::string::npos);
}

TEST(Driver, TranslatesAFormula) {
  SourceBuffer src("<formula>", "G F a & F G !b");
  Diagnostics d;
  const Translation t = translate_formula(src, {0, src.text().size()}, d);
  ASSERT_TRUE(t.automaton) << format_diagnostics(d);
  EXPECT_EQ(t.propositions, (std::vector<std::string>{"a", "b"}));
  SourceBuffer bad("<formula>", "G(a -> X b)");
  Diagnostics e;
  EXPECT_FALSE(translate_formula(bad, {0, bad.text().size()}, e).automaton);
  EXPECT_EQ(format_diagnostics(e).rfind("<formula>:1:8: error: the next operator 'X' is not supported", 0), 0u);
}

}  // namespace
}  // namespace ltl2cbf::driver
