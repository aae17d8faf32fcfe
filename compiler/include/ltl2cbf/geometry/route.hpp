// Shortest routes through a polygonal free space: the visibility graph of its
// reflex vertices (Lozano-Pérez & Wesley, CACM 1979: a shortest path among
// polygonal obstacles bends only at their vertices), searched with
// Boost.Graph's Dijkstra. Double arithmetic on sets that realizability built
// exactly (Realizability::polygons); the callers plan on sets shrunk by a
// clearance, so a graze of rounding size is harmless.
#pragma once

#include <optional>
#include <vector>

#include "ltl2cbf/mission/mission.hpp"

namespace ltl2cbf::geometry {

using mission::Vec2;

/// Polygons with holes as rings, the set to the left of every edge (outer
/// boundaries counter-clockwise, holes clockwise), as Realizability::polygons returns.
using Rings = std::vector<std::vector<Vec2>>;

/// Whether p is in the set or within `tolerance` of its boundary.
bool contains(const Rings& set, Vec2 p, double tolerance = 1e-9);
/// The point of the set closest to p (p itself inside). Precondition: the set is not empty.
Vec2 closest_point(const Rings& set, Vec2 p);
/// Whether the segment a–b lies in the set: it crosses no edge properly and
/// sample points along it are inside (up to 1e-9).
bool segment_inside(const Rings& set, Vec2 a, Vec2 b);

/// The shortest path from `start` through `free` to a point of `target`
/// (Precondition: target ⊆ free), as the points after `start`: bends at
/// reflex vertices of `free`, then the target's point closest to the last
/// bend. Empty when start is already in the target. A start outside `free`
/// (within a clearance band) first moves to free's closest point. Nothing
/// when no path exists or either set is empty.
std::optional<std::vector<Vec2>> shortest_route(const Rings& free, Vec2 start, const Rings& target);

/// The visibility graph's size for `free`: its reflex vertices (the search
/// costs about nodes² · edges; callers keep it within a work budget).
std::size_t route_nodes(const Rings& free);

/// Σ |p_k − p_{k−1}| from `start` along `points`.
double route_length(Vec2 start, const std::vector<Vec2>& points);

}  // namespace ltl2cbf::geometry
