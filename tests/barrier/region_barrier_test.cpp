#include "ltl2cbf/barrier/region_barrier.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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
      if (kinked &&
          (gx.x != g.x || gy.y != g.y || gradient(r, {p.x - e, p.y}).x != g.x || gradient(r, {p.x, p.y - e}).y != g.y))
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
    if (r.shape == Region::Shape::Ellipse || r.shape == Region::Shape::Circle) {
      for (Vec2 p : outer_polygon(r, m.workspace, 48)) EXPECT_LT(value(r, p), 0) << r.name;
    }
    EXPECT_GE(outline(r, m.workspace).size(), 3u) << r.name;
  }
}

TEST(RegionBarrier, GeneratedCodeDefinesValueAndGradient) {
  for (const Region& r : shapes().regions) {
    std::ostringstream out;
    emit_cpp(out, r, "R");
    EXPECT_NE(out.str().find("inline T h_R(const T* p)"), std::string::npos) << r.name;
    EXPECT_NE(out.str().find("inline void grad_h_R("), std::string::npos) << r.name;
  }
}

}  // namespace
}  // namespace ltl2cbf::barrier

namespace ltl2cbf::barrier {
namespace {

// The distance from p to a region's outline (exact for polygons; ellipses are 128-gons on the curve).
double distance_to_edge(const Region& r, Vec2 p) {
  const auto edge = outline(r, shapes().workspace);
  double best = 1e300;
  for (std::size_t i = 0; i < edge.size(); ++i) {
    const Vec2 a = edge[i], b = edge[(i + 1) % edge.size()];
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double t = std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    best = std::min(best, std::hypot(p.x - a.x - t * ex, p.y - a.y - t * ey));
  }
  return best;
}

// Every shape in both formulations.
std::vector<Region> both_formulations() {
  std::vector<Region> out;
  for (Region r : shapes().regions) {
    r.formulation = mission::Formulation::Distance;
    out.push_back(r);
    r.formulation = mission::Formulation::Paper;
    out.push_back(r);
  }
  return out;
}

TEST(RegionBarrier, DistanceFormulationIsOneLipschitzWithTheSameZeroSet) {
  const auto& m = shapes();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(m.workspace.xmin, m.workspace.xmax), uy(m.workspace.ymin, m.workspace.ymax);
  for (Region r : m.regions) {
    Region paper = r;
    r.formulation = mission::Formulation::Distance;
    paper.formulation = mission::Formulation::Paper;
    for (int k = 0; k < 500; ++k) {
      const Vec2 p{ux(rng), uy(rng)}, q{ux(rng), uy(rng)};
      EXPECT_LE(std::abs(value(r, p) - value(r, q)), std::hypot(p.x - q.x, p.y - q.y) * (1 + 1e-12)) << r.name;
      EXPECT_EQ(value(r, p) >= 0, value(paper, p) >= 0) << r.name;
      // |h| is at most the distance to the edge: outside, −h ≤ distance().
      if (value(r, p) < 0) {
        EXPECT_LE(-value(r, p), distance(r, p) + 1e-9) << r.name;
      }
    }
  }
}

TEST(RegionBarrier, LevelSetsAreTheSuperLevelSets) {
  std::mt19937_64 rng(12);
  const auto& m = shapes();
  std::uniform_real_distribution<double> ux(m.workspace.xmin, m.workspace.xmax), uy(m.workspace.ymin, m.workspace.ymax);
  for (const Region& r : both_formulations())
    for (double depth : {-0.2, -0.05, 0.0, 0.02}) {
      const double level = level_at_depth(r, depth);
      const auto shifted = level_set(r, level);
      ASSERT_TRUE(shifted) << r.name << " " << depth;
      for (int k = 0; k < 500; ++k) {
        const Vec2 p{ux(rng), uy(rng)};
        const double h = value(r, p);
        if (std::abs(h - level) < 1e-9) continue;  // on the edge: either side is fine
        EXPECT_EQ(value(*shifted, p) >= 0, h >= level) << r.name << " depth " << depth;
        // The level's meaning: h ≥ level ⇒ at least depth inside; h ≤ level (< 0) ⇒ at least −depth outside.
        if (depth > 0 && h >= level && r.shape != Region::Shape::HalfPlane) {
          EXPECT_GE(distance_to_edge(r, p), depth - 1e-3) << r.name;
        }
        if (depth < 0 && h <= level) {
          EXPECT_GE(distance(r, p), -depth - 1e-9) << r.name;
        }
      }
    }
  // A level beyond the deepest point: nothing.
  for (const Region& r : both_formulations())
    if (r.shape != Region::Shape::HalfPlane) {
      EXPECT_FALSE(level_set(r, bounds(r, shapes().workspace).max + 1e-3)) << r.name;
    }
}

TEST(RegionBarrier, SampledMarginBoundsEveryDisplacement) {
  // The margin's promise: ℓ(p + Δ) ≥ ℓ(p) + ∇ℓ·Δ − c for |Δ| ≤ reach, or ℓ stays positive.
  std::mt19937_64 rng(13);
  const auto& m = shapes();
  std::uniform_real_distribution<double> ux(m.workspace.xmin, m.workspace.xmax), uy(m.workspace.ymin, m.workspace.ymax),
      angle(0, 6.283185307179586), fraction(0, 1);
  int near_edge = 0;
  for (const Region& r : both_formulations())
    for (bool inside : {true, false})
      for (int k = 0; k < 3000; ++k) {
        const Vec2 p{ux(rng), uy(rng)};
        const double reach = 0.01 + 0.1 * fraction(rng);
        const double sign = inside ? 1.0 : -1.0;
        const double l0 = sign * value(r, p);
        const Vec2 g = gradient(r, p);
        const double c = sampled_margin(r, inside, p, reach);
        EXPECT_GE(c, 0.0);
        const bool stays_positive_claimed = l0 > 0 && c == 0 && inside;
        for (int j = 0; j < 8; ++j) {
          const double t = angle(rng), s = reach * fraction(rng);
          const Vec2 d{s * std::cos(t), s * std::sin(t)};
          const double l1 = sign * value(r, {p.x + d.x, p.y + d.y});
          const double tangent = l0 + sign * (g.x * d.x + g.y * d.y) - c;
          if (stays_positive_claimed && l1 > 0) continue;
          EXPECT_GE(l1, tangent - 1e-9) << r.name << (inside ? " inside" : " outside") << " at (" << p.x << ", " << p.y
                                        << ") reach " << reach;
          near_edge += std::abs(l0) < reach;
        }
      }
  EXPECT_GT(near_edge, 1000);
}

TEST(RegionBarrier, DistanceIsTheEuclideanDistance) {
  std::mt19937_64 rng(14);
  const auto& m = shapes();
  std::uniform_real_distribution<double> ux(m.workspace.xmin, m.workspace.xmax), uy(m.workspace.ymin, m.workspace.ymax);
  for (const Region& r : m.regions) {
    if (r.shape == Region::Shape::HalfPlane) continue;
    for (int k = 0; k < 200; ++k) {
      const Vec2 p{ux(rng), uy(rng)};
      if (value(r, p) >= 0) {
        EXPECT_EQ(distance(r, p), 0.0);
        continue;
      }
      const double best = distance_to_edge(r, p);  // the outline's points lie on the edge
      EXPECT_LE(distance(r, p), best + 1e-9) << r.name;
      EXPECT_GE(distance(r, p), best - 1e-3) << r.name;  // the outline's chords cut at most this close
      EXPECT_LE(distance_lower_bound(r, p), distance(r, p) + 1e-12) << r.name;
    }
  }
}

}  // namespace
}  // namespace ltl2cbf::barrier
