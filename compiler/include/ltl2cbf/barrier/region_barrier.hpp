// Everything about a region's barrier function h_r in one place: its value,
// gradient and sampled-data margin (computed by the runtime's
// ltl2cbf_rt/region_barrier.hpp, the one implementation that host and
// generated plans share), its bounds on the workspace (Theorem 1 needs bounded
// goal functions), the inner and outer polygons that realizability reasons
// with, the outline figures draw, and the generated code's data.
//
// h by shape (the region is {p : h(p) ≥ 0}):
//   circle, ellipse   distance formulation (default): b·(1 − ‖p − c‖_P), ‖y‖_P = √(yᵀPy), b the smallest
//                     semi-axis: concave, 1-Lipschitz, in metres; exact signed distance for circles.
//                     paper formulation: 1 − (p − c)ᵀ P (p − c)   (P symmetric positive definite)
//   box, polygon      the smallest signed distance to an edge's line, positive inside (concave, piecewise affine)
//   halfplane         offset − n·p with ‖n‖ = 1
// In the distance formulation every h is 1-Lipschitz, so |h(p)| is at most
// the distance from p to the region's edge: a margin in h is a margin in metres.
#pragma once

#include <iosfwd>
#include <optional>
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

/// The level of h that lies `depth` metres inside the region (outside when
/// depth < 0) in the sense used for margins: every point with h ≥ level is at
/// least `depth` inside (depth ≥ 0), and every point with h ≤ level is at least
/// −depth outside (depth < 0). Distance-formulation and polygonal h: depth
/// itself; paper ellipses: 1 − (1 − depth/b)² (b the smallest semi-axis;
/// −inf when depth ≥ b).
double level_at_depth(const Region& region, double depth);
/// A region of the same kind whose set {h ≥ 0} is {p : h_r(p) ≥ level}, or
/// nothing when that set is empty (a shrunk polygon or ellipse that vanishes).
/// Ellipses scale about their centre; polygon and half-plane edges move
/// along their normals.
std::optional<Region> level_set(const Region& region, double level);

/// The sampled-data margin c ≥ 0 of the literal "h ≥ 0 stays true" (`inside`)
/// or "h stays below a level" (`!inside`, the function −h, convex for every
/// shape) at p for any displacement |Δ| ≤ reach: either
/// h(p + Δ) ≥ h(p) + ∇h(p)·Δ − c for every such Δ, or h(p + Δ) > 0 for every
/// such Δ (sign(−h) likewise). Concave h need the curvature: ellipses ½·‖∇²h‖·reach²
/// (bounded along the segment), polygons the jump between the active edge's
/// normal and a nearby edge's; convex −h and half-planes need none.
double sampled_margin(const Region& region, bool inside, Vec2 p, double reach);
/// A lower bound of ‖∇h‖ outside the region (where reach rows act): b/a for
/// distance ellipses, 2√λmin(P) for paper ellipses, 1 for polygons and half-planes.
double min_gradient_norm(const Region& region);
/// The Euclidean distance from p to the region (0 inside), for checking bodies.
double distance(const Region& region, Vec2 p);
/// A cheap lower bound of distance(): b·(‖p − c‖_P − 1) for ellipses (the
/// region grown by b·(s − 1) lies inside the ellipse scaled by s), −h otherwise.
double distance_lower_bound(const Region& region, Vec2 p);

/// The region as constexpr data in a scalar T (`kRegion<id><T>`, numbers
/// printed to round-trip exactly) and the C++17 templates `T h_<id>(const T* p)`,
/// `void grad_h_<id>(const T* p, T* g)` and `T margin_h_<id>(bool inside,
/// const T* p, T reach)` over one agent's point p, which call the runtime's
/// functions (ltl2cbf_rt/region_barrier.hpp) that value(), gradient() and
/// sampled_margin() call on the host; `id` is a C++ identifier.
void emit_cpp(std::ostream& out, const Region& region, const std::string& id);

}  // namespace ltl2cbf::barrier
