#include "ltl2cbf/resolve/limits.hpp"

#include <algorithm>
#include <cmath>

#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/barrier/region_barrier.hpp"
#include "ltl2cbf/support/number_text.hpp"

namespace ltl2cbf::mission {
namespace {

bool coordinate(double v) { return std::abs(v) <= kMaxCoordinate; }  // false for nan and inf
bool in(double v, double lo, double hi) { return v >= lo && v <= hi; }
std::string text(double v) { return short_text(v); }

}  // namespace

bool finite_with_gradient(const Expression& h, const std::vector<double>& x) {
  if (!std::isfinite(h.evaluate(x))) return false;
  for (std::size_t v = 0; v < x.size(); ++v)
    if (h.depends_on(static_cast<int>(v)) && !std::isfinite(h.derivative(static_cast<int>(v)).evaluate(x)))
      return false;
  return true;
}

std::string too_large_to_differentiate() {
  return "is too large to differentiate: its first and second derivatives would have more than " +
         std::to_string(kMaxDerivativeNodes) +
         " terms (the compiler bounds its curvature from them); write it with fewer products, quotients or roots";
}

double min_feature(const Workspace& w) { return kMinFeatureRatio * std::max(w.xmax - w.xmin, w.ymax - w.ymin); }

std::optional<MissionProblem> check_mission(const Mission& m) {
  const Workspace& w = m.workspace;
  if (!(coordinate(w.xmin) && coordinate(w.xmax) && coordinate(w.ymin) && coordinate(w.ymax)))
    return MissionProblem{"workspace", "bounds must be finite numbers within ±" + text(kMaxCoordinate) + " m"};
  if (!(w.xmax - w.xmin >= kMinWorkspace && w.ymax - w.ymin >= kMinWorkspace))
    return MissionProblem{"workspace", "each side must be at least " + text(kMinWorkspace) + " m"};
  const Parameters& p = m.params;
  const std::string rates = "must be in [" + text(kMinRate) + ", " + text(kMaxRate) + "]";
  if (!in(p.gamma, kMinRate, kMaxRate)) return MissionProblem{"parameters/gamma", rates};
  if (!in(p.alpha, kMinRate, kMaxRate)) return MissionProblem{"parameters/alpha", rates};
  if (!in(p.epsilon, 1e-300, kMaxEpsilon))
    return MissionProblem{"parameters/epsilon", "must be in (0, " + text(kMaxEpsilon) + "]"};
  if (!in(p.dt, kMinDt, kMaxDt))
    return MissionProblem{"parameters/dt", "must be in [" + text(kMinDt) + ", " + text(kMaxDt) + "]"};
  if (!(p.rho >= 0 && p.rho < 1)) return MissionProblem{"parameters/rho", "must be in [0, 1)"};
  const auto& u = p.uncertainty;
  if (!(u.position_error >= 0 && u.position_error <= kMaxMargin))
    return MissionProblem{"parameters/position_error", "must be in [0, " + text(kMaxMargin) + "] m"};
  if (!(u.heading_error >= 0 && u.heading_error <= kMaxHeadingError))
    return MissionProblem{"parameters/heading_error", "must be in [0, " + text(kMaxHeadingError) + "] rad"};
  if (!(u.delay >= 0 && u.delay <= kMaxDelay))
    return MissionProblem{"parameters/delay", "must be in [0, " + text(kMaxDelay) + "] s"};
  if (!(u.disturbance >= 0 && u.disturbance <= kMaxRate))
    return MissionProblem{"parameters/disturbance", "must be in [0, " + text(kMaxRate) + "] m/s"};
  const double small = min_feature(w);
  for (std::size_t i = 0; i < m.agents.size(); ++i) {
    const Agent& a = m.agents[i];
    const std::string at = "agents/" + std::to_string(i);
    if (!w.contains(a.start)) return MissionProblem{at + "/start", "the start is outside the workspace"};
    if (!coordinate(a.heading)) return MissionProblem{at + "/heading", "must be a finite angle"};
    if (a.max_speed && !in(*a.max_speed, kMinSpeed, kMaxSpeed))
      return MissionProblem{at + "/max_speed", "must be in [" + text(kMinSpeed) + ", " + text(kMaxSpeed) + "] m/s"};
    if (a.dynamics == Dynamics::Unicycle && !in(a.projection_distance, kMinProjection, kMaxProjection))
      return MissionProblem{at + "/projection_distance",
                            "must be in [" + text(kMinProjection) + ", " + text(kMaxProjection) + "] m"};
  }
  for (std::size_t i = 0; i < m.regions.size(); ++i) {
    const Region& r = m.regions[i];
    const std::string at = "regions/" + std::to_string(i);
    switch (r.shape) {
      case Region::Shape::Circle:
      case Region::Shape::Ellipse: {
        if (!(coordinate(r.center.x) && coordinate(r.center.y)))
          return MissionProblem{at + "/center", "must be finite"};
        for (double v : r.P)
          if (!std::isfinite(v)) return MissionProblem{at + "/P", "must be finite"};
        if (r.P[1] != r.P[2]) return MissionProblem{at + "/P", "must be symmetric"};
        const Eigenvalues e = eigenvalues(r.P);
        if (!(e.smallest > 0)) return MissionProblem{at + "/P", "must be positive definite"};
        if (!(1 / std::sqrt(e.largest) >= small))
          return MissionProblem{at + "/P",
                                "its smallest semi-axis is below " + text(small) + " (1e-6 of the workspace)"};
        break;
      }
      case Region::Shape::Box:
      case Region::Shape::Polygon: {
        const std::size_t n = r.vertices.size();
        if (n < 3) return MissionProblem{at + "/vertices", "a polygon needs 3 vertices"};
        for (std::size_t k = 0; k < n; ++k) {
          const Vec2 a = r.vertices[k], b = r.vertices[(k + 1) % n], c = r.vertices[(k + 2) % n];
          if (!(coordinate(a.x) && coordinate(a.y))) return MissionProblem{at + "/vertices", "must be finite"};
          if (!(std::hypot(b.x - a.x, b.y - a.y) >= small))
            return MissionProblem{at + "/vertices", "an edge is shorter than " + text(small)};
          if (!((b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x) > 0))
            return MissionProblem{at + "/vertices", "not strictly convex and counter-clockwise"};
        }
        break;
      }
      case Region::Shape::HalfPlane:
        if (!(coordinate(r.normal.x) && coordinate(r.normal.y) && coordinate(r.offset)))
          return MissionProblem{at, "the normal and offset must be finite"};
        if (std::abs(std::hypot(r.normal.x, r.normal.y) - 1) > 1e-9)
          return MissionProblem{at + "/normal", "must be a unit vector"};
        if (!(barrier::bounds(r, w).max > 0)) return MissionProblem{at, "the half-plane does not meet the workspace"};
        continue;
    }
    // Inside the workspace: the bounding box (half-widths sqrt of P⁻¹'s diagonal for ellipses).
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    if (r.shape == Region::Shape::Circle || r.shape == Region::Shape::Ellipse) {
      const double det = r.P[0] * r.P[3] - r.P[1] * r.P[2];
      const double hx = std::sqrt(r.P[3] / det), hy = std::sqrt(r.P[0] / det);
      x0 = r.center.x - hx, x1 = r.center.x + hx, y0 = r.center.y - hy, y1 = r.center.y + hy;
    } else {
      x0 = x1 = r.vertices[0].x, y0 = y1 = r.vertices[0].y;
      for (const Vec2 q : r.vertices)
        x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
    }
    if (!(x0 >= w.xmin && x1 <= w.xmax && y0 >= w.ymin && y1 <= w.ymax))
      return MissionProblem{at, "the region extends outside the workspace"};
  }
  const std::vector<double> x0 = barrier::start_state(m);
  for (std::size_t i = 0; i < m.constraints.size(); ++i) {
    if (!m.constraints[i].h.derivatives_within(kMaxDerivativeNodes))
      return MissionProblem{"constraints/" + std::to_string(i), "the constraint " + too_large_to_differentiate()};
    if (!finite_with_gradient(m.constraints[i].h, x0))
      return MissionProblem{"constraints/" + std::to_string(i),
                            "the constraint or its gradient is not finite at the agents' start positions"};
  }
  return std::nullopt;
}

}  // namespace ltl2cbf::mission
