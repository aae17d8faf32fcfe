#include "ltl2cbf/geometry/route.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ltl2cbf::geometry {
namespace {

// A 4 × 2 room with a square pillar [-0.5, 0.5]² in the middle (a hole, clockwise).
Rings room_with_pillar() {
  return {{{-2, -1}, {2, -1}, {2, 1}, {-2, 1}}, {{-0.5, -0.5}, {-0.5, 0.5}, {0.5, 0.5}, {0.5, -0.5}}};
}
Rings square(Vec2 c, double half) {
  return {{{c.x - half, c.y - half}, {c.x + half, c.y - half}, {c.x + half, c.y + half}, {c.x - half, c.y + half}}};
}

TEST(Route, ContainsAndClosestPointRespectHoles) {
  const Rings free = room_with_pillar();
  EXPECT_TRUE(contains(free, {-1.5, 0}));
  EXPECT_FALSE(contains(free, {0, 0}));   // in the pillar
  EXPECT_TRUE(contains(free, {0.5, 0}));  // on its edge: the set is closed
  EXPECT_FALSE(contains(free, {3, 0}));
  const Vec2 q = closest_point(free, {0.1, 0.0});
  EXPECT_NEAR(q.x, 0.5, 1e-12);
  EXPECT_NEAR(q.y, 0.0, 1e-12);
}

TEST(Route, SegmentsThroughTheHoleAreNotInside) {
  const Rings free = room_with_pillar();
  EXPECT_FALSE(segment_inside(free, {-1, 0}, {1, 0}));
  EXPECT_TRUE(segment_inside(free, {-1, 0.7}, {1, 0.7}));
  EXPECT_TRUE(segment_inside(free, {-0.5, 0.5}, {0.5, 0.5}));    // along the pillar's edge
  EXPECT_FALSE(segment_inside(free, {-0.5, -0.5}, {0.5, 0.5}));  // its diagonal: only the ends touch
}

TEST(Route, ShortestPathBendsAtTheObstacleCorners) {
  const Rings free = room_with_pillar();
  const Vec2 start{-1.5, 0};
  const auto r = shortest_route(free, start, square({1.5, 0}, 0.1));
  ASSERT_TRUE(r);
  ASSERT_EQ(r->size(), 3u);  // two corners of the pillar, then the target's nearest point
  EXPECT_NEAR(std::abs((*r)[0].y), 0.5, 1e-12);
  EXPECT_NEAR((*r)[2].x, 1.4, 1e-12);  // the target's corner nearest the last bend
  EXPECT_NEAR(std::abs((*r)[2].y), 0.1, 1e-12);
  // Length: start → (−0.5, ±0.5) → (0.5, ±0.5) → (1.4, ±0.1).
  const double expected = std::hypot(1.0, 0.5) + 1.0 + std::hypot(0.9, 0.4);
  EXPECT_NEAR(route_length(start, *r), expected, 1e-9);
  Vec2 at = start;
  for (Vec2 w : *r) {
    EXPECT_TRUE(segment_inside(free, at, w));
    at = w;
  }
}

TEST(Route, DirectWhenVisibleEmptyWhenThereAndNothingWhenBlocked) {
  const Rings free = room_with_pillar();
  const auto direct = shortest_route(free, {-1.5, 0.8}, square({1.5, 0.8}, 0.1));
  ASSERT_TRUE(direct);
  EXPECT_EQ(direct->size(), 1u);
  const auto there = shortest_route(free, {1.5, 0}, square({1.5, 0}, 0.1));
  ASSERT_TRUE(there);
  EXPECT_TRUE(there->empty());
  // A wall across the room: two separate parts.
  const Rings split = {{{-2, -1}, {-0.1, -1}, {-0.1, 1}, {-2, 1}}, {{0.1, -1}, {2, -1}, {2, 1}, {0.1, 1}}};
  EXPECT_FALSE(shortest_route(split, {-1, 0}, square({1, 0}, 0.1)));
  EXPECT_FALSE(shortest_route({}, {0, 0}, square({1, 0}, 0.1)));
}

TEST(Route, AStartInTheClearanceBandFirstStepsIntoTheSet) {
  const Rings free = room_with_pillar();
  const auto r = shortest_route(free, {0.45, 0.0}, square({1.5, 0}, 0.1));  // inside the pillar's band
  ASSERT_TRUE(r);
  ASSERT_GE(r->size(), 1u);
  EXPECT_NEAR((*r)[0].x, 0.5, 1e-12);
}

}  // namespace
}  // namespace ltl2cbf::geometry
