#include "ltl2cbf/resolve/limits.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mission_fixtures.hpp"

namespace ltl2cbf::mission {
namespace {

std::string where(const Mission& m) {
  const auto p = check_mission(m);
  return p ? p->where + ": " + p->what : "";
}

TEST(CheckMission, EverySpecPasses) {
  for (const char* spec : {"paper.ltl", "shapes.ltl", "paper_unicycles.ltl", "five_robots.ltl", "patrol.ltl"}) {
    auto m = testing::load_spec(spec);
    ASSERT_TRUE(m.mission) << m.errors;
    EXPECT_EQ(where(*m.mission), "") << spec;
  }
}

// What a hand-edited plan file could carry, caught on the typed mission.
TEST(CheckMission, NamesWhatIsWrong) {
  auto loaded = testing::load_spec("shapes.ltl");
  ASSERT_TRUE(loaded.mission);
  const Mission good = *loaded.mission;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Mission m = good;
  m.params.gamma = std::numeric_limits<double>::infinity();
  EXPECT_EQ(where(m).rfind("parameters/gamma", 0), 0u);
  m = good;
  m.params.dt = 1e-9;
  EXPECT_EQ(where(m).rfind("parameters/dt", 0), 0u);
  m = good;
  m.agents[0].start.x = nan;
  EXPECT_EQ(where(m).rfind("agents/0/start", 0), 0u);
  m = good;
  m.workspace.xmin = -1e300;
  EXPECT_EQ(where(m).rfind("workspace", 0), 0u);
  for (std::size_t r = 0; r < good.regions.size(); ++r) {
    m = good;
    Region& g = m.regions[r];
    if (g.shape == Region::Shape::Ellipse || g.shape == Region::Shape::Circle)
      g.P = {1e300, 0, 0, 1e300};
    else if (g.shape == Region::Shape::HalfPlane)
      g.normal = {nan, 0};
    else
      std::swap(g.vertices[0], g.vertices[1]);  // winds the wrong way at a vertex
    EXPECT_EQ(where(m).rfind("regions/" + std::to_string(r), 0), 0u) << g.name << ": " << where(m);
  }
  auto paper = testing::load_spec("paper.ltl");
  ASSERT_TRUE(paper.mission);
  m = *paper.mission;
  ASSERT_FALSE(m.constraints.empty());
  m.constraints[0].h = Expression::binary(
      Expression::Op::Divide, Expression::constant(1),
      Expression::binary(Expression::Op::Subtract, Expression::variable_of(0), Expression::variable_of(0)));
  EXPECT_EQ(where(m).rfind("constraints/0", 0), 0u) << where(m);
}

}  // namespace
}  // namespace ltl2cbf::mission
