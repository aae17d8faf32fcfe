#include "ltl2cbf/geometry/openings.hpp"

#include <algorithm>
#include <cmath>

#include "ltl2cbf/barrier/region_barrier.hpp"

namespace ltl2cbf::geometry {

using mission::Vec2;

namespace {

struct Closest {
  double distance = 1e300;
  Vec2 a, b;  // the closest points, on the first and on the second
};

Vec2 nearest_on_segment(Vec2 p, Vec2 s, Vec2 e) {
  const double dx = e.x - s.x, dy = e.y - s.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p.x - s.x) * dx + (p.y - s.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return {s.x + t * dx, s.y + t * dy};
}

double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Between two closed outlines: the closest vertex–edge pair either way (exact
// for disjoint convex polygons).
Closest between_outlines(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
  Closest best;
  auto sweep = [&](const std::vector<Vec2>& from, const std::vector<Vec2>& onto, bool swapped) {
    for (const Vec2 v : from)
      for (std::size_t k = 0; k < onto.size(); ++k) {
        const Vec2 w = nearest_on_segment(v, onto[k], onto[(k + 1) % onto.size()]);
        const double d = distance(v, w);
        if (d < best.distance) best = swapped ? Closest{d, w, v} : Closest{d, v, w};
      }
  };
  sweep(p, q, false);
  sweep(q, p, true);
  return best;
}

// Between an outline and a workspace side.
Closest to_side(const std::vector<Vec2>& p, std::size_t side, const mission::Workspace& w) {
  Closest best;
  for (const Vec2 v : p) {
    const Vec2 s = side == 0   ? Vec2{w.xmin, v.y}
                   : side == 1 ? Vec2{w.xmax, v.y}
                   : side == 2 ? Vec2{v.x, w.ymin}
                               : Vec2{v.x, w.ymax};
    const double d = distance(v, s);
    if (d < best.distance) best = {d, v, s};
  }
  return best;
}

// Whether a region's outline overlaps the other's (then they close the gap):
// a vertex of one inside the other.
bool overlapping(const mission::Region& a, const std::vector<Vec2>& pa, const mission::Region& b,
                 const std::vector<Vec2>& pb) {
  for (const Vec2 v : pa)
    if (barrier::value(b, v) >= 0) return true;
  for (const Vec2 v : pb)
    if (barrier::value(a, v) >= 0) return true;
  return false;
}

}  // namespace

std::optional<Opening> narrow_opening(const mission::Mission& m, const std::vector<std::size_t>& obstacles,
                                      double width_needed, Vec2 from, Vec2 to) {
  std::vector<std::vector<Vec2>> outlines;
  for (std::size_t r : obstacles) outlines.push_back(barrier::outline(m.regions[r], m.workspace));
  std::optional<Opening> best;
  double best_detour = 1e300;
  auto consider = [&](Obstacle a, Obstacle b, const Closest& c) {
    if (!(c.distance > 1e-9 && c.distance < width_needed)) return;
    const Vec2 mid{0.5 * (c.a.x + c.b.x), 0.5 * (c.a.y + c.b.y)};
    const double detour = distance(mid, nearest_on_segment(mid, from, to));
    if (detour < best_detour) {
      best_detour = detour;
      best = Opening{a, b, mid, c.distance};
    }
  };
  using Kind = Obstacle::Kind;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (outlines[i].empty()) continue;
    for (std::size_t j = i + 1; j < obstacles.size(); ++j) {
      if (outlines[j].empty() ||
          overlapping(m.regions[obstacles[i]], outlines[i], m.regions[obstacles[j]], outlines[j]))
        continue;
      consider({Kind::Region, obstacles[i]}, {Kind::Region, obstacles[j]}, between_outlines(outlines[i], outlines[j]));
    }
    for (std::size_t side = 0; side < 4; ++side)
      consider({Kind::Region, obstacles[i]}, {Kind::WorkspaceSide, side}, to_side(outlines[i], side, m.workspace));
  }
  return best;
}

}  // namespace ltl2cbf::geometry
