#include "ltl2cbf/barrier/region_barrier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "ltl2cbf/mission/eigenvalues.hpp"
#include "ltl2cbf/support/number_text.hpp"
#include "ltl2cbf_rt/region_barrier.hpp"

namespace ltl2cbf::barrier {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Shape = Region::Shape;
using mission::Formulation;

bool is_ellipse(const Region& r) { return r.shape == Shape::Circle || r.shape == Shape::Ellipse; }
/// The smallest semi-axis b = 1/√λmax(P).
double minor_axis(const Region& r) { return 1 / std::sqrt(mission::eigenvalues(r.P).largest); }

// The region as the runtime's data (ltl2cbf_rt/region_barrier.hpp), whose
// functions are h, ∇h and the margins for the host and for generated plans.
// `axes`: with minor and largest (not needed by the paper's h and ∇h).
rt::EllipseRegion<double> ellipse_of(const Region& r, bool axes = true) {
  const double largest = axes ? mission::eigenvalues(r.P).largest : 0;
  return {r.center.x, r.center.y, r.P[0], r.P[1], r.P[2], r.P[3], axes ? 1 / std::sqrt(largest) : 0, largest};
}
rt::PolygonRegion<Vec2> polygon_of(const Region& r) { return {r.vertices.data(), r.vertices.size()}; }
rt::HalfPlaneRegion<double> half_plane_of(const Region& r) { return {r.normal.x, r.normal.y, r.offset}; }
bool distance_form(const Region& r) { return r.formulation == Formulation::Distance; }

std::vector<Vec2> corners(const Workspace& w) {
  return {{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}};
}

/// Points c + L u_k with L Lᵀ = P⁻¹ (Cholesky), u_k on the circle of radius `scale`.
std::vector<Vec2> ellipse_points(const Region& r, int n, double scale) {
  const double det = r.P[0] * r.P[3] - r.P[1] * r.P[2];
  const double a = r.P[3] / det, b = -r.P[1] / det, d = r.P[0] / det;
  const double l11 = std::sqrt(a), l21 = b / l11, l22 = std::sqrt(d - l21 * l21);
  std::vector<Vec2> pts;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * kPi * k / n;
    const double ux = scale * std::cos(t), uy = scale * std::sin(t);
    pts.push_back({r.center.x + l11 * ux, r.center.y + l21 * ux + l22 * uy});
  }
  return pts;
}

/// The workspace box clipped to {h ≥ 0} of a half-plane (Sutherland–Hodgman on one edge).
std::vector<Vec2> clip_workspace(const Region& r, const Workspace& w) {
  const std::vector<Vec2> box = corners(w);
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < box.size(); ++i) {
    const Vec2 p = box[i], q = box[(i + 1) % box.size()];
    const double hp = value(r, p), hq = value(r, q);
    if (hp >= 0) out.push_back(p);
    if ((hp >= 0) != (hq >= 0)) {
      const double t = hp / (hp - hq);
      out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    }
  }
  return out;
}

/// Maximum of a concave f over [lo, hi] by ternary search (to the doubles' resolution).
template <class F>
double ternary_max(F f, double lo, double hi) {
  for (int k = 0; k < 200 && hi - lo > 1e-15 * (std::abs(lo) + std::abs(hi) + 1e-300); ++k) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (f(m1) < f(m2))
      lo = m1;
    else
      hi = m2;
  }
  return std::max({f(lo), f(hi), f(0.5 * (lo + hi))});
}

}  // namespace

double value(const Region& r, Vec2 p) {
  const double at[2] = {p.x, p.y};
  switch (r.shape) {
    case Shape::Circle:
    case Shape::Ellipse:
      return distance_form(r) ? rt::distance_ellipse_value(ellipse_of(r), at)
                              : rt::paper_ellipse_value(ellipse_of(r, false), at);
    case Shape::Box:
    case Shape::Polygon: return rt::polygon_value(polygon_of(r), at);
    case Shape::HalfPlane: return rt::half_plane_value(half_plane_of(r), at);
  }
  return 0;
}

