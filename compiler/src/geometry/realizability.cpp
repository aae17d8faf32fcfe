// The only translation unit that includes CGAL.
#include "ltl2cbf/geometry/realizability.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>

#include <cmath>
#include <vector>

namespace ltl2cbf::geometry {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;
using mission::Region;
using mission::Vec2;

struct Realizability::Impl {
  Polygon workspace;
  std::vector<Polygon> inner, outer;  // per region
};

namespace {

constexpr double kPi = 3.14159265358979323846;

Polygon from_points(const std::vector<Vec2>& pts) {
  Polygon p;
  for (Vec2 v : pts) p.push_back(Point(v.x, v.y));
  if (p.is_clockwise_oriented()) p.reverse_orientation();
  return p;
}

// Points c + L u_k with LLᵀ = P⁻¹, u_k on the circle of radius `scale`.
std::vector<Vec2> ellipse_points(const Region& r, int n, double scale, double phase) {
  // P⁻¹ for the 2x2 SPD P, then its Cholesky factor L.
  const double det = r.P[0] * r.P[3] - r.P[1] * r.P[2];
  const double a = r.P[3] / det, b = -r.P[1] / det, d = r.P[0] / det;
  const double l11 = std::sqrt(a), l21 = b / l11, l22 = std::sqrt(d - l21 * l21);
  std::vector<Vec2> pts;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * kPi * (k + phase) / n;
    const double ux = scale * std::cos(t), uy = scale * std::sin(t);
    pts.push_back({r.center.x + l11 * ux, r.center.y + l21 * ux + l22 * uy});
  }
  return pts;
}

// Clip the workspace box to the half-plane n·p ≤ b (Sutherland–Hodgman on one edge).
std::vector<Vec2> clip_box(const mission::Workspace& w, const Region& r) {
  const std::vector<Vec2> box{{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}};
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < box.size(); ++i) {
    const Vec2 p = box[i], q = box[(i + 1) % box.size()];
    const double hp = r.value(p), hq = r.value(q);
    if (hp >= 0) out.push_back(p);
    if ((hp >= 0) != (hq >= 0)) {
      const double t = hp / (hp - hq);
      out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    }
  }
  return out;
}

}  // namespace

Realizability::Realizability(const mission::Mission& m, int segments) : impl_(std::make_unique<Impl>()), mission_(m) {
  const auto& w = m.workspace;
  impl_->workspace = from_points({{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}});
  for (const Region& r : m.regions) {
    switch (r.shape) {
      case Region::Shape::Circle:
      case Region::Shape::Ellipse:
        // Inscribed: vertices on the ellipse. Circumscribed: the same polygon
        // scaled by 1/cos(π/n) in the ellipse's own coordinates, whose edges
        // are then tangent to it.
        impl_->inner.push_back(from_points(ellipse_points(r, segments, 1.0, 0.0)));
        impl_->outer.push_back(from_points(ellipse_points(r, segments, 1.0 / std::cos(kPi / segments), 0.0)));
        break;
      case Region::Shape::Box:
      case Region::Shape::Polygon:
        impl_->inner.push_back(from_points(r.vertices));
        impl_->outer.push_back(impl_->inner.back());
        break;
      case Region::Shape::HalfPlane: {
        const auto pts = clip_box(w, r);
        impl_->inner.push_back(pts.size() >= 3 ? from_points(pts) : Polygon());
        impl_->outer.push_back(impl_->inner.back());
        break;
      }
    }
  }
}

Realizability::~Realizability() = default;

bool Realizability::realizable(std::uint64_t inside, std::uint64_t outside) {
  if (inside & outside) return false;
  const auto key = std::make_pair(inside, outside);
  if (auto it = memo_.find(key); it != memo_.end()) return it->second;
  PolygonSet set(impl_->workspace);
  for (std::size_t r = 0; r < impl_->inner.size() && !set.is_empty(); ++r) {
    if (inside >> r & 1) {
      if (impl_->inner[r].size() < 3) {
        set.clear();
        break;
      }
      set.intersection(impl_->inner[r]);
    }
  }
  for (std::size_t r = 0; r < impl_->outer.size() && !set.is_empty(); ++r)
    if ((outside >> r & 1) && impl_->outer[r].size() >= 3) set.difference(impl_->outer[r]);
  const bool ok = !set.is_empty();
  memo_.emplace(key, ok);
  return ok;
}

std::optional<Vec2> Realizability::witness(std::uint64_t inside, std::uint64_t outside) {
  if (!realizable(inside, outside)) return std::nullopt;
  // The grid point with the largest margin (min over the literals' h, with
  // the sign that the literal asks for); exact h values, not approximations.
  const auto& w = mission_.workspace;
  constexpr int kGrid = 64;
  std::optional<Vec2> best;
  double best_margin = -1e300;
  for (int i = 0; i <= kGrid; ++i)
    for (int j = 0; j <= kGrid; ++j) {
      const Vec2 p{w.xmin + (w.xmax - w.xmin) * i / kGrid, w.ymin + (w.ymax - w.ymin) * j / kGrid};
      double margin = 1e300;
      for (std::size_t r = 0; r < mission_.regions.size(); ++r) {
        if (inside >> r & 1) margin = std::min(margin, mission_.regions[r].value(p));
        if (outside >> r & 1) margin = std::min(margin, -mission_.regions[r].value(p));
      }
      if (margin > best_margin) {
        best_margin = margin;
        best = p;
      }
    }
  return best;
}

std::pair<std::uint64_t, std::uint64_t> Realizability::agent_literals(automata::Cube c, int agent) const {
  std::uint64_t inside = 0, outside = 0;
  for (std::size_t i = 0; i < mission_.propositions.size(); ++i) {
    const auto& p = mission_.propositions[i];
    if (!p.is_region() || p.agent != agent) continue;
    if (c.pos >> i & 1) inside |= std::uint64_t{1} << p.region;
    if (c.neg >> i & 1) outside |= std::uint64_t{1} << p.region;
  }
  return {inside, outside};
}

bool Realizability::realizable(automata::Cube c) {
  for (std::size_t a = 0; a < mission_.agents.size(); ++a) {
    const auto [inside, outside] = agent_literals(c, static_cast<int>(a));
    if ((inside | outside) && !realizable(inside, outside)) return false;
  }
  return true;
}

}  // namespace ltl2cbf::geometry
