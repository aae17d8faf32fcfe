// Sweeps (sim/sweep.hpp): the same result whatever the number of threads,
// Wilson intervals as published, and the pose margins' effect counted.
#include <gtest/gtest.h>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/sim/sweep.hpp"

namespace ltl2cbf::sim {
namespace {

TEST(Sweep, WilsonIntervalsAsPublished) {
  // Wilson (1927); the values as any statistics package gives them.
  auto p = wilson(0, 40);
  EXPECT_EQ(p.low, 0.0);
  EXPECT_NEAR(p.high, 0.0876, 1e-4);
  p = wilson(200, 200);
  EXPECT_NEAR(p.low, 0.9812, 1e-4);
  EXPECT_EQ(p.high, 1.0);
  p = wilson(50, 100);
  EXPECT_NEAR(p.low, 0.4038, 1e-4);
  EXPECT_NEAR(p.high, 0.5962, 1e-4);
  p = wilson(9990, 10000);
  EXPECT_NEAR(p.low, 0.99816, 1e-5);
}

TEST(Sweep, TheSameWhateverTheThreadsAndTheMarginsCount) {
  auto c = driver::compile_mission_file(std::string(LTL2CBF_SPECS) + "/paper_unicycles.ltl");
  ASSERT_TRUE(c.ok()) << format_diagnostics(c.diagnostics);
  SweepOptions o;
  o.runs = 8;
  o.seed = 5;
  o.run.cycles = 1;
  o.run.faults.position_noise = 0.01;
  o.run.faults.heading_noise = 0.0175;
  o.run.faults.delay = 0.033;
  o.run.faults.disturbance = 0.02;
  std::size_t reported = 0;
  o.progress = [&](std::size_t done, std::size_t runs) {
    EXPECT_EQ(runs, 8u);
    reported = std::max(reported, done);
  };
  o.jobs = 1;
  const auto one = sweep(*c.mission, *c.plan, c.automata, o);
  o.jobs = 3;
  const auto three = sweep(*c.mission, *c.plan, c.automata, o);
  EXPECT_EQ(reported, 8u);
  EXPECT_EQ(sweep_json(one), sweep_json(three));
  EXPECT_EQ(one.runs[2].seed, 7u);
  EXPECT_LT(one.safe.k, 8u);  // the rows made for exact poses break under these faults
  o.run.robust_margins = true;
  const auto robust = sweep(*c.mission, *c.plan, c.automata, o);
  EXPECT_EQ(robust.safe.k, 8u);
  EXPECT_EQ(robust.completed.k, 8u);
  EXPECT_NE(sweep_summary(robust).find("8 runs: 8 kept every safety literal and body gap (100.00 %, Wilson 95 % ["),
            std::string::npos)
      << sweep_summary(robust);
  const std::string csv = sweep_csv(one);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "seed,safe,completed,min_body_gap,time,stop_reason,first_problem");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9);
}

}  // namespace
}  // namespace ltl2cbf::sim