Vec2 gradient(const Region& r, Vec2 p) {
  const double at[2] = {p.x, p.y};
  double g[2] = {0, 0};
  switch (r.shape) {
    case Shape::Circle:
    case Shape::Ellipse:
      if (distance_form(r))
        rt::distance_ellipse_gradient(ellipse_of(r), at, g);
      else
        rt::paper_ellipse_gradient(ellipse_of(r, false), at, g);
      break;
    case Shape::Box:
    case Shape::Polygon: rt::polygon_gradient(polygon_of(r), at, g); break;
    case Shape::HalfPlane: rt::half_plane_gradient(half_plane_of(r), at, g); break;
  }
  return {g[0], g[1]};
}

Bounds bounds(const Region& r, const Workspace& w) {
  Bounds b;
  b.min = std::numeric_limits<double>::infinity();
  b.max = -std::numeric_limits<double>::infinity();
  for (Vec2 c : corners(w)) {
    b.min = std::min(b.min, value(r, c));
    b.max = std::max(b.max, value(r, c));  // exact for half-planes (affine)
  }
  switch (r.shape) {
    case Shape::Circle:
    case Shape::Ellipse: b.max = r.formulation == Formulation::Distance ? minor_axis(r) : 1.0; break;  // at the centre
    case Shape::Box: {
      const double width = r.vertices[1].x - r.vertices[0].x, height = r.vertices[2].y - r.vertices[1].y;
      b.max = 0.5 * std::min(width, height);
      break;
    }
    case Shape::Polygon: {
      // max_x max_y min_e margin_e: a partial maximum of a concave function is concave.
      auto best_y = [&](double x) { return ternary_max([&](double y) { return value(r, {x, y}); }, w.ymin, w.ymax); };
      const double found = ternary_max(best_y, w.xmin, w.xmax);
      b.max = found + 1e-9 * std::max(w.xmax - w.xmin, w.ymax - w.ymin);
      break;
    }
    case Shape::HalfPlane: break;
  }
  return b;
}

std::vector<Vec2> inner_polygon(const Region& r, const Workspace& w, int segments) {
  switch (r.shape) {
    case Shape::Circle:
    case Shape::Ellipse: return ellipse_points(r, segments, 1.0);
    case Shape::Box:
    case Shape::Polygon: return r.vertices;
    case Shape::HalfPlane: {
      auto pts = clip_workspace(r, w);
      if (pts.size() < 3) pts.clear();
      return pts;
    }
  }
  return {};
}

std::vector<Vec2> outer_polygon(const Region& r, const Workspace& w, int segments) {
  if (r.shape == Shape::Circle || r.shape == Shape::Ellipse)
    return ellipse_points(r, segments, 1.0 / std::cos(kPi / segments));
  return inner_polygon(r, w, segments);
}

std::vector<Vec2> outline(const Region& r, const Workspace& w) {
  if (r.shape == Shape::HalfPlane) return clip_workspace(r, w);
  return inner_polygon(r, w, 128);
}

double level_at_depth(const Region& r, double depth) {
  if (!is_ellipse(r) || r.formulation == Formulation::Distance) return depth;
  // {1 − q² ≥ L} is the ellipse scaled by √(1 − L); the scaled ellipse lies
  // (s − 1)·b outside (or (1 − s)·b inside) the region, b the minor semi-axis.
  const double s = 1 - depth / minor_axis(r);
  return s <= 0 ? -std::numeric_limits<double>::infinity() : 1 - s * s;
}

namespace {

/// Sutherland–Hodgman: the part of convex `poly` where a·p ≤ c.
std::vector<Vec2> clip(const std::vector<Vec2>& poly, Vec2 a, double c) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 p = poly[i], q = poly[(i + 1) % poly.size()];
    const double fp = c - (a.x * p.x + a.y * p.y), fq = c - (a.x * q.x + a.y * q.y);
    if (fp >= 0) out.push_back(p);
    if ((fp >= 0) != (fq >= 0)) {
      const double t = fp / (fp - fq);
      out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    }
  }
  return out;
}

