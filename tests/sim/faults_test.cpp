// Faults injected into simulated runs (sim/faults.hpp): seeded and
// reproducible; noise within its bound, a delay that gives the controller the
// poses of that long ago, lost steps at their rate, a disturbance that moves
// robots whose input is zero; all of it seen in a run of the paper's mission.
#include <gtest/gtest.h>

#include <cmath>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/sim/faults.hpp"
#include "ltl2cbf/sim/report.hpp"
#include "ltl2cbf/sim/simulate.hpp"

namespace ltl2cbf::sim {
namespace {

driver::Compilation paper(const char* name = "paper_unicycles.ltl", const driver::CompileOptions& options = {}) {
  auto c = driver::compile_mission_file(std::string(LTL2CBF_SPECS) + "/" + name, options);
  EXPECT_TRUE(c.ok()) << format_diagnostics(c.diagnostics);
  return c;
}

/// One cycle under the given bounds (m, rad, s, m/s, the chance of a lost step).
SimulationOptions one_cycle_with(double position, double heading, double delay, double disturbance, double drop) {
  SimulationOptions o;
  o.cycles = 1;
  o.faults.position_noise = position;
  o.faults.heading_noise = heading;
  o.faults.delay = delay;
  o.faults.disturbance = disturbance;
  o.faults.drop_rate = drop;
  return o;
}

TEST(Faults, BoundedNoiseStaysWithinItsBound) {
  const auto c = paper();
  FaultModel f;
  f.position_noise = 0.01;
  f.heading_noise = 0.02;
  FaultInjector injector(*c.mission, f, 0.033, 10);
  const std::vector<double> truth{0.1, 0.2, 0.3, -0.4, 0.5, -0.6};
  injector.record(truth);
  double largest = 0, largest_heading = 0, mean = 0;
  for (int k = 0; k < 2000; ++k) {
    const auto& m = injector.measure();
    for (int a = 0; a < 2; ++a) {
      largest = std::max({largest, std::abs(m[3 * a] - truth[3 * a]), std::abs(m[3 * a + 1] - truth[3 * a + 1])});
      largest_heading = std::max(largest_heading, std::abs(m[3 * a + 2] - truth[3 * a + 2]));
      mean += m[3 * a] - truth[3 * a];
    }
  }
  EXPECT_LE(largest, 0.01);
  EXPECT_GT(largest, 0.009);  // (it reaches near its bound)
  EXPECT_LE(largest_heading, 0.02 + 1e-12);
  EXPECT_NEAR(mean / 4000, 0.0, 0.001);
}

TEST(Faults, GaussianNoiseHasItsDeviation) {
  const auto c = paper();
  FaultModel f;
  f.noise = FaultModel::Noise::Gaussian;
  f.position_noise = 0.01;
  FaultInjector injector(*c.mission, f, 0.033, 10);
  const std::vector<double> truth(6, 0.0);
  injector.record(truth);
  double square = 0;
  const int n = 5000;
  for (int k = 0; k < n; ++k) square += std::pow(injector.measure()[0], 2);
  EXPECT_NEAR(std::sqrt(square / n), 0.01, 0.0005);
}

TEST(Faults, TheDelayGivesThePosesOfThatLongAgo) {
  const auto c = paper();
  FaultModel f;
  f.delay = 0.05;  // 15 substeps of 3.3 ms
  FaultInjector injector(*c.mission, f, 0.033, 10);
  for (int k = 0; k < 40; ++k) {
    injector.record({double(k), 0, 0, 0, 0, 0});
    // (the oldest recorded until 15 substeps have passed)
    EXPECT_EQ(injector.measure()[0], std::max(0, k - 15)) << k;
  }
}

TEST(Faults, LostStepsComeAtTheirRateAndTheSameSeedLosesTheSame) {
  const auto c = paper();
  FaultModel f;
  f.drop_rate = 0.25;
  f.seed = 7;
  FaultInjector a(*c.mission, f, 0.033, 10), b(*c.mission, f, 0.033, 10);
  int lost = 0, same = 0;
  for (int k = 0; k < 4000; ++k) {
    const bool x = a.drop_step();
    lost += x;
    same += x == b.drop_step();
  }
  EXPECT_EQ(same, 4000);
  EXPECT_NEAR(lost / 4000.0, 0.25, 0.03);
}

TEST(Faults, TheDisturbanceIsWithinItsDisc) {
  const auto c = paper();
  FaultModel f;
  f.disturbance = 0.05;
  FaultInjector injector(*c.mission, f, 0.033, 10);
  double largest = 0;
  for (int k = 0; k < 2000; ++k) {
    const auto& w = injector.draw_disturbance();
    largest = std::max(largest, std::hypot(w[0], w[1]));
  }
  EXPECT_LE(largest, 0.05);
  EXPECT_GT(largest, 0.045);
}

TEST(Faults, ARunWithFaultsIsTheSameForTheSameSeedAndOtherForAnother) {
  const auto c = paper();
  SimulationOptions o = one_cycle_with(0.005, 0.01, 0.033, 0.01, 0.05);
  o.faults.seed = 11;
  const auto first = simulate(*c.mission, *c.plan, c.automata, o);
  const auto again = simulate(*c.mission, *c.plan, c.automata, o);
  o.faults.seed = 12;
  const auto other = simulate(*c.mission, *c.plan, c.automata, o);
  EXPECT_EQ(csv_text(*c.mission, first), csv_text(*c.mission, again));
  EXPECT_NE(csv_text(*c.mission, first), csv_text(*c.mission, other));
  EXPECT_GT(first.dropped_steps, 0);
  EXPECT_NE(report_text(*c.mission, first, o).find("faults injected: uniform ±0.005 m position"), std::string::npos);
  // The ideal run is not the faulty one.
  const auto ideal = simulate(*c.mission, *c.plan, c.automata, SimulationOptions{});
  EXPECT_NE(ideal.samples[100].pose, first.samples[100].pose);
}

TEST(Faults, ADisturbanceMovesRobotsThatAreSentNothing) {
  // Every step lost from the start: the input stays zero, and only the
  // disturbance moves the robots, by at most its speed times the time.
  const auto c = paper("paper.ltl");
  SimulationOptions o;
  o.max_time = 2;
  o.faults.drop_rate = 1;
  o.faults.disturbance = 0.1;
  const auto r = simulate(*c.mission, *c.plan, c.automata, o);
  EXPECT_EQ(r.dropped_steps, static_cast<int>(r.steps));
  const auto& start = r.samples.front().pose;
  const auto& end = r.samples.back().pose;
  const double moved = std::hypot(end[0] - start[0], end[1] - start[1]);
  EXPECT_GT(moved, 0.0);
  EXPECT_LE(moved, 0.1 * r.samples.back().t + 1e-9);
}

TEST(Faults, RowsRobustToTheDeclaredBoundsKeepTheLiteralsThatTheIdealRowsBreak) {
  // The paper's mission on GRITSbots with 1 cm, 1°, one period of delay and
  // 0.02 m/s of disturbance: the rows made for exact poses let the
  // connectivity constraint fail; compiled with those bounds declared
  // (declared_bounds, as simulate --robust), every run is clean.
  const auto ideal = paper();
  SimulationOptions o = one_cycle_with(0.01, 0.0175, 0.033, 0.02, 0);
  driver::CompileOptions declared;
  declared.parameters = declared_bounds(o.faults);
  EXPECT_EQ(declared.parameters.at("position_error").substr(0, 8), "0.014142");
  const auto robust = paper("paper_unicycles.ltl", declared);
  EXPECT_NE(report_text(*robust.mission, simulate(*robust.mission, *robust.plan, robust.automata, o), o)
                .find("rows robust to 0.0141 m position error, 0.0175 rad heading error, 0.033 s delay, 0.02 m/s "
                      "disturbance (declared)"),
            std::string::npos);
  int ideal_broken = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    o.faults.seed = seed;
    ideal_broken += !simulate(*ideal.mission, *ideal.plan, ideal.automata, o).ok();
    const auto r = simulate(*robust.mission, *robust.plan, robust.automata, o);
    EXPECT_TRUE(r.ok()) << "seed " << seed << ": " << (r.violations.empty() ? "" : r.violations[0].what);
    EXPECT_EQ(r.cycles, 1u) << seed;
  }
  EXPECT_GT(ideal_broken, 0);  // (the robust rows are what makes the difference)
}

TEST(Faults, StartsAreDisplacedWithinTheBoundTheSameForTheSameSeed) {
  const auto c = paper();
  SimulationOptions o;
  o.max_time = 0.05;
  o.faults.start_noise = 0.02;
  o.faults.seed = 5;
  const auto a = simulate(*c.mission, *c.plan, c.automata, o), b = simulate(*c.mission, *c.plan, c.automata, o);
  o.faults.seed = 6;
  const auto other = simulate(*c.mission, *c.plan, c.automata, o);
  ASSERT_FALSE(a.samples.empty());
  EXPECT_EQ(a.samples.front().pose, b.samples.front().pose);
  EXPECT_NE(a.samples.front().pose, other.samples.front().pose);
  double moved = 0;
  for (std::size_t i = 0; i < c.mission->agents.size(); ++i) {
    const auto& start = c.mission->agents[i].start;
    const double dx = a.samples.front().pose[3 * i] - start.x, dy = a.samples.front().pose[3 * i + 1] - start.y;
    // (the first sample is a period in: the start's displacement plus at most a period's travel)
    EXPECT_LE(std::max(std::abs(dx), std::abs(dy)), 0.02 + 0.2 * 0.033 + 1e-9);
    moved = std::max(moved, std::hypot(dx, dy));
  }
  EXPECT_GT(moved, 1e-4);
  o.faults.start_noise = 2;
  EXPECT_EQ(check_options(o).value_or(""), "start_noise must be in [0, 1] m, not 2");
}

TEST(Faults, ValuesOutOfRangeAreRefused) {
  SimulationOptions o;
  o.faults.position_noise = -1;
  EXPECT_EQ(check_options(o).value_or(""), "position_noise must be in [0, 1] m, not -1");
  o.faults.position_noise = 0;
  o.faults.drop_rate = std::nan("");
  EXPECT_EQ(check_options(o).value_or(""), "drop_rate must be in [0, 1], not nan");
}

}  // namespace
}  // namespace ltl2cbf::sim
