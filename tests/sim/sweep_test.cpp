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
  driver::CompileOptions declared;
  declared.parameters = declared_bounds(o.run.faults);
  auto d = driver::compile_mission_file(std::string(LTL2CBF_SPECS) + "/paper_unicycles.ltl", declared);
  ASSERT_TRUE(d.ok()) << format_diagnostics(d.diagnostics);
  const auto robust = sweep(*d.mission, *d.plan, d.automata, o);
  EXPECT_EQ(robust.safe.k, 8u);
  EXPECT_EQ(robust.completed.k, 8u);
  EXPECT_NE(sweep_summary(robust).find("8 runs: 8 kept every safety literal and body gap (100.00 %, Wilson 95 % ["),
            std::string::npos)
      << sweep_summary(robust);
  const std::string csv = sweep_csv(one);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "seed,safe,completed,min_body_gap,time,cycle_time,stop_reason,stall_cause,first_problem,clearance_r1.O,"
            "clearance_r2.O");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9);
}

TEST(Sweep, ClearancesCycleTimesAndStallsAreCountedAndTheJsonReadsBack) {
  SweepOptions o;
  o.runs = 4;
  o.run.cycles = 1;
  o.run.faults.position_noise = 0.005;
  driver::CompileOptions declared;
  declared.parameters = declared_bounds(o.run.faults);
  auto c = driver::compile_mission_file(std::string(LTL2CBF_SPECS) + "/paper_unicycles.ltl", declared);
  ASSERT_TRUE(c.ok()) << format_diagnostics(c.diagnostics);
  const auto r = sweep(*c.mission, *c.plan, c.automata, o);
  ASSERT_EQ(r.regions, (std::vector<std::string>{"r1.O", "r2.O"}));
  for (const SweepRun& run : r.runs) {
    ASSERT_EQ(run.clearance.size(), 2u);
    // The ellipse O is kept false throughout, with room (the rows robust to
    // the noise): a positive clearance.
    EXPECT_GT(run.clearance[0], 0.0);
    EXPECT_GT(run.clearance[1], 0.0);
    EXPECT_GT(run.cycle_time, 10.0);
    EXPECT_NEAR(run.cycle_time, run.time, 1e-9);  // (one cycle)
  }
  const std::string summary = sweep_summary(r);
  EXPECT_NE(summary.find("  smallest clearance to r1.O (kept false): smallest "), std::string::npos) << summary;
  EXPECT_NE(summary.find("  time per cycle: smallest "), std::string::npos) << summary;
  const std::string html = sweep_html(r, "t");
  EXPECT_EQ(std::count(html.begin(), html.end(), '\n') > 10, true);
  EXPECT_NE(html.find("<svg class=\"histogram\""), std::string::npos);
  // Read back and merged in two parts: the same sweep.
  const auto back = read_sweep_json(sweep_json(r));
  ASSERT_TRUE(back);
  EXPECT_EQ(sweep_json(*back), sweep_json(r));
  SweepResult first = *back, second = *back;
  first.runs.resize(1);
  second.runs.erase(second.runs.begin());
  EXPECT_EQ(sweep_json(merge_sweeps({first, second})), sweep_json(r));
  EXPECT_FALSE(read_sweep_json("{\"runs\": [{\"seed\": 1}]}"));
  EXPECT_FALSE(read_sweep_json("not json"));

  // A stalled run names its cause: the pinned mission without replanning.
  auto pinned = driver::compile_mission_file(std::string(LTL2CBF_TEST_REPLAN) + "/pinned.ltl");
  ASSERT_TRUE(pinned.ok()) << format_diagnostics(pinned.diagnostics);
  SweepOptions p;
  p.runs = 2;
  p.run.cycles = 1;
  p.run.max_time = 40;
  p.run.replan_on_stall = false;
  const auto stalled = sweep(*pinned.mission, *pinned.plan, pinned.automata, p);
  EXPECT_FALSE(stalled.runs[0].stall_cause.empty()) << stalled.runs[0].stop_reason;
  EXPECT_NE(sweep_summary(stalled).find("  stalled in 2 runs: "), std::string::npos) << sweep_summary(stalled);
}

}  // namespace
}  // namespace ltl2cbf::sim