double area(const std::vector<Vec2>& poly) {
  double a = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 p = poly[i], q = poly[(i + 1) % poly.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

}  // namespace

std::optional<Region> level_set(const Region& r, double level) {
  Region out = r;
  switch (r.shape) {
    case Shape::Circle:
    case Shape::Ellipse: {
      // Distance: q ≤ 1 − L/b; paper: q² ≤ 1 − L. P scales by 1/s².
      const double s2 = r.formulation == Formulation::Distance ? std::pow(1 - level / minor_axis(r), 2) : 1 - level;
      if (!(s2 > 0) || (r.formulation == Formulation::Distance && !(1 - level / minor_axis(r) > 0)))
        return std::nullopt;
      for (double& v : out.P) v /= s2;
      const double s = std::sqrt(s2);
      out.radius *= s;
      out.axes = {r.axes[0] * s, r.axes[1] * s};
      return out;
    }
    case Shape::Box:
    case Shape::Polygon: {
      // Each edge's line moved `level` along its inward normal: the
      // intersection of the moved half-planes, clipped from a bounding box.
      double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
      for (Vec2 v : r.vertices)
        x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
      const double pad = std::abs(level) + (x1 - x0) + (y1 - y0);
      std::vector<Vec2> poly{{x0 - pad, y0 - pad}, {x1 + pad, y0 - pad}, {x1 + pad, y1 + pad}, {x0 - pad, y1 + pad}};
      for (std::size_t e = 0; e < r.vertices.size() && poly.size() >= 3; ++e) {
        const double origin[2] = {0, 0};
        double n[2];
        const double m0 = rt::polygon_edge_margin(polygon_of(r), e, origin, n);  // margin_e(p) = n·p + m0 ≥ level
        poly = clip(poly, {-n[0], -n[1]}, m0 - level);
      }
      // Drop repeated vertices (edges that vanished).
      std::vector<Vec2> clean;
      const double tol = 1e-12 * (pad + 1);
      for (Vec2 v : poly)
        if (clean.empty() || std::hypot(v.x - clean.back().x, v.y - clean.back().y) > tol) clean.push_back(v);
      while (clean.size() > 1 && std::hypot(clean.front().x - clean.back().x, clean.front().y - clean.back().y) <= tol)
        clean.pop_back();
      if (clean.size() < 3 || !(area(clean) > tol * tol)) return std::nullopt;
      if (r.shape == Shape::Box && clean.size() != 4) out.shape = Shape::Polygon;
      out.vertices = clean;
      return out;
    }
    case Shape::HalfPlane: out.offset = r.offset - level; return out;
  }
  return std::nullopt;
}

double sampled_margin(const Region& r, bool inside, Vec2 p, double reach) {
  const double at[2] = {p.x, p.y};
  switch (r.shape) {
    case Shape::Circle:
    case Shape::Ellipse:
      return distance_form(r) ? rt::distance_ellipse_margin(ellipse_of(r), inside, at, reach)
                              : rt::paper_ellipse_margin(ellipse_of(r), inside, at, reach);
    case Shape::Box:
    case Shape::Polygon: return rt::polygon_margin(polygon_of(r), inside, at, reach);
    case Shape::HalfPlane: return rt::half_plane_margin(half_plane_of(r), inside, at, reach);
  }
  return 0;
}

double min_gradient_norm(const Region& r) {
  if (!is_ellipse(r)) return 1;
  const auto [lo, hi] = mission::eigenvalues(r.P);
  return r.formulation == Formulation::Distance ? std::sqrt(lo / hi) : 2 * std::sqrt(lo);
}

double distance_lower_bound(const Region& r, Vec2 p) {
  const double at[2] = {p.x, p.y};
  if (is_ellipse(r)) return std::max(0.0, minor_axis(r) * (rt::ellipse_norm(ellipse_of(r, false), at) - 1));
  return std::max(0.0, -value(r, p));
}

double distance(const Region& r, Vec2 p) {
  if (value(r, p) >= 0) return 0;
  switch (r.shape) {
    case Shape::Circle:
    case Shape::Ellipse: {
      // The nearest boundary point c + L(cos t, sin t): a dense scan, then a
      // golden-section refinement around the best sample.
      const std::vector<Vec2> unit = ellipse_points(r, 4, 1.0);  // c + L e_x, c + L e_y, ...
      const Vec2 lx{unit[0].x - r.center.x, unit[0].y - r.center.y}, ly{unit[1].x - r.center.x, unit[1].y - r.center.y};
      auto dist = [&](double t) {
        const double x = r.center.x + lx.x * std::cos(t) + ly.x * std::sin(t);
        const double y = r.center.y + lx.y * std::cos(t) + ly.y * std::sin(t);
        return std::hypot(p.x - x, p.y - y);
      };
      constexpr int kScan = 2048;
      int best = 0;
      for (int k = 1; k < kScan; ++k)
        if (dist(2 * kPi * k / kScan) < dist(2 * kPi * best / kScan)) best = k;
      double lo = 2 * kPi * (best - 1) / kScan, hi = 2 * kPi * (best + 1) / kScan;
      for (int k = 0; k < 100; ++k) {
        const double m1 = lo + (hi - lo) * 0.381966, m2 = hi - (hi - lo) * 0.381966;
        if (dist(m1) < dist(m2))
          hi = m2;
        else
          lo = m1;
      }
      return std::min(dist(0.5 * (lo + hi)), dist(2 * kPi * best / kScan));
    }
    case Shape::Box:
    case Shape::Polygon: {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t e = 0; e < r.vertices.size(); ++e) {
        const Vec2 a = r.vertices[e], b = r.vertices[(e + 1) % r.vertices.size()];
        const double ex = b.x - a.x, ey = b.y - a.y;
        const double t = std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
        best = std::min(best, std::hypot(p.x - a.x - t * ex, p.y - a.y - t * ey));
      }
      return best;
    }
    case Shape::HalfPlane: return -value(r, p);
  }
  return 0;
}

