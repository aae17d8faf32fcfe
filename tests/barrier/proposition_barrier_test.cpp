#include "ltl2cbf/barrier/proposition_barrier.hpp"

#include <gtest/gtest.h>

#include <random>

#include "ltl2cbf/barrier/state_layout.hpp"
#include "mission_fixtures.hpp"

namespace ltl2cbf::barrier {
namespace {

TEST(StateLayout, SlicesPerAgent) {
  EXPECT_EQ(state_dim(3), 6u);
  EXPECT_EQ(agent_offset(2), 4u);
  EXPECT_EQ(coordinate_index(1, 1), 3u);
  EXPECT_EQ(agent_of_coordinate(5), 2u);
  EXPECT_EQ(axis_of_coordinate(5), 1u);
  EXPECT_EQ(coordinate_names({"a", "b"}), (std::vector<std::string>{"a.x", "a.y", "b.x", "b.y"}));
}

TEST(PropositionBarrier, PaperValuesAndGradients) {
  auto m = testing::load_spec("paper.ltl");
  ASSERT_TRUE(m.mission) << m.errors;
  const auto& mm = *m.mission;
  const auto x0 = start_state(mm);
  EXPECT_EQ(x0, (std::vector<double>{-1.3, -0.5, -1.0, -0.6}));
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  for (int k = 0; k < 50; ++k) {
    std::vector<double> x{u(rng), u(rng), u(rng), u(rng)}, g(4);
    for (std::size_t i = 0; i < mm.propositions.size(); ++i) {
      proposition_gradient(mm, i, x, g);
      for (std::size_t c = 0; c < 4; ++c) {
        auto xp = x, xm = x;
        xp[c] += 1e-6;
        xm[c] -= 1e-6;
        EXPECT_NEAR(g[c], (proposition_value(mm, i, xp) - proposition_value(mm, i, xm)) / 2e-6, 1e-5);
      }
      // A region proposition depends on its agent's slice only.
      if (mm.propositions[i].is_region()) {
        const std::size_t other = agent_offset(1 - static_cast<std::size_t>(mm.propositions[i].agent));
        EXPECT_EQ(g[other], 0.0);
        EXPECT_EQ(g[other + 1], 0.0);
      }
    }
  }
}

}  // namespace
}  // namespace ltl2cbf::barrier
