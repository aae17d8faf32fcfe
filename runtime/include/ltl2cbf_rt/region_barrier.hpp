// The one implementation of every region's barrier function: h, ∇h and the
// sampled-data margin, by shape, over plain data, in any scalar T. The host
// (compiler/src/barrier/region_barrier.cpp) calls it with T = double on the
// mission's regions; generated plans (ltl2cbf compile --emit-cpp) hold each
// region as constexpr data and call it in the executor's scalar, so that the
// compiler specialises it there (constants folded, the axis-aligned branch
// chosen at compile time). C++17, no heap, no exceptions.
//
// h by shape (the region is {p : h(p) ≥ 0}; y = p − c):
//   ellipse, distance formulation   b·(1 − √(yᵀPy)), b the smallest semi-axis (1-Lipschitz, metres)
//   ellipse, paper formulation      1 − yᵀPy
//   polygon (boxes too)             the smallest signed distance to an edge's line, positive inside
//   half-plane                      offset − n·p, ‖n‖ = 1
// The margins are those of compiler/include/ltl2cbf/barrier/region_barrier.hpp
// (sampled_margin): the c ≥ 0 with h(p + Δ) ≥ h(p) + ∇h(p)·Δ − c for |Δ| ≤ reach,
// or 0 where h stays positive.
#pragma once

#include <cmath>
#include <cstddef>

// Inlined where generated plans call them, whatever the optimisation level
// (firmware builds use -Os): only inlined can the region's constants fold.
#if defined(__GNUC__)
#define LTL2CBF_RT_REGION_INLINE inline __attribute__((always_inline))
#else
#define LTL2CBF_RT_REGION_INLINE inline
#endif

