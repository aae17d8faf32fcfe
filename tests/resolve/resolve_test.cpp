#include "ltl2cbf/resolve/resolve.hpp"

#include <gtest/gtest.h>

#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/driver.hpp"

#include <cmath>

#include "ltl2cbf/plan/plan.hpp"
#include "mission_fixtures.hpp"

namespace ltl2cbf::mission {
namespace {

TEST(Resolve, PaperMission) {
  auto m = testing::load_spec("paper.ltl");
  ASSERT_TRUE(m.mission) << m.errors;
  const Mission& paper = *m.mission;
  EXPECT_EQ(paper.name, "paper");
  ASSERT_EQ(paper.agents.size(), 2u);
  EXPECT_DOUBLE_EQ(paper.agents[0].start.x, -1.3);
  ASSERT_EQ(paper.regions.size(), 4u);
  // Ellipse A: semi-axes 0.3 × 0.15 give P = diag(1/0.09, 1/0.0225).
  EXPECT_NEAR(paper.regions[0].P[0], 1 / 0.09, 1e-12);
  EXPECT_NEAR(paper.regions[0].P[3], 1 / 0.0225, 1e-12);
  EXPECT_NEAR(barrier::value(paper.regions[0], {0.9, 0.7}), 1.0, 1e-12);
  EXPECT_NEAR(barrier::value(paper.regions[0], {1.2, 0.7}), 0.0, 1e-12);
  ASSERT_EQ(paper.propositions.size(), 7u);
  EXPECT_EQ(paper.propositions[0].name, "r1.A");
  EXPECT_EQ(paper.propositions[4].name, "link");
  EXPECT_EQ(paper.propositions[4].constraint, 0);
  // Connectivity at the start: (−1.0 + 0.8)² + 0.2 − (0.3² + 0.1²) = 0.14.
  const auto x0 = barrier::start_state(paper);
  EXPECT_NEAR(barrier::proposition_value(paper, 4, x0), 0.14, 1e-12);
  EXPECT_TRUE(barrier::proposition_holds(paper, 4, x0));
  EXPECT_FALSE(barrier::proposition_holds(paper, 0, x0));
  EXPECT_DOUBLE_EQ(paper.params.gamma, 1.0);
  EXPECT_DOUBLE_EQ(paper.params.rho, 0.5);
}

TEST(Resolve, ShapesAndTheirValues) {
  auto m = testing::load_mission_text("t.ltl",
                                      "workspace [-2, 2] x [-2, 2]\n"
                                      "agent a unicycle at (0, 0) heading 1.57 speed 0.2 projection 0.05\n"
                                      "region C circle center (1, 1) radius 0.5\n"
                                      "region E ellipse center (0, 0) axes (1, 0.5) rotation 1.5707963267948966\n"
                                      "region B box x [0, 1] y [-1, 0]\n"
                                      "region T polygon vertices (0, 0) (0, 1) (1, 0)\n"
                                      "region H halfplane normal (2, 0) offset 1\n"
                                      "param gamma = 2 * 1.5\n"
                                      "spec: F a.C & G !a.B & F(a.T | a.H | a.E)\n");
  ASSERT_TRUE(m.mission) << m.errors;
  const Mission& mm = *m.mission;
  EXPECT_EQ(mm.agents[0].dynamics, Dynamics::Unicycle);
  EXPECT_DOUBLE_EQ(*mm.agents[0].max_speed, 0.2);
  EXPECT_DOUBLE_EQ(mm.params.gamma, 3.0);
  EXPECT_NEAR(barrier::value(mm.regions[0], {1.5, 1}), 0, 1e-12);
  // Rotated by 90°: the long axis is vertical.
  EXPECT_NEAR(barrier::value(mm.regions[1], {0, 1}), 0, 1e-9);
  EXPECT_NEAR(barrier::value(mm.regions[1], {0.5, 0}), 0, 1e-9);
  EXPECT_NEAR(barrier::value(mm.regions[2], {0.5, -0.5}), 0.5, 1e-12);
  EXPECT_LT(barrier::value(mm.regions[2], {1.5, -0.5}), 0);
  // Clockwise input is reordered; the triangle's inside is positive.
  EXPECT_GT(barrier::value(mm.regions[3], {0.2, 0.2}), 0);
  EXPECT_LT(barrier::value(mm.regions[3], {1, 1}), 0);
  EXPECT_NEAR(barrier::value(mm.regions[4], {0.5, 3}), 0, 1e-12);  // x ≤ 0.5 after normalizing
}

TEST(Resolve, NonConvexPolygonIsAnError) {
  auto m = testing::load_mission_text("t.ltl",
                                      "workspace [-2, 2] x [-2, 2]\nagent a single_integrator at (0, 0)\n"
                                      "region P polygon vertices (0, 0) (1, 0) (0.2, 0.2) (0, 1)\nspec: F a.P\n");
  EXPECT_FALSE(m.mission);
  EXPECT_NE(m.errors.find("polygon 'P' is not convex"), std::string::npos) << m.errors;
}

TEST(Resolve, ParameterChecks) {
  auto m = testing::load_mission_text(
      "t.ltl",
      "workspace [-2, 2] x [-2, 2]\nagent a single_integrator at (0, 0)\n"
      "param rho = 1\nparam gamma = -1\nregion C circle center (0,0) radius 1\nspec: F a.C\n");
  EXPECT_FALSE(m.mission);
  EXPECT_NE(m.errors.find("rho must be in [0, 1), not 1"), std::string::npos) << m.errors;
  EXPECT_NE(m.errors.find("gamma must be positive, not -1"), std::string::npos) << m.errors;
}

}  // namespace
}  // namespace ltl2cbf::mission

