#include "ltl2cbf/plan/plan_file.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "ltl2cbf/plan/time_bounds.hpp"
#include "mission_fixtures.hpp"

namespace ltl2cbf::plan {
namespace {

std::string compile_to_json(const std::string& spec) {
  auto c = testing::compile_spec(spec);
  return c.plan ? write_plan_json(*c.m.mission, *c.plan) : "";
}

std::optional<PlanFile> read(const std::string& text, std::string& errors) {
  SourceBuffer source("plan.json", text);
  ltl::FormulaFactory f;
  Diagnostics d;
  auto out = read_plan_json(source, f, d);
  errors = format_diagnostics(d);
  return out;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(PlanFile, DeterministicAndVersioned) {
  const std::string a = compile_to_json("paper.ltl");
  const std::string b = compile_to_json("paper.ltl");
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("\"schema\": \"ltl2cbf-plan\",\n  \"version\": 4,"), std::string::npos);
  EXPECT_NE(a.find("\"formula\": \"G(F((r1.A & r2.B) & F(r1.C & r2.C))) & G(link & !r1.O & !r2.O)\""),
            std::string::npos);
  EXPECT_NE(a.find("\"lasso\": {"), std::string::npos);
  EXPECT_NE(a.find("\"gradient\": {\n          \"r1.x\": "), std::string::npos) << a;
  EXPECT_NE(a.find("\"expression\": ["), std::string::npos);
}

// Every spec: written, read back and written again gives the same bytes, and
// every number reads back bit for bit.
TEST(PlanFile, EverySpecRoundTripsExactly) {
  int specs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(LTL2CBF_SPECS)) {
    const std::string name = entry.path().filename().string();
    if (name == "unrealizable.ltl" || name == "unsatisfiable.ltl" || name == "coupled_infeasible.ltl") continue;
    auto c = testing::compile_spec(name);
    ASSERT_TRUE(c.plan) << name;
    const std::string text = write_plan_json(*c.m.mission, *c.plan);
    std::string errors;
    auto back = read(text, errors);
    ASSERT_TRUE(back) << name << "\n" << errors;
    EXPECT_EQ(write_plan_json(back->mission, back->plan), text) << name;
    const auto& m = *c.m.mission;
    ASSERT_EQ(back->mission.regions.size(), m.regions.size());
    for (std::size_t r = 0; r < m.regions.size(); ++r)
      for (int k = 0; k < 4; ++k) EXPECT_TRUE(same_bits(back->mission.regions[r].P[k], m.regions[r].P[k])) << name;
    for (std::size_t a = 0; a < m.agents.size(); ++a) {
      EXPECT_TRUE(same_bits(back->mission.agents[a].start.x, m.agents[a].start.x));
      EXPECT_EQ(back->mission.agents[a].max_speed.has_value(), m.agents[a].max_speed.has_value());
    }
    std::vector<double> x(2 * m.agents.size(), 0.3);
    for (std::size_t i = 0; i < m.constraints.size(); ++i)
      EXPECT_TRUE(same_bits(back->mission.constraints[i].h.evaluate(x), m.constraints[i].h.evaluate(x))) << name;
    EXPECT_EQ(back->plan.prefix_problems.size(), c.plan->prefix_problems.size());
    for (std::size_t j = 0; j < c.plan->num_problems(); ++j) {
      EXPECT_EQ(back->plan.problem(j).goal, c.plan->problem(j).goal) << name;
      EXPECT_EQ(back->plan.problem(j).safe, c.plan->problem(j).safe) << name;
    }
    ++specs;
  }
  EXPECT_GE(specs, 9);
}

TEST(PlanFile, CompositeBoundIsTheoremOne) {
  auto c = testing::compile_spec("paper.ltl");
  ASSERT_TRUE(c.plan);
  // Goals r1.C, r2.C: M = 1 each; the worst start is the workspace corner
  // farthest from C, (1.6, -1): h_C = 1 − 2.6²/0.16 − 1.4²/0.04 = −90.25.
  const TimeBounds b = worst_case_bounds(*c.m.mission, c.plan->cycle_problems[0]);
  EXPECT_NEAR(b.composite, (2 * 1.0 - 2 * (1 - 2.6 * 2.6 / 0.16 - 1.4 * 1.4 / 0.04)) / 1.0, 1e-9);
}

// Bad files: each edit of the paper's plan, and what the reader says.
TEST(PlanFile, BadFilesNameThePathAndWhatWasExpected) {
  const std::string good = compile_to_json("paper.ltl");
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto k = s.find(from);
    EXPECT_NE(k, std::string::npos) << from;
    return k == std::string::npos ? s : s.replace(k, from.size(), to);
  };
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {good.substr(0, good.size() / 2), "plan.json:"},
      {good.substr(0, good.size() / 2), "error: cannot read plan 'plan.json': invalid JSON"},
      {"[1, 2]", "plan.json: error: at /: expected a plan object, found an array"},
      {edit("\"version\": 4", "\"version\": 1"),
       "at /version: schema version 1 is not supported (this ltl2cbf reads version 4)"},
      {edit("\"schema\": \"ltl2cbf-plan\"", "\"schema\": \"other\""), "at /schema: expected \"ltl2cbf-plan\""},
      {edit("\"gamma\": 1.0,\n      \"rho\"", "\"gamma\": \"fast\",\n      \"rho\""),
       "at /mission/parameters/gamma: expected a number, found a string"},
      {edit("\"gamma\": 1.0,\n      \"rho\"", "\"gamma\": -1.0,\n      \"rho\""),
       "at /mission/parameters/gamma: expected a positive number, found -1.0"},
      {edit("\"start\": [\n          -1.3,\n          -0.5\n        ]", "\"start\": [\n          -1.3\n        ]"),
       "at /mission/agents/0/start: expected 2 elements, found 1"},
      {edit("\"start\": [\n          -1.3,\n          -0.5\n        ]", "\"start\": null"),
       "at /mission/agents/0/start: expected an array, found null"},
      {edit("\"dynamics\": \"single_integrator\"", "\"dynamics\": \"hovercraft\""),
       "at /mission/agents/0/dynamics: expected \"single_integrator\" or \"unicycle\", found \"hovercraft\""},
      {edit("\"shape\": \"ellipse\"", "\"shape\": \"blob\""), "at /mission/regions/0/shape: expected one of circle"},
      {edit("\"formula\":", "\"formulas\":"), "at /: missing field 'formula'"},
      {edit("\"propositions\": [\n    \"r1.A\"", "\"propositions\": [\n    \"r9.A\""),
       "at /propositions: expected the formula's propositions in order of first occurrence"},
      {edit("\"sense\": \"false\"", "\"sense\": \"maybe\""), "expected \"true\" or \"false\", found \"maybe\""},
      {edit("\"proposition\": \"r1.O\"", "\"proposition\": \"r1.Q\""), "unknown proposition 'r1.Q'"},
  };
  for (const Case& c : cases) {
    std::string errors;
    EXPECT_FALSE(read(c.text, errors)) << c.expected;
    EXPECT_NE(errors.find(c.expected), std::string::npos) << "expected: " << c.expected << "\ngot: " << errors;
  }
  // Mismatched sizes: a cycle problem removed.
  std::string errors;
  std::string text = good;
  const auto cycle = text.find("\"cycle\": [", text.find("\"problems\""));
  const auto second = text.find("\n      {", text.find("\n      {", cycle) + 1);
  const auto end = text.find("\n    ]\n  }\n}", second);
  text.erase(second - 1, end - second + 1);  // drop ",\n      {...}"
  EXPECT_FALSE(read(text, errors));
  EXPECT_NE(errors.find("at /problems/cycle: expected 2 problem(s), one per letter of /lasso/cycle, found 1"),
            std::string::npos)
      << errors;
}

