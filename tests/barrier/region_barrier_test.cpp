#include "ltl2cbf/barrier/region_barrier.hpp"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "mission_fixtures.hpp"

namespace ltl2cbf::barrier {
namespace {

const mission::Mission& shapes() {
  static const testing::LoadedMission m = testing::load_spec("shapes.ltl");
  return *m.mission;
}

// Every shape: the gradient against central differences away from kinks.
TEST(RegionBarrier, GradientMatchesFiniteDifferences) {
  const auto& m = shapes();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ux(m.workspace.xmin, m.workspace.xmax), uy(m.workspace.ymin, m.workspace.ymax);
  for (const Region& r : m.regions) {
    int checked = 0;
    for (int k = 0; k < 400; ++k) {
      const Vec2 p{ux(rng), uy(rng)};
      const double e = 1e-6;
      const double dx = (value(r, {p.x + e, p.y}) - value(r, {p.x - e, p.y})) / (2 * e);
      const double dy = (value(r, {p.x, p.y + e}) - value(r, {p.x, p.y - e})) / (2 * e);
      const Vec2 g = gradient(r, p);
      // Near a kink of a polygon the differences mix two edges: skip those.
      const Vec2 gx = gradient(r, {p.x + e, p.y}), gy = gradient(r, {p.x, p.y + e});
      const bool kinked = r.shape == Region::Shape::Box || r.shape == Region::Shape::Polygon;
      if (kinked && (gx.x != g.x || gy.y != g.y || gradient(r, {p.x - e, p.y}).x != g.x || gradient(r, {p.x, p.y - e}).y != g.y))
        continue;
      EXPECT_NEAR(g.x, dx, 1e-5) << r.name;
      EXPECT_NEAR(g.y, dy, 1e-5) << r.name;
      ++checked;
    }
    EXPECT_GT(checked, 300) << r.name;
  }
}

// Bounds contain every value on a dense grid, and the maximum is attained
// within the grid's resolution (Lipschitz 1 for distances).
TEST(RegionBarrier, BoundsContainTheWorkspaceValues) {
  const auto& m = shapes();
  const auto& w = m.workspace;
  for (const Region& r : m.regions) {
    const Bounds b = bounds(r, w);
    double lo = 1e300, hi = -1e300;
    constexpr int kGrid = 400;
    for (int i = 0; i <= kGrid; ++i)
      for (int j = 0; j <= kGrid; ++j) {
        const double h = value(r, {w.xmin + (w.xmax - w.xmin) * i / kGrid, w.ymin + (w.ymax - w.ymin) * j / kGrid});
        lo = std::min(lo, h);
        hi = std::max(hi, h);
      }
    EXPECT_LE(b.min, lo + 1e-12) << r.name;
    EXPECT_NEAR(b.min, lo, 1e-12) << r.name;  // at a corner, which is on the grid
    EXPECT_GE(b.max, hi - 1e-12) << r.name;
    EXPECT_LE(b.max, hi + (r.shape == Region::Shape::Ellipse || r.shape == Region::Shape::Circle ? 0.05 : 0.02))
        << r.name;
  }
}

TEST(RegionBarrier, PolygonMaximumIsTheInscribedCircle) {
  // The triangle (0,0) (4,0) (0,3): inradius = area / semi-perimeter = 6 / 6 = 1.
  Region r;
  r.shape = Region::Shape::Polygon;
  r.vertices = {{0, 0}, {4, 0}, {0, 3}};
  const Bounds b = bounds(r, {-1, 5, -1, 4});
  EXPECT_NEAR(b.max, 1.0, 1e-8);
  EXPECT_GE(b.max, 1.0);
}

TEST(RegionBarrier, InnerInsideOuterContains) {
  const auto& m = shapes();
  for (const Region& r : m.regions) {
    for (Vec2 p : inner_polygon(r, m.workspace, 48)) EXPECT_GE(value(r, p), -1e-9) << r.name;
    if (r.shape == Region::Shape::Ellipse || r.shape == Region::Shape::Circle)
      for (Vec2 p : outer_polygon(r, m.workspace, 48)) EXPECT_LT(value(r, p), 0) << r.name;
    EXPECT_GE(outline(r, m.workspace).size(), 3u) << r.name;
  }
}

TEST(RegionBarrier, GeneratedCodeDefinesValueAndGradient) {
  for (const Region& r : shapes().regions) {
    std::ostringstream out;
    emit_cpp(out, r, "R");
    EXPECT_NE(out.str().find("inline double h_R(const double* p)"), std::string::npos) << r.name;
    EXPECT_NE(out.str().find("inline void grad_h_R("), std::string::npos) << r.name;
  }
}

}  // namespace
}  // namespace ltl2cbf::barrier