#include <random>

namespace ltl2cbf::mission {
namespace {

// Robustness: random mission-token soup and random bytes never crash the
// parser or the resolver; every failure is a diagnostic inside the input.
TEST(ResolveFuzz, RandomMissionsParseOrFailCleanly) {
  static const char* tokens[] = {"workspace",
                                 "[-1, 1] x [-1, 1]",
                                 "agent",
                                 "r1",
                                 "r2",
                                 "single_integrator",
                                 "unicycle",
                                 "at",
                                 "(0, 0)",
                                 "(0.5, -0.5)",
                                 "region",
                                 "A",
                                 "B",
                                 "circle",
                                 "ellipse",
                                 "box",
                                 "polygon",
                                 "halfplane",
                                 "center",
                                 "radius",
                                 "0.2",
                                 "axes",
                                 "(0.3, 0.1)",
                                 "matrix",
                                 "[[1, 0], [0, 2]]",
                                 "x",
                                 "y",
                                 "[0, 1]",
                                 "vertices",
                                 "(1, 1)",
                                 "normal",
                                 "offset",
                                 "constraint",
                                 "c",
                                 ":",
                                 "r1.x",
                                 "+",
                                 "-",
                                 "*",
                                 "/",
                                 "^",
                                 "sqrt(",
                                 ")",
                                 ">=",
                                 "0",
                                 "param",
                                 "gamma",
                                 "=",
                                 "spec",
                                 "spec:",
                                 "G F r1.A",
                                 "& !r2.B",
                                 "\n",
                                 "\n  ",
                                 "#",
                                 "\xff",
                                 "(",
                                 "1e308",
                                 "-1e308",
                                 "nan",
                                 "heading",
                                 "speed",
                                 "2"};
  std::mt19937_64 rng(99);
  for (int i = 0; i < 4000; ++i) {
    std::string text;
    const int n = static_cast<int>(rng() % 40);
    for (int k = 0; k < n; ++k) {
      if (rng() % 20 == 0)
        text += static_cast<char>(rng() % 256);
      else
        text += tokens[rng() % (sizeof tokens / sizeof *tokens)];
      text += ' ';
    }
    ltl::FormulaFactory f;
    SourceBuffer src("fuzz.ltl", text);
    Diagnostics d;
    auto m = parse_mission(f, src, d);
    if (m) {
      EXPECT_FALSE(d.has_errors());
    } else {
      ASSERT_TRUE(d.has_errors()) << text;
      for (const auto& diag : d.all()) EXPECT_LE(diag.range.begin, text.size());
      EXPECT_FALSE(format_diagnostics(d).empty());
    }
  }
}

TEST(ResolveFuzz, StructuredMissionsWithRandomNumbers) {
  // Valid shapes with random (possibly degenerate or huge) numbers: either a
  // mission or errors, and then the planner either plans or reports.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-1.9, 1.9), centre(-1.2, 1.2), size(-0.05, 0.6);
  int planned = 0, rejected = 0;
  for (int i = 0; i < 300; ++i) {
    char text[1024];
    std::snprintf(
        text, sizeof text,
        "workspace [-2, 2] x [-2, 2]\nagent a single_integrator at (%g, %g)\n"
        "region A circle center (%g, %g) radius %g\nregion B ellipse center (%g, %g) axes (%g, %g) rotation %g\n"
        "region P polygon vertices (%g, %g) (%g, %g) (%g, %g)\nspec: G F a.A & G F a.B & G !a.P\n",
        pos(rng), pos(rng), centre(rng), centre(rng), size(rng), centre(rng), centre(rng), size(rng), size(rng),
        pos(rng), pos(rng), pos(rng), pos(rng), pos(rng), pos(rng), pos(rng));
    const driver::Compilation c = driver::compile_mission_text("random.ltl", text);
    if (!c.mission) {
      ASSERT_TRUE(c.diagnostics.has_errors());
      ++rejected;
      continue;
    }
    if (c.plan)
      ++planned;
    else
      ASSERT_TRUE(c.diagnostics.has_errors()) << text;
  }
  EXPECT_GT(planned, 10);  // both outcomes occur
  EXPECT_GT(rejected, 10);
}

TEST(Resolve, ParameterOverridesReplaceOrAddAndAreChecked) {
  const std::string text = testing::read_file(std::string(LTL2CBF_SPECS) + "/paper.ltl");
  auto parse = [&](ParameterOverrides o, Diagnostics& d) {
    ltl::FormulaFactory f;
    SourceBuffer src("paper.ltl", text);
    auto m = parse_mission(f, src, d, o);
    return std::make_pair(m ? std::optional<Parameters>(m->params) : std::nullopt, format_diagnostics(d));
  };
  {
    Diagnostics d;
    // dt replaces the file's; visit_margin is not in the file; delta1 is the file's own name.
    auto [p, text_out] = parse({{"dt", "0.033"}, {"visit_margin", "0.03"}, {"formulation", "distance"}}, d);
    ASSERT_TRUE(p) << text_out;
    EXPECT_DOUBLE_EQ(p->dt, 0.033);
    EXPECT_DOUBLE_EQ(p->visit_margin, 0.03);
    EXPECT_EQ(p->formulation, Formulation::Distance);
  }
  {
    Diagnostics d;
    auto [p, out] = parse({{"delta1", "0.9"}}, d);
    ASSERT_TRUE(p) << out;
  }
  for (const auto& [o, expected] : std::vector<std::pair<ParameterOverrides, std::string>>{
           {{{"dt", "-1"}}, "paper.ltl:8:12: error: dt must be positive, not -1 (set by the override dt=-1)"},
           {{{"rho", "x"}}, "expected a finite number, found 'x'"},
           {{{"rho", "nan"}}, "expected a finite number, found 'nan'"},
           {{{"speed", "1"}}, "parameter override speed=1: unknown parameter 'speed'; parameters: gamma"},
           {{{"collisions", "2"}}, "parameter override collisions=2: collisions must be 1"},
           {{{"formulation", "metres"}}, "formulation must be 'distance'"}}) {
    Diagnostics d;
    auto [p, out] = parse(o, d);
    EXPECT_FALSE(p);
    EXPECT_NE(out.find(expected), std::string::npos) << out;
  }
}

}  // namespace
}  // namespace ltl2cbf::mission
