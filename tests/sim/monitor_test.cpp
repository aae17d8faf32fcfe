#include "ltl2cbf/sim/monitor.hpp"

#include <gtest/gtest.h>

#include "ltl2cbf/driver.hpp"

namespace ltl2cbf::sim {
namespace {

TEST(TraceMonitor, FollowsTheAutomatonAndStopsWhenNoRunRemains) {
  SourceBuffer src("<formula>", "G !b & F a");
  Diagnostics d;
  const auto t = driver::translate_formula(src, {0, src.text().size()}, d);
  ASSERT_TRUE(t.automaton);
  TraceMonitor m(*t.automaton);
  ASSERT_EQ(t.propositions, (std::vector<std::string>{"b", "a"}));  // bit 0 is b, bit 1 is a
  EXPECT_TRUE(m.read(0b00));  // neither
  EXPECT_TRUE(m.read(0b10));  // a
  EXPECT_TRUE(m.alive());
  EXPECT_FALSE(m.read(0b01));  // b: G !b is violated
  EXPECT_FALSE(m.read(0b00));  // and stays so
  EXPECT_FALSE(m.alive());
}

}  // namespace
}  // namespace ltl2cbf::sim
