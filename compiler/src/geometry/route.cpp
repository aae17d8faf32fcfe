#include "ltl2cbf/geometry/route.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <cmath>
#include <limits>

namespace ltl2cbf::geometry {
namespace {

double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }
double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

Vec2 closest_on_segment(Vec2 a, Vec2 b, Vec2 p) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return {a.x + t * dx, a.y + t * dy};
}

template <class F>
void for_each_edge(const Rings& set, F&& f) {
  for (const auto& ring : set)
    for (std::size_t i = 0; i < ring.size(); ++i) f(ring[i], ring[(i + 1) % ring.size()]);
}

/// The rings with their bounding boxes: a ring whose box misses a query is
/// skipped (a closed ring around a point outside its box crosses any ray from
/// it an even number of times), so queries cost the rings nearby, not all.
struct Prepared {
  struct Box {
    double x0, y0, x1, y1;
  };
  const Rings& rings;
  std::vector<Box> boxes;
  explicit Prepared(const Rings& r) : rings(r) {
    for (const auto& ring : r) {
      Box b{1e300, 1e300, -1e300, -1e300};
      for (Vec2 v : ring) b = {std::min(b.x0, v.x), std::min(b.y0, v.y), std::max(b.x1, v.x), std::max(b.y1, v.y)};
      boxes.push_back(b);
    }
  }
  bool meets(std::size_t k, double x0, double y0, double x1, double y1) const {
    const Box& b = boxes[k];
    return !(x1 < b.x0 || x0 > b.x1 || y1 < b.y0 || y0 > b.y1);
  }
  template <class F>
  void edges_near(double x0, double y0, double x1, double y1, F&& f) const {
    for (std::size_t k = 0; k < rings.size(); ++k) {
      if (!meets(k, x0, y0, x1, y1)) continue;
      const auto& ring = rings[k];
      for (std::size_t i = 0; i < ring.size(); ++i) f(ring[i], ring[(i + 1) % ring.size()]);
    }
  }
  bool contains(Vec2 p, double tolerance) const {
    bool inside = false, near = false;
    const double tol2 = tolerance * tolerance;
    edges_near(p.x - tolerance, p.y - tolerance, p.x + tolerance, p.y + tolerance, [&](Vec2 a, Vec2 b) {
      // Even-odd crossing rule: holes lie inside their outer boundaries.
      if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
      if (!near) {
        const Vec2 q = closest_on_segment(a, b, p);
        near = (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y) <= tol2;
      }
    });
    return inside || near;
  }
  bool segment_inside(Vec2 a, Vec2 b) const {
    const double len = dist(a, b);
    bool crosses = false;
    edges_near(std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y), [&](Vec2 c, Vec2 d) {
      if (crosses) return;
      // Proper crossings only: touching a vertex or running along an edge is
      // inside (the set is closed); the samples below catch what passes a vertex.
      const double eps = 1e-12 * (len + dist(c, d)) * (len + dist(c, d));
      const double o1 = cross(a, b, c), o2 = cross(a, b, d), o3 = cross(c, d, a), o4 = cross(c, d, b);
      if (((o1 > eps && o2 < -eps) || (o1 < -eps && o2 > eps)) && ((o3 > eps && o4 < -eps) || (o3 < -eps && o4 > eps)))
        crosses = true;
    });
    if (crosses) return false;
    // The ends are in the set (nodes are); points between them catch a segment
    // that enters a hole through one vertex and leaves through another.
    constexpr int kSamples = 4;
    for (int k = 1; k < kSamples; ++k) {
      const double t = static_cast<double>(k) / kSamples;
      if (!contains({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}, 1e-9)) return false;
    }
    return true;
  }
};

}  // namespace

bool contains(const Rings& set, Vec2 p, double tolerance) { return Prepared(set).contains(p, tolerance); }

Vec2 closest_point(const Rings& set, Vec2 p) {
  if (contains(set, p, 0)) return p;
  Vec2 best = p;
  double d = std::numeric_limits<double>::infinity();
  for_each_edge(set, [&](Vec2 a, Vec2 b) {
    const Vec2 q = closest_on_segment(a, b, p);
    if (dist(q, p) < d) {
      d = dist(q, p);
      best = q;
    }
  });
  return best;
}

bool segment_inside(const Rings& set, Vec2 a, Vec2 b) { return Prepared(set).segment_inside(a, b); }

double route_length(Vec2 start, const std::vector<Vec2>& points) {
  double total = 0;
  for (Vec2 p : points) {
    total += dist(start, p);
    start = p;
  }
  return total;
}

namespace {
bool reflex(const std::vector<Vec2>& ring, std::size_t i) {
  const Vec2 prev = ring[(i + ring.size() - 1) % ring.size()], v = ring[i], next = ring[(i + 1) % ring.size()];
  return cross(prev, v, next) < -1e-12 * dist(prev, v) * dist(v, next);  // a right turn, the set on the left
}
}  // namespace

std::size_t route_nodes(const Rings& free) {
  std::size_t n = 0;
  for (const auto& ring : free)
    for (std::size_t i = 0; i < ring.size(); ++i) n += reflex(ring, i);
  return n;
}

std::optional<std::vector<Vec2>> shortest_route(const Rings& free, Vec2 start, const Rings& target) {
  if (free.empty() || target.empty()) return std::nullopt;
  std::vector<Vec2> out;
  const Prepared prepared(free);
  Vec2 s = start;
  if (!prepared.contains(s, 1e-7)) {
    s = closest_point(free, s);
    out.push_back(s);
  }
  if (contains(target, s, 1e-9)) return out;
  // Nodes: the start, then the reflex vertices (a right turn with the set on the left).
  std::vector<Vec2> nodes{s};
  for (const auto& ring : free)
    for (std::size_t i = 0; i < ring.size(); ++i)
      if (reflex(ring, i)) nodes.push_back(ring[i]);
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                                      boost::property<boost::edge_weight_t, double>>;
  const std::size_t goal = nodes.size();
  Graph g(goal + 1);
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (std::size_t j = i + 1; j < nodes.size(); ++j)
      if (prepared.segment_inside(nodes[i], nodes[j])) {
        boost::add_edge(i, j, dist(nodes[i], nodes[j]), g);
        boost::add_edge(j, i, dist(nodes[i], nodes[j]), g);
      }
  std::vector<Vec2> exits(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    exits[i] = closest_point(target, nodes[i]);
    if (prepared.segment_inside(nodes[i], exits[i])) boost::add_edge(i, goal, dist(nodes[i], exits[i]), g);
  }
  std::vector<double> d(goal + 1);
  std::vector<std::size_t> pred(goal + 1);
  boost::dijkstra_shortest_paths(g, std::size_t{0}, boost::predecessor_map(pred.data()).distance_map(d.data()));
  // Boost marks unreached vertices with the largest double and themselves as predecessors.
  if (!(d[goal] < std::numeric_limits<double>::max()) || pred[goal] == goal) return std::nullopt;
  std::vector<std::size_t> path;
  for (std::size_t v = pred[goal]; v != 0; v = pred[v]) path.push_back(v);
  for (auto it = path.rbegin(); it != path.rend(); ++it) out.push_back(nodes[*it]);
  out.push_back(exits[pred[goal]]);
  return out;
}

}  // namespace ltl2cbf::geometry
