#include "ltl2cbf/barrier/region_barrier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "ltl2cbf/support/number_text.hpp"

namespace ltl2cbf::barrier {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Shape = Region::Shape;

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
    case Shape::Ellipse: b.max = 1.0; break;  // at the centre, inside the workspace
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

void emit_cpp(std::ostream& out, const Region& r, const std::string& n) {
  const auto num = cpp_literal;
  switch (r.shape) {
    case Shape::Circle:
    case Shape::Ellipse: {
      const double a = r.P[0], b = 0.5 * (r.P[1] + r.P[2]), d = r.P[3];
      out << "/// Region " << r.name << ": h = 1 - (p - c)' P (p - c).\n";
      const std::string delta =
          "  const double dx = p[0]" + cpp_minus(r.center.x) + ", dy = p[1]" + cpp_minus(r.center.y) + ";\n";
      const bool cross = b != 0;
      out << "inline double h_" << n << "(const double* p) {\n" << delta << "  return 1.0 - (" << num(a) << " * dx * dx + "
          << (cross ? num(2 * b) + " * dx * dy + " : "") << num(d) << " * dy * dy);\n}\n";
      out << "inline void grad_h_" << n << "(const double* p, double* g) {\n" << delta << "  g[0] = -(" << num(2 * a)
          << " * dx" << (cross ? " + " + num(2 * b) + " * dy" : "") << ");\n"
          << "  g[1] = -(" << (cross ? num(2 * b) + " * dx + " : "") << num(2 * d) << " * dy);\n}\n\n";
      break;
    }
    case Shape::Box:
    case Shape::Polygon: {
      out << "/// Region " << r.name << ": h = the smallest signed distance to an edge (positive inside);\n"
          << "/// the gradient is the active edge's inward normal.\n";
      out << "inline double h_" << n << "_edge(std::size_t e, const double* p) {\n  switch (e) {\n";
      for (std::size_t i = 0; i < r.vertices.size(); ++i) {
        const auto a = r.vertices[i], b = r.vertices[(i + 1) % r.vertices.size()];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        const double nx = -(b.y - a.y) / len, ny = (b.x - a.x) / len;  // inward normal (counter-clockwise)
        out << "    case " << i << ": return " << num(nx) << " * (p[0]" << cpp_minus(a.x) << ") + " << num(ny)
            << " * (p[1]" << cpp_minus(a.y) << ");\n";
      }
      out << "    default: return 0.0;\n  }\n}\n";
      out << "inline void grad_h_" << n << "_edge(std::size_t e, double* g) {\n  switch (e) {\n";
      for (std::size_t i = 0; i < r.vertices.size(); ++i) {
        const auto a = r.vertices[i], b = r.vertices[(i + 1) % r.vertices.size()];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        out << "    case " << i << ": g[0] = " << num(-(b.y - a.y) / len) << "; g[1] = " << num((b.x - a.x) / len)
            << "; return;\n";
      }
      out << "    default: g[0] = g[1] = 0.0; return;\n  }\n}\n";
      out << "inline constexpr std::size_t k" << n << "Edges = " << r.vertices.size() << ";\n";
      out << "inline std::size_t active_edge_" << n << "(const double* p) {\n"
          << "  std::size_t best = 0;\n  for (std::size_t e = 1; e < k" << n << "Edges; ++e)\n"
          << "    if (h_" << n << "_edge(e, p) < h_" << n << "_edge(best, p)) best = e;\n  return best;\n}\n";
      out << "inline double h_" << n << "(const double* p) { return h_" << n << "_edge(active_edge_" << n
          << "(p), p); }\n";
      out << "inline void grad_h_" << n << "(const double* p, double* g) { grad_h_" << n << "_edge(active_edge_"
          << n << "(p), g); }\n\n";
      break;
    }
    case Shape::HalfPlane:
      out << "/// Region " << r.name << ": h = offset - n . p.\n";
      out << "inline double h_" << n << "(const double* p) { return " << num(r.offset) << " - (" << num(r.normal.x)
          << " * p[0] + " << num(r.normal.y) << " * p[1]); }\n";
      out << "inline void grad_h_" << n << "(const double*, double* g) { g[0] = " << num(-r.normal.x)
          << "; g[1] = " << num(-r.normal.y) << "; }\n\n";
      break;
  }
}

}  // namespace ltl2cbf::barrier
