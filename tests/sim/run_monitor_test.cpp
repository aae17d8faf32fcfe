#include "ltl2cbf/sim/run_monitor.hpp"

#include <gtest/gtest.h>

#include "ltl2cbf/sim/simulate.hpp"
#include "mission_fixtures.hpp"

namespace ltl2cbf::sim {
namespace {

// Poses replayed through the monitor give what simulate found on them.
TEST(RunMonitor, ReplayedSamplesGiveSimulatesTrace) {
  auto c = testing::compile_spec("paper_unicycles.ltl");
  const auto& m = *c.m.mission;
  SimulationOptions options;
  options.cycles = 1;
  options.substeps = 1;
  const SimulationResult r = simulate(m, *c.plan, c.automata, options);
  ASSERT_EQ(r.cycles, 1u);
  HostPlan host(m, *c.plan, m.params.dt);
  RunMonitor watch(m, host, c.automata);
  Plant plant(m);
  std::vector<double> poses(3 * m.agents.size());
  for (const Sample& s : r.samples) {
    for (std::size_t a = 0; a < m.agents.size(); ++a)
      for (int k = 0; k < 3; ++k) poses[3 * a + k] = s.pose[3 * a + k];
    plant.set_poses(poses.data());
    watch.observe(s.t, plant, s.problem);
    for (std::size_t i = 0; i < m.propositions.size(); ++i) ASSERT_NEAR(watch.h()[i], s.h[i], 1e-12);
  }
  EXPECT_TRUE(watch.violations().empty());
  EXPECT_TRUE(watch.trace_in_automaton());
  EXPECT_GE(watch.min_h()[4], 0.0);
  EXPECT_GT(watch.min_body_gap(), 0.0);
  EXPECT_EQ(watch.trace(),
            std::vector<Bits>(r.trace.begin(), r.trace.begin() + static_cast<std::ptrdiff_t>(watch.trace().size())));
}

TEST(RunMonitor, ReportsAnObstacleEnteredABodyOutsideAndAnImpossibleTrace) {
  auto c = testing::compile_spec("paper_unicycles.ltl");
  const auto& m = *c.m.mission;
  HostPlan host(m, *c.plan, m.params.dt);
  RunMonitor watch(m, host, c.automata);
  Plant plant(m);
  // r1 in the middle of O (0.3, 0), r2 half outside the workspace's right edge.
  const std::vector<double> poses{0.25, 0.0, 0.0, 1.58, -0.6, 0.0};
  plant.set_poses(poses.data());
  watch.observe(1.0, plant, 0);
  std::string all;
  for (const auto& v : watch.violations()) all += v.what + "\n";
  EXPECT_NE(all.find("!r1.O was required during problem R1 but failed"), std::string::npos) << all;
  EXPECT_NE(all.find("the body of r1 overlapped region O"), std::string::npos) << all;
  EXPECT_NE(all.find("the trace left the formula's automaton"), std::string::npos) << all;
  EXPECT_FALSE(watch.trace_in_automaton());
  EXPECT_EQ(watch.body_overlap_steps(), 1);
}

}  // namespace
}  // namespace ltl2cbf::sim