namespace ltl2cbf::rt {

/// An ellipse (circles too): centre c, P = [p00 p01; p10 p11] symmetric
/// positive definite, `minor` = 1/√λmax(P), `largest` = λmax(P).
template <class T>
struct EllipseRegion {
  T cx, cy;
  T p00, p01, p10, p11;
  T minor, largest;
};

/// A point of a polygon's outline (counter-clockwise).
template <class T>
struct Vertex {
  T x, y;
};

/// A convex polygon: `count` ≥ 3 vertices, counter-clockwise. V: any type
/// with members x and y (rt::Vertex<T> in generated plans).
template <class V>
struct PolygonRegion {
  const V* vertices;
  std::size_t count;
};

/// {p : offset − n·p ≥ 0}, ‖n‖ = 1.
template <class T>
struct HalfPlaneRegion {
  T nx, ny, offset;
};

namespace detail {
/// yᵀPy at p; the products by a zero off-diagonal term are left out (the same
/// value for finite p, and constant data folds the test away).
template <class T>
LTL2CBF_RT_REGION_INLINE T quadratic(const EllipseRegion<T>& e, const T* p, T& dx, T& dy) {
  dx = p[0] - e.cx;
  dy = p[1] - e.cy;
  if (e.p01 == T(0) && e.p10 == T(0)) return dx * (e.p00 * dx) + dy * (e.p11 * dy);
  return dx * (e.p00 * dx + e.p01 * dy) + dy * (e.p10 * dx + e.p11 * dy);
}
/// (P y) without the zero off-diagonal products.
template <class T>
LTL2CBF_RT_REGION_INLINE void times_p(const EllipseRegion<T>& e, T dx, T dy, T* out) {
  if (e.p01 == T(0) && e.p10 == T(0)) {
    out[0] = e.p00 * dx;
    out[1] = e.p11 * dy;
    return;
  }
  out[0] = e.p00 * dx + e.p01 * dy;
  out[1] = e.p10 * dx + e.p11 * dy;
}
/// √(yᵀPy), at least 0.
template <class T>
LTL2CBF_RT_REGION_INLINE T ellipse_norm(const EllipseRegion<T>& e, const T* p, T& dx, T& dy) {
  const T q2 = quadratic(e, p, dx, dy);
  return std::sqrt(q2 > T(0) ? q2 : T(0));
}
}  // namespace detail

/// ‖p − c‖_P = √((p − c)ᵀP(p − c)).
template <class T>
LTL2CBF_RT_REGION_INLINE T ellipse_norm(const EllipseRegion<T>& e, const T* p) {
  T dx, dy;
  return detail::ellipse_norm(e, p, dx, dy);
}

// --- Ellipses, distance formulation ----------------------------------------
template <class T>
LTL2CBF_RT_REGION_INLINE T distance_ellipse_value(const EllipseRegion<T>& e, const T* p) {
  T dx, dy;
  return e.minor * (T(1) - detail::ellipse_norm(e, p, dx, dy));
}
/// −b·Py/‖y‖_P; the cone's tip (the centre) gets 0.
template <class T>
LTL2CBF_RT_REGION_INLINE void distance_ellipse_gradient(const EllipseRegion<T>& e, const T* p, T* g) {
  T dx, dy;
  const T q = detail::ellipse_norm(e, p, dx, dy);
  if (!(q > T(0))) {
    g[0] = g[1] = T(0);
    return;
  }
  const T k = -e.minor / q;
  T py[2];
  detail::times_p(e, dx, dy, py);
  g[0] = k * py[0];
  g[1] = k * py[1];
}
/// ‖∇²h‖ ≤ 1/(b·q) and q ≥ q(p) − reach/b along the segment; 1-Lipschitz h
/// farther than reach inside stays positive.
template <class T>
LTL2CBF_RT_REGION_INLINE T distance_ellipse_margin(const EllipseRegion<T>& e, bool inside, const T* p, T reach) {
  if (!inside || !(reach > T(0))) return T(0);
  const T h = distance_ellipse_value(e, p);
  if (h > reach) return T(0);
  const T q_min = T(1) - (h + reach) / e.minor;
  if (!(q_min > T(0))) return T(2) * reach;
  const T c = T(0.5) * reach * reach / (e.minor * q_min);
  return c < T(2) * reach ? c : T(2) * reach;
}

// --- Ellipses, the paper's formulation -------------------------------------
template <class T>
LTL2CBF_RT_REGION_INLINE T paper_ellipse_value(const EllipseRegion<T>& e, const T* p) {
  T dx, dy;
  return T(1) - detail::quadratic(e, p, dx, dy);
}
/// −2Py (P symmetric: (P + Pᵀ) y).
template <class T>
LTL2CBF_RT_REGION_INLINE void paper_ellipse_gradient(const EllipseRegion<T>& e, const T* p, T* g) {
  const T dx = p[0] - e.cx, dy = p[1] - e.cy;
  if (e.p01 == T(0) && e.p10 == T(0)) {
    g[0] = -(T(2) * e.p00 * dx);
    g[1] = -(T(2) * e.p11 * dy);
    return;
  }
  g[0] = -(T(2) * e.p00 * dx + (e.p01 + e.p10) * dy);
  g[1] = -((e.p01 + e.p10) * dx + T(2) * e.p11 * dy);
}
/// ½·‖∇²h‖·reach² = λmax(P)·reach².
template <class T>
LTL2CBF_RT_REGION_INLINE T paper_ellipse_margin(const EllipseRegion<T>& e, bool inside, const T*, T reach) {
  return inside && reach > T(0) ? e.largest * reach * reach : T(0);
}

// --- Polygons ---------------------------------------------------------------
/// Edge k's signed distance at p, positive on the inner (left) side, and its
/// inward unit normal when `normal` is not null.
template <class T, class V>
inline T polygon_edge_margin(const PolygonRegion<V>& r, std::size_t k, const T* p, T* normal) {
  const V& a = r.vertices[k];
  const V& b = r.vertices[k + 1 < r.count ? k + 1 : 0];
  const T ex = T(b.x) - T(a.x), ey = T(b.y) - T(a.y), len = std::hypot(ex, ey);
  if (normal) {
    normal[0] = -ey / len;
    normal[1] = ex / len;
  }
  return (ex * (p[1] - T(a.y)) - ey * (p[0] - T(a.x))) / len;
}

namespace detail {
/// The edge of smallest margin at p (the lowest-numbered on ties).
template <class T, class V>
inline std::size_t active_edge(const PolygonRegion<V>& r, const T* p, T& margin) {
  std::size_t best = 0;
  margin = polygon_edge_margin<T>(r, 0, p, nullptr);
  for (std::size_t k = 1; k < r.count; ++k) {
    const T m = polygon_edge_margin<T>(r, k, p, nullptr);
    if (m < margin) margin = m, best = k;
  }
  return best;
}
}  // namespace detail

template <class T, class V>
inline T polygon_value(const PolygonRegion<V>& r, const T* p) {
  T margin;
  detail::active_edge(r, p, margin);
  return margin;
}
/// The active edge's inward normal: a supergradient.
template <class T, class V>
inline void polygon_gradient(const PolygonRegion<V>& r, const T* p, T* g) {
  T margin;
  polygon_edge_margin<T>(r, detail::active_edge(r, p, margin), p, g);
}
/// h(p+Δ) = min_e (d_e + n_e·Δ) ≥ d* + n*·Δ − max_e (|n_e − n*|·reach − (d_e − d*)).
template <class T, class V>
inline T polygon_margin(const PolygonRegion<V>& r, bool inside, const T* p, T reach) {
  if (!inside || !(reach > T(0))) return T(0);
  T d_best, n_best[2], n_e[2];
  const std::size_t best = detail::active_edge(r, p, d_best);
  if (d_best > reach) return T(0);
  polygon_edge_margin<T>(r, best, p, n_best);
  T c = T(0);
  for (std::size_t k = 0; k < r.count; ++k) {
    const T d_e = polygon_edge_margin<T>(r, k, p, n_e);
    const T m = std::hypot(n_e[0] - n_best[0], n_e[1] - n_best[1]) * reach - (d_e - d_best);
    if (c < m) c = m;
  }
  return c;
}

// --- Half-planes --------------------------------------------------------------
template <class T>
LTL2CBF_RT_REGION_INLINE T half_plane_value(const HalfPlaneRegion<T>& r, const T* p) {
  return r.offset - (r.nx * p[0] + r.ny * p[1]);
}
template <class T>
LTL2CBF_RT_REGION_INLINE void half_plane_gradient(const HalfPlaneRegion<T>& r, const T*, T* g) {
  g[0] = -r.nx;
  g[1] = -r.ny;
}
/// Affine: the tangent is exact.
template <class T>
LTL2CBF_RT_REGION_INLINE T half_plane_margin(const HalfPlaneRegion<T>&, bool, const T*, T) {
  return T(0);
}

}  // namespace ltl2cbf::rt
