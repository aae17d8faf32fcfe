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

}  // namespace

bool contains(const Rings& set, Vec2 p, double tolerance) {
  bool inside = false, near = false;
  const double tol2 = tolerance * tolerance;
  for_each_edge(set, [&](Vec2 a, Vec2 b) {
    // Even-odd crossing rule: holes lie inside their outer boundaries.
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
    if (!near) {
      const Vec2 q = closest_on_segment(a, b, p);
      near = (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y) <= tol2;
    }
  });
  return inside || near;
}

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

bool segment_inside(const Rings& set, Vec2 a, Vec2 b) {
  const double len = dist(a, b);
  bool crosses = false;
  for_each_edge(set, [&](Vec2 c, Vec2 d) {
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
    if (!contains(set, {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}, 1e-9)) return false;
  }
  return true;
}

double route_length(Vec2 start, const std::vector<Vec2>& points) {
  double total = 0;
  for (Vec2 p : points) {
    total += dist(start, p);
    start = p;
  }
  return total;
}

std::optional<std::vector<Vec2>> shortest_route(const Rings& free, Vec2 start, const Rings& target) {
  if (free.empty() || target.empty()) return std::nullopt;
  std::vector<Vec2> out;
  Vec2 s = start;
  if (!contains(free, s, 1e-7)) {
    s = closest_point(free, s);
    out.push_back(s);
  }
  if (contains(target, s, 1e-9)) return out;
  // Nodes: the start, then the reflex vertices (a right turn with the set on the left).
  std::vector<Vec2> nodes{s};
  for (const auto& ring : free)
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 prev = ring[(i + ring.size() - 1) % ring.size()], v = ring[i], next = ring[(i + 1) % ring.size()];
      const double scale = dist(prev, v) * dist(v, next);
      if (cross(prev, v, next) < -1e-12 * scale) nodes.push_back(v);
    }
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                                      boost::property<boost::edge_weight_t, double>>;
  const std::size_t goal = nodes.size();
  Graph g(goal + 1);
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (std::size_t j = i + 1; j < nodes.size(); ++j)
      if (segment_inside(free, nodes[i], nodes[j])) {
        boost::add_edge(i, j, dist(nodes[i], nodes[j]), g);
        boost::add_edge(j, i, dist(nodes[i], nodes[j]), g);
      }
  std::vector<Vec2> exits(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    exits[i] = closest_point(target, nodes[i]);
    if (segment_inside(free, nodes[i], exits[i])) boost::add_edge(i, goal, dist(nodes[i], exits[i]), g);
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