// Routes are read back as written and checked like the rest.
TEST(PlanFile, RoutesRoundTripAndBadRoutesAreRefused) {
  const std::string good = compile_to_json("wall_opening.ltl");
  std::string errors;
  const auto back = read(good, errors);
  ASSERT_TRUE(back) << errors;
  auto c = testing::compile_spec("wall_opening.ltl");
  ASSERT_TRUE(c.plan);
  for (std::size_t j = 0; j < c.plan->num_problems(); ++j) {
    EXPECT_EQ(back->plan.problem(j).routes, c.plan->problem(j).routes) << "R" << j + 1;
    EXPECT_EQ(back->plan.problem(j).implied, c.plan->problem(j).implied);
    EXPECT_EQ(back->plan.problem(j).shortest_time, c.plan->problem(j).shortest_time);
  }
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto k = s.find(from);
    EXPECT_NE(k, std::string::npos) << from;
    return k == std::string::npos ? s : s.replace(k, from.size(), to);
  };
  const std::pair<std::string, std::string> cases[] = {
      {edit("\"agent\": \"r1\",\n            \"required\"", "\"agent\": \"r9\",\n            \"required\""),
       "/routes/0/agent: unknown agent 'r9'"},
      {edit("\"required\": true", "\"required\": 1"), "/routes/0/required: expected a boolean, found a number"},
      {edit("\"waypoints\": [\n              [\n                -0.14999999999999997",
            "\"waypoints\": [\n              [\n                -9"),
       "/routes/0/waypoints/0: a waypoint outside the workspace"},
      {edit("\"waypoints\": [\n              [", "\"waypoints\": [], \"x\": [\n              ["),
       "/routes/0/waypoints: expected 1 to 65535 elements, found 0"},
      {edit("\"implied\": false", "\"implied\": \"no\""), "/implied: expected a boolean, found a string"},
      {edit("\"shortest_time\": ", "\"shortest_time\": -"),
       "/shortest_time: expected a non-negative number of seconds"},
  };
  for (const auto& [text, expected] : cases) {
    std::string e;
    EXPECT_FALSE(read(text, e)) << expected;
    EXPECT_NE(e.find(expected), std::string::npos) << "expected: " << expected << "\ngot: " << e;
  }
}

TEST(PlanFile, DeepNestingIsRefusedCheaply) {
  std::string deep(100000, '[');
  deep += std::string(100000, ']');
  std::string errors;
  EXPECT_FALSE(read(deep, errors));
  EXPECT_NE(errors.find("nests 100000 levels deep"), std::string::npos) << errors;
}

}  // namespace
}  // namespace ltl2cbf::plan
