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
  const std::vector<automata::BuchiAutomaton> one{*t.automaton};
  TraceMonitor m(one);
  ASSERT_EQ(t.propositions, (std::vector<std::string>{"b", "a"}));  // bit 0 is b, bit 1 is a
  EXPECT_TRUE(m.read(0b00));                                        // neither
  EXPECT_TRUE(m.read(0b10));                                        // a
  EXPECT_TRUE(m.alive());
  EXPECT_FALSE(m.read(0b01));  // b: G !b is violated
  EXPECT_FALSE(m.read(0b00));  // and stays so
  EXPECT_FALSE(m.alive());
}

// Independent parts: the trace must stay in every part's automaton.
TEST(TraceMonitor, EveryPartMustAcceptThePrefix) {
  SourceBuffer first("<formula>", "G !b"), second("<formula>", "F a & G !a2");
  Diagnostics d;
  const auto t1 = driver::translate_formula(first, {0, first.text().size()}, d);
  const auto t2 = driver::translate_formula(second, {0, second.text().size()}, d);
  ASSERT_TRUE(t1.automaton && t2.automaton);
  // Over the same propositions: b, a, a2 (bits 0, 1, 2); the parts name theirs.
  ASSERT_EQ(t2.propositions, (std::vector<std::string>{"a", "a2"}));
  automata::BuchiAutomaton second_over_all = *t2.automaton;
  for (auto& out : second_over_all.edges)
    for (auto& e : out) {
      automata::Cube shifted;
      e.label.pos.for_each([&](std::size_t i) { shifted.pos.set(i + 1); });
      e.label.neg.for_each([&](std::size_t i) { shifted.neg.set(i + 1); });
      e.label = shifted;
    }
  const std::vector<automata::BuchiAutomaton> parts{*t1.automaton, second_over_all};
  TraceMonitor m(parts);
  EXPECT_TRUE(m.read(0b010));
  EXPECT_FALSE(m.read(0b100));  // a2: the second part is violated, the first is not
  EXPECT_FALSE(m.alive());
}

}  // namespace
}  // namespace ltl2cbf::sim
