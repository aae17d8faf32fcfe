#include "ltl2cbf/mission/robotarium.hpp"

#include <gtest/gtest.h>

#include "mission_fixtures.hpp"

namespace ltl2cbf::mission {
namespace {

TEST(Robotarium, EverySingleIntegratorBecomesAGritsbot) {
  auto m = testing::load_mission_text("t.ltl",
                                      "workspace [-1.6, 1.6] x [-1, 1]\n"
                                      "agent a single_integrator at (0, 0)\n"
                                      "agent b single_integrator at (0.5, 0) speed 0.1 radius 0.08\n"
                                      "agent c unicycle at (-0.5, 0) heading 1 speed 0.15 projection 0.04\n"
                                      "region G circle center (1, 0.5) radius 0.2\n"
                                      "spec: F (a.G & b.G & c.G)\n");
  ASSERT_TRUE(m.mission) << m.errors;
  const Mission r = as_robotarium(*m.mission);
  EXPECT_DOUBLE_EQ(r.params.dt, 0.033);
  ASSERT_EQ(r.agents.size(), 3u);
  EXPECT_EQ(r.agents[0].dynamics, Dynamics::Unicycle);
  EXPECT_DOUBLE_EQ(*r.agents[0].max_speed, 0.2);
  EXPECT_DOUBLE_EQ(r.agents[0].radius, kGritsbotRadius);
  EXPECT_DOUBLE_EQ(r.agents[0].body_offset, kGritsbotBodyOffset);
  EXPECT_DOUBLE_EQ(r.agents[0].projection_distance, 0.05);
  EXPECT_NEAR(r.agents[0].clearance_radius(), 0.0925, 1e-15);
  EXPECT_DOUBLE_EQ(*r.agents[1].max_speed, 0.1);  // declared: kept
  EXPECT_DOUBLE_EQ(r.agents[1].radius, 0.08);
  // A unicycle keeps its clauses.
  EXPECT_DOUBLE_EQ(r.agents[2].heading, 1.0);
  EXPECT_DOUBLE_EQ(r.agents[2].projection_distance, 0.04);
  EXPECT_DOUBLE_EQ(*r.agents[2].max_speed, 0.15);
  // The input is not changed.
  EXPECT_EQ(m.mission->agents[0].dynamics, Dynamics::SingleIntegrator);
  EXPECT_DOUBLE_EQ(m.mission->params.dt, 0.01);
}

}  // namespace
}  // namespace ltl2cbf::mission
