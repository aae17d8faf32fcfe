// Everything about a region's barrier function h_r in one place: its value
// and gradient, its bounds on the workspace (Theorem 1 needs bounded goal
// functions), the inner and outer polygons that realizability reasons with,
// the outline figures draw, and the generated C++ the runtime runs.
//
// h by shape (the region is {p : h(p) ≥ 0}):
//   circle, ellipse   1 − (p − c)ᵀ P (p − c)             (the paper's form; P symmetric positive definite)
//   box, polygon      the smallest signed distance to an edge's line, positive inside (concave, piecewise affine)
//   halfplane         offset − n·p with ‖n‖ = 1
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "ltl2cbf/mission/mission.hpp"

namespace ltl2cbf::barrier {

using mission::Region;
using mission::Vec2;
using mission::Workspace;

/// h_r(p).
double value(const Region& region, Vec2 p);
/// ∇h_r(p). For boxes and polygons, the inward normal of the edge whose
/// margin is smallest at p (the lowest-numbered on ties): a supergradient.
Vec2 gradient(const Region& region, Vec2 p);

/// The range of h_r over the workspace box: `min` is exact (h is concave, so
/// its minimum is at a corner); `max` is exact for circles, ellipses, boxes and
/// half-planes, and for polygons the maximum of a concave function found by
/// nested ternary search, rounded up by 1e-9 of the workspace's size.
/// Precondition: the region lies inside the workspace (checked by the resolver)
/// except for half-planes.
struct Bounds {
  double min = 0, max = 0;
};
Bounds bounds(const Region& region, const Workspace& workspace);

/// A convex polygon (counter-clockwise) inside the region: vertices on the
/// curve for circles and ellipses; the region itself for boxes and polygons;
/// the half-plane clipped to the workspace (empty when they do not meet).
std::vector<Vec2> inner_polygon(const Region& region, const Workspace& workspace, int segments);
/// A convex polygon (counter-clockwise) containing the region's part of the
/// workspace: for circles and ellipses the inscribed polygon scaled by
/// 1/cos(π/segments), whose edges are tangent to the curve; otherwise the
/// inner polygon.
std::vector<Vec2> outer_polygon(const Region& region, const Workspace& workspace, int segments);
/// The boundary to draw (counter-clockwise), clipped to the workspace for half-planes.
std::vector<Vec2> outline(const Region& region, const Workspace& workspace);

/// The C++17 functions `double h_<id>(const double* p)` and
/// `void grad_h_<id>(const double* p, double* g)` over one agent's point p,
/// numbers printed to round-trip exactly; `id` is a C++ identifier.
void emit_cpp(std::ostream& out, const Region& region, const std::string& id);

}  // namespace ltl2cbf::barrier
