#include "ltl2cbf/barrier/region_barrier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "ltl2cbf/mission/eigenvalues.hpp"
#include "ltl2cbf/support/number_text.hpp"

namespace ltl2cbf::barrier {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Shape = Region::Shape;
using mission::Formulation;

bool is_ellipse(const Region& r) { return r.shape == Shape::Circle || r.shape == Shape::Ellipse; }
/// ‖y‖_P = √(yᵀPy) for y = p − c.
double ellipse_norm(const Region& r, Vec2 p) {
  const double dx = p.x - r.center.x, dy = p.y - r.center.y;
  return std::sqrt(std::max(0.0, dx * (r.P[0] * dx + r.P[1] * dy) + dy * (r.P[2] * dx + r.P[3] * dy)));
}
/// The smallest semi-axis b = 1/√λmax(P).
double minor_axis(const Region& r) { return 1 / std::sqrt(mission::eigenvalues(r.P).largest); }

/// Edge e's signed distance at p, positive on the inner (left) side of a
/// counter-clockwise polygon, and its inward unit normal.
double edge_margin(const Region& r, std::size_t e, Vec2 p, Vec2* normal = nullptr) {
  const Vec2 a = r.vertices[e], b = r.vertices[(e + 1) % r.vertices.size()];
  const double ex = b.x - a.x, ey = b.y - a.y, len = std::hypot(ex, ey);
  if (normal) *normal = {-ey / len, ex / len};
  return (ex * (p.y - a.y) - ey * (p.x - a.x)) / len;
}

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
    if (f(m1) < f(m2)) lo = m1;
    else hi = m2;
  }
  return std::max({f(lo), f(hi), f(0.5 * (lo + hi))});
}

}  // namespace

double value(const Region& r, Vec2 p) {
  switch (r.shape) {
    case Shape::Circle:
    case Shape::Ellipse: {
      if (r.formulation == Formulation::Distance) return minor_axis(r) * (1 - ellipse_norm(r, p));
      const double dx = p.x - r.center.x, dy = p.y - r.center.y;
      return 1 - (dx * (r.P[0] * dx + r.P[1] * dy) + dy * (r.P[2] * dx + r.P[3] * dy));
    }
    case Shape::Box:
    case Shape::Polygon: {
      double h = std::numeric_limits<double>::infinity();
      for (std::size_t e = 0; e < r.vertices.size(); ++e) h = std::min(h, edge_margin(r, e, p));
      return h;
    }
    case Shape::HalfPlane: return r.offset - (r.normal.x * p.x + r.normal.y * p.y);
  }
  return 0;
}