void emit_cpp(std::ostream& out, const Region& r, const std::string& n) {
  // Data in the scalar T (double on hosts, float on single-precision FPUs:
  // every constant is a T, so a float build never touches double), and the
  // runtime's functions over it: the host's h, ∇h and margins, specialised
  // by the compiler on the constants.
  const auto num = [](double v) { return "T(" + cpp_literal(v) + ")"; };
  const std::string tmpl = "template <class T>\n", data = "kRegion" + n + "<T>";
  std::string kind;
  switch (r.shape) {
    case Shape::Circle:
    case Shape::Ellipse: {
      const rt::EllipseRegion<double> e = ellipse_of(r);
      kind = distance_form(r) ? "distance_ellipse" : "paper_ellipse";
      out << "/// Region " << r.name << ": "
          << (distance_form(r) ? "h = b (1 - sqrt((p - c)' P (p - c))), b = " + short_text(e.minor) + " m (1-Lipschitz)"
                               : std::string("h = 1 - (p - c)' P (p - c)"))
          << ".\n"
          << tmpl << "inline constexpr ltl2cbf::rt::EllipseRegion<T> kRegion" << n << "{" << num(e.cx) << ", "
          << num(e.cy) << ", " << num(e.p00) << ", " << num(e.p01) << ", " << num(e.p10) << ", " << num(e.p11) << ", "
          << num(e.minor) << ", " << num(e.largest) << "};\n";
      break;
    }
    case Shape::Box:
    case Shape::Polygon: {
      kind = "polygon";
      out << "/// Region " << r.name << ": h = the smallest signed distance to an edge (positive inside).\n"
          << tmpl << "inline constexpr ltl2cbf::rt::Vertex<T> kVertices" << n << "[] = {";
      for (std::size_t i = 0; i < r.vertices.size(); ++i)
        out << (i ? ", " : "") << "{" << num(r.vertices[i].x) << ", " << num(r.vertices[i].y) << "}";
      out << "};\n"
          << tmpl << "inline constexpr ltl2cbf::rt::PolygonRegion<ltl2cbf::rt::Vertex<T>> kRegion" << n << "{kVertices"
          << n << "<T>, " << r.vertices.size() << "};\n";
      break;
    }
    case Shape::HalfPlane:
      kind = "half_plane";
      out << "/// Region " << r.name << ": h = offset - n . p.\n"
          << tmpl << "inline constexpr ltl2cbf::rt::HalfPlaneRegion<T> kRegion" << n << "{" << num(r.normal.x) << ", "
          << num(r.normal.y) << ", " << num(r.offset) << "};\n";
      break;
  }
  out << tmpl << "inline T h_" << n << "(const T* p) { return ltl2cbf::rt::" << kind << "_value(" << data << ", p); }\n"
      << tmpl << "inline void grad_h_" << n << "(const T* p, T* g) { ltl2cbf::rt::" << kind << "_gradient(" << data
      << ", p, g); }\n"
      << tmpl << "inline T margin_h_" << n << "(bool inside, const T* p, T reach) {\n  return ltl2cbf::rt::" << kind
      << "_margin(" << data << ", inside, p, reach);\n}\n\n";
}

}  // namespace ltl2cbf::barrier