Vec2 gradient(const Region& r, Vec2 p) {
  switch (r.shape) {
    case Shape::Circle:
    case Shape::Ellipse: {
      const double dx = p.x - r.center.x, dy = p.y - r.center.y;
      if (r.formulation == Formulation::Distance) {
        // −b·Py/‖y‖_P; the cone's tip (the centre) gets 0.
        const double q = ellipse_norm(r, p);
        if (!(q > 0)) return {0, 0};
        const double k = -minor_axis(r) / q;
        return {k * (r.P[0] * dx + r.P[1] * dy), k * (r.P[2] * dx + r.P[3] * dy)};
      }
      return {-(2 * r.P[0] * dx + (r.P[1] + r.P[2]) * dy), -((r.P[1] + r.P[2]) * dx + 2 * r.P[3] * dy)};
    }
    case Shape::Box:
    case Shape::Polygon: {
      double best = std::numeric_limits<double>::infinity();
      Vec2 g{0, 0};
      for (std::size_t e = 0; e < r.vertices.size(); ++e) {
        Vec2 n;
        const double h = edge_margin(r, e, p, &n);
        if (h < best) {
          best = h;
          g = n;
        }
      }
      return g;
    }
    case Shape::HalfPlane: return {-r.normal.x, -r.normal.y};
  }
  return {0, 0};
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
      auto best_y = [&](double x) {
        return ternary_max([&](double y) { return value(r, {x, y}); }, w.ymin, w.ymax);
      };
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
      if (!(s2 > 0) || (r.formulation == Formulation::Distance && !(1 - level / minor_axis(r) > 0))) return std::nullopt;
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
      for (Vec2 v : r.vertices) x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
      const double pad = std::abs(level) + (x1 - x0) + (y1 - y0);
      std::vector<Vec2> poly{{x0 - pad, y0 - pad}, {x1 + pad, y0 - pad}, {x1 + pad, y1 + pad}, {x0 - pad, y1 + pad}};
      for (std::size_t e = 0; e < r.vertices.size() && poly.size() >= 3; ++e) {
        Vec2 n;
        const double m0 = edge_margin(r, e, {0, 0}, &n);  // margin_e(p) = n·p + m0 ≥ level
        poly = clip(poly, {-n.x, -n.y}, m0 - level);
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
  // −h is convex for every shape (and h affine for half-planes): the tangent
  // bounds it from below, no margin.
  if (!inside || r.shape == Shape::HalfPlane || !(reach > 0)) return 0;
  if (is_ellipse(r)) {
    if (r.formulation == Formulation::Paper) return mission::eigenvalues(r.P).largest * reach * reach;  // ½·‖2P‖·reach²
    const double b = minor_axis(r), h = value(r, p);
    if (h > reach) return 0;  // 1-Lipschitz: h stays positive
    // ‖∇²h‖ ≤ 1/(b·q) and q ≥ q(p) − reach/b along the segment.
    const double q_min = 1 - (h + reach) / b;
    return q_min > 0 ? std::min(2 * reach, 0.5 * reach * reach / (b * q_min)) : 2 * reach;
  }
  // Polygons: h(p+Δ) = min_e (d_e + n_e·Δ) ≥ d* + n*·Δ − max_e (|n_e − n*|·reach − (d_e − d*)).
  std::vector<double> d(r.vertices.size());
  std::vector<Vec2> n(r.vertices.size());
  std::size_t best = 0;
  for (std::size_t e = 0; e < r.vertices.size(); ++e) {
    d[e] = edge_margin(r, e, p, &n[e]);
    if (d[e] < d[best]) best = e;
  }
  if (d[best] > reach) return 0;
  double c = 0;
  for (std::size_t e = 0; e < d.size(); ++e)
    c = std::max(c, std::hypot(n[e].x - n[best].x, n[e].y - n[best].y) * reach - (d[e] - d[best]));
  return c;
}

double min_gradient_norm(const Region& r) {
  if (!is_ellipse(r)) return 1;
  const auto [lo, hi] = mission::eigenvalues(r.P);
  return r.formulation == Formulation::Distance ? std::sqrt(lo / hi) : 2 * std::sqrt(lo);
}

double distance_lower_bound(const Region& r, Vec2 p) {
  if (is_ellipse(r)) return std::max(0.0, minor_axis(r) * (ellipse_norm(r, p) - 1));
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
        if (dist(m1) < dist(m2)) hi = m2;
        else lo = m1;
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
  // Templates on the scalar T (double on hosts, float on single-precision
  // FPUs): every constant is a T, so a float build never touches double.
  const auto num = [](double v) { return "T(" + cpp_literal(v) + ")"; };
  const auto minus = [&](double v) { return v < 0 ? " + " + num(-v) : " - " + num(v); };
  const std::string tmpl = "template <class T>\n";
  switch (r.shape) {
    case Shape::Circle:
    case Shape::Ellipse: {
      const double a = r.P[0], b = 0.5 * (r.P[1] + r.P[2]), d = r.P[3];
      const std::string delta = "  const T dx = p[0]" + minus(r.center.x) + ", dy = p[1]" + minus(r.center.y) + ";\n";
      const bool cross = b != 0;
      const std::string quadratic =
          num(a) + " * dx * dx + " + (cross ? num(2 * b) + " * dx * dy + " : "") + num(d) + " * dy * dy";
      if (r.formulation == Formulation::Distance) {
        const double minor = minor_axis(r);
        out << "/// Region " << r.name << ": h = b (1 - sqrt((p - c)' P (p - c))), b = " << short_text(minor)
            << " m (1-Lipschitz).\n";
        out << tmpl << "inline T h_" << n << "(const T* p) {\n" << delta << "  return " << num(minor)
            << " * (T(1.0) - std::sqrt(" << quadratic << "));\n}\n";
        out << tmpl << "inline void grad_h_" << n << "(const T* p, T* g) {\n" << delta
            << "  const T q = std::sqrt(" << quadratic << ");\n"
            << "  if (!(q > T(0.0))) {\n    g[0] = g[1] = T(0.0);\n    return;\n  }\n"
            << "  const T k = " << num(-minor) << " / q;\n"
            << "  g[0] = k * (" << num(a) << " * dx" << (cross ? " + " + num(b) + " * dy" : "") << ");\n"
            << "  g[1] = k * (" << (cross ? num(b) + " * dx + " : "") << num(d) << " * dy);\n}\n";
        out << tmpl << "inline T margin_h_" << n << "(bool inside, const T* p, T reach) {\n"
            << "  if (!inside || !(reach > T(0.0))) return T(0.0);\n"
            << "  const T h = h_" << n << "(p);\n  if (h > reach) return T(0.0);\n"
            << "  const T q_min = T(1.0) - (h + reach) / " << num(minor) << ";\n"
            << "  if (!(q_min > T(0.0))) return T(2.0) * reach;\n"
            << "  const T c = T(0.5) * reach * reach / (" << num(minor) << " * q_min);\n"
            << "  return c < T(2.0) * reach ? c : T(2.0) * reach;\n}\n\n";
        break;
      }
      out << "/// Region " << r.name << ": h = 1 - (p - c)' P (p - c).\n";
      out << tmpl << "inline T h_" << n << "(const T* p) {\n" << delta << "  return T(1.0) - (" << num(a)
          << " * dx * dx + " << (cross ? num(2 * b) + " * dx * dy + " : "") << num(d) << " * dy * dy);\n}\n";
      out << tmpl << "inline void grad_h_" << n << "(const T* p, T* g) {\n" << delta << "  g[0] = -(" << num(2 * a)
          << " * dx" << (cross ? " + " + num(2 * b) + " * dy" : "") << ");\n"
          << "  g[1] = -(" << (cross ? num(2 * b) + " * dx + " : "") << num(2 * d) << " * dy);\n}\n";
      out << tmpl << "inline T margin_h_" << n << "(bool inside, const T*, T reach) { return inside ? "
          << num(mission::eigenvalues(r.P).largest) << " * reach * reach : T(0.0); }\n\n";
      break;
    }
    case Shape::Box:
    case Shape::Polygon: {
      out << "/// Region " << r.name << ": h = the smallest signed distance to an edge (positive inside);\n"
          << "/// the gradient is the active edge's inward normal.\n";
      out << tmpl << "inline T h_" << n << "_edge(std::size_t e, const T* p) {\n  switch (e) {\n";
      for (std::size_t i = 0; i < r.vertices.size(); ++i) {
        const auto a = r.vertices[i], b = r.vertices[(i + 1) % r.vertices.size()];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        const double nx = -(b.y - a.y) / len, ny = (b.x - a.x) / len;  // inward normal (counter-clockwise)
        out << "    case " << i << ": return " << num(nx) << " * (p[0]" << minus(a.x) << ") + " << num(ny)
            << " * (p[1]" << minus(a.y) << ");\n";
      }
      out << "    default: return T(0.0);\n  }\n}\n";
      out << tmpl << "inline void grad_h_" << n << "_edge(std::size_t e, T* g) {\n  switch (e) {\n";
      for (std::size_t i = 0; i < r.vertices.size(); ++i) {
        const auto a = r.vertices[i], b = r.vertices[(i + 1) % r.vertices.size()];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        out << "    case " << i << ": g[0] = " << num(-(b.y - a.y) / len) << "; g[1] = " << num((b.x - a.x) / len)
            << "; return;\n";
      }
      out << "    default: g[0] = g[1] = T(0.0); return;\n  }\n}\n";
      out << "inline constexpr std::size_t k" << n << "Edges = " << r.vertices.size() << ";\n";
      out << tmpl << "inline std::size_t active_edge_" << n << "(const T* p) {\n"
          << "  std::size_t best = 0;\n  for (std::size_t e = 1; e < k" << n << "Edges; ++e)\n"
          << "    if (h_" << n << "_edge(e, p) < h_" << n << "_edge(best, p)) best = e;\n  return best;\n}\n";
      out << tmpl << "inline T h_" << n << "(const T* p) { return h_" << n << "_edge(active_edge_" << n
          << "(p), p); }\n";
      out << tmpl << "inline void grad_h_" << n << "(const T* p, T* g) { grad_h_" << n << "_edge(active_edge_" << n
          << "(p), g); }\n";
      out << tmpl << "inline T margin_h_" << n << "(bool inside, const T* p, T reach) {\n"
          << "  if (!inside || !(reach > T(0.0))) return T(0.0);\n"
          << "  const std::size_t best = active_edge_" << n << "(p);\n"
          << "  const T d_best = h_" << n << "_edge(best, p);\n  if (d_best > reach) return T(0.0);\n"
          << "  T n_best[2], n_e[2], c = T(0.0);\n  grad_h_" << n << "_edge(best, n_best);\n"
          << "  for (std::size_t e = 0; e < k" << n << "Edges; ++e) {\n"
          << "    grad_h_" << n << "_edge(e, n_e);\n"
          << "    const T jump = std::sqrt((n_e[0] - n_best[0]) * (n_e[0] - n_best[0]) + (n_e[1] - n_best[1]) * "
             "(n_e[1] - n_best[1]));\n"
          << "    const T m = jump * reach - (h_" << n << "_edge(e, p) - d_best);\n    if (m > c) c = m;\n  }\n"
          << "  return c;\n}\n\n";
      break;
    }
    case Shape::HalfPlane:
      out << "/// Region " << r.name << ": h = offset - n . p.\n";
      out << tmpl << "inline T h_" << n << "(const T* p) { return " << num(r.offset) << " - (" << num(r.normal.x)
          << " * p[0] + " << num(r.normal.y) << " * p[1]); }\n";
      out << tmpl << "inline void grad_h_" << n << "(const T*, T* g) { g[0] = " << num(-r.normal.x)
          << "; g[1] = " << num(-r.normal.y) << "; }\n";
      out << tmpl << "inline T margin_h_" << n << "(bool, const T*, T) { return T(0.0); }\n\n";
      break;
  }
}

}  // namespace ltl2cbf::barrier
