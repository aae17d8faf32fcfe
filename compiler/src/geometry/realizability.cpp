// The only translation unit that includes CGAL.
#include "ltl2cbf/geometry/realizability.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <cmath>
#include <optional>

#include <vector>
#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/barrier/region_barrier.hpp"

namespace ltl2cbf::geometry {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;
using mission::Region;
using mission::Vec2;

namespace {

// An outline with a non-finite coordinate (a degenerate level set of a
// hostile plan, e.g. a visit margin beyond the region) counts as empty: the
// exact kernel cannot hold inf or NaN (GMP aborts the process).
Polygon from_points(const std::vector<Vec2>& pts) {
  Polygon p;
  for (Vec2 v : pts)
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) return Polygon();
  for (Vec2 v : pts) p.push_back(Point(v.x, v.y));
  if (p.size() >= 3 && p.is_clockwise_oriented()) p.reverse_orientation();
  return p;
}

}  // namespace

struct Realizability::Impl {
  std::vector<Polygon> workspace;  // per agent: shrunk by its clearance radius (may be empty)
  std::vector<Polygon> inner;      // per slot: inside the visit level set
  /// Per agent, per slot: around the avoid level set, built when first asked
  /// (a large team's agents each name few of the regions).
  std::vector<std::vector<std::optional<Polygon>>> outer;
  int segments = 48;

  const Polygon& outer_of(const mission::Mission& m, std::size_t agent, std::size_t slot, std::size_t region) {
    auto& cached = outer[agent][slot];
    if (!cached) {
      const Region& r = m.regions[region];
      const auto avoid = barrier::level_set(r, barrier::planning_avoid_level(m, m.agents[agent], r));
      cached = avoid ? from_points(barrier::outer_polygon(*avoid, m.workspace, segments)) : Polygon();
    }
    return *cached;
  }
};

Realizability::Realizability(const mission::Mission& m, int segments) : impl_(std::make_unique<Impl>()), mission_(m) {
  const auto& w = m.workspace;
  slot_.assign(m.regions.size(), -1);
  for (const auto& p : m.propositions)
    if (p.is_region()) slot_[static_cast<std::size_t>(p.region)] = 0;
  for (std::size_t i = 0; i < m.propositions.size(); ++i)
    if (!m.propositions[i].is_region()) constraint_bits_.set(i);
  for (std::size_t r = 0; r < m.regions.size(); ++r)
    if (slot_[r] == 0) {
      slot_[r] = static_cast<int>(used_regions_.size());
      used_regions_.push_back(r);
    }
  // The levels as barrier::visit_level and avoid_level define them, per
  // region and agent (they do not depend on which proposition names the pair).
  for (std::size_t r : used_regions_) {
    const Region& region = m.regions[r];
    const auto visit = barrier::level_set(
        region, barrier::level_at_depth(region, m.params.visit_margin + barrier::largest_uncertainty_margin(m)));
    // Sound approximations of curved regions (barrier::inner_polygon / outer_polygon).
    impl_->inner.push_back(visit ? from_points(barrier::inner_polygon(*visit, w, segments)) : Polygon());
  }
  for (const auto& agent : m.agents) {
    const double R = agent.planning_radius();
    if (w.xmin + R < w.xmax - R && w.ymin + R < w.ymax - R)
      impl_->workspace.push_back(from_points(
          {{w.xmin + R, w.ymin + R}, {w.xmax - R, w.ymin + R}, {w.xmax - R, w.ymax - R}, {w.xmin + R, w.ymax - R}}));
    else
      impl_->workspace.push_back(Polygon());
    impl_->outer.emplace_back(used_regions_.size());
  }
  impl_->segments = segments;
}

Realizability::~Realizability() = default;

bool Realizability::realizable(int agent, const Bits& inside, const Bits& outside) {
  if (inside.intersects(outside)) return false;
  SetsKey key{agent, inside, outside};
  if (auto it = memo_.find(key); it != memo_.end()) return it->second;
  const std::size_t a = static_cast<std::size_t>(agent);
  bool ok = impl_->workspace[a].size() >= 3;
  if (ok) {
    PolygonSet set(impl_->workspace[a]);
    for (std::size_t r = inside.lowest(); r != Bits::npos && r < impl_->inner.size() && !set.is_empty();
         r = inside.next(r + 1)) {
      if (impl_->inner[r].size() < 3) {
        set.clear();
        break;
      }
      set.intersection(impl_->inner[r]);
    }
    for (std::size_t r = outside.lowest(); r != Bits::npos && r < impl_->outer[a].size() && !set.is_empty();
         r = outside.next(r + 1)) {
      const Polygon& around = impl_->outer_of(mission_, a, r, used_regions_[r]);
      if (around.size() >= 3) set.difference(around);
    }
    ok = !set.is_empty();
  }
  memo_.emplace(key, ok);
  return ok;
}

bool Realizability::visitable(int agent, std::size_t slot) { return realizable(agent, Bits::single(slot), {}); }

std::optional<Vec2> Realizability::witness(int agent, const Bits& inside, const Bits& outside) {
  if (!realizable(agent, inside, outside)) return std::nullopt;
  SetsKey key{agent, inside, outside};
  if (auto it = witness_memo_.find(key); it != witness_memo_.end()) return it->second;
  // The grid point with the largest margin (min over the literals' margins
  // above their levels); exact h values, not approximations.
  const auto& w = mission_.workspace;
  const mission::Agent& agent_ = mission_.agents[static_cast<std::size_t>(agent)];
  const double R = agent_.planning_radius();
  constexpr int kGrid = 64;
  std::optional<Vec2> best;
  double best_margin = -1e300;
  const std::vector<std::size_t> in = inside.members(), out = outside.members();
  for (int i = 0; i <= kGrid; ++i)
    for (int j = 0; j <= kGrid; ++j) {
      const Vec2 p{w.xmin + R + (w.xmax - w.xmin - 2 * R) * i / kGrid,
                   w.ymin + R + (w.ymax - w.ymin - 2 * R) * j / kGrid};
      double margin = 1e300;
      for (std::size_t k : in) {
        const Region& r = mission_.regions[used_regions_[k]];
        margin = std::min(margin, barrier::value(r, p) - barrier::planning_visit_level(mission_, agent_, r));
      }
      for (std::size_t k : out) {
        const Region& r = mission_.regions[used_regions_[k]];
        margin = std::min(margin, barrier::planning_avoid_level(mission_, agent_, r) - barrier::value(r, p));
      }
      if (margin > best_margin) {
        best_margin = margin;
        best = p;
      }
    }
  witness_memo_.emplace(key, best);
  return best;
}

std::vector<std::vector<Vec2>> Realizability::polygons(int agent, const Bits& visit, const Bits& stay,
                                                       const Bits& outside, double extra, int segments) const {
  const auto& w = mission_.workspace;
  const mission::Agent& ag = mission_.agents[static_cast<std::size_t>(agent)];
  const double R = ag.planning_radius() + extra;
  std::vector<std::vector<Vec2>> rings;
  if (!(w.xmin + R < w.xmax - R && w.ymin + R < w.ymax - R)) return rings;
  PolygonSet set(from_points(
      {{w.xmin + R, w.ymin + R}, {w.xmax - R, w.ymin + R}, {w.xmax - R, w.ymax - R}, {w.xmin + R, w.ymax - R}}));
  const Bits any = visit | stay | outside;
  for (std::size_t k = any.lowest(); k != Bits::npos && k < used_regions_.size() && !set.is_empty();
       k = any.next(k + 1)) {
    const Region& region = mission_.regions[used_regions_[k]];
    const bool in_visit = visit.test(k), in_stay = stay.test(k);
    if (in_visit || in_stay) {
      const double depth = (in_visit ? mission_.params.visit_margin : 0.0) + ag.uncertainty_margin + extra;
      const auto level = barrier::level_set(region, barrier::level_at_depth(region, depth));
      if (!level) return rings;
      const Polygon inner = from_points(barrier::inner_polygon(*level, w, segments));
      if (inner.size() < 3) return rings;
      set.intersection(inner);
    }
    if (outside.test(k)) {
      const double grown = std::min(barrier::planning_avoid_level(mission_, ag, region),
                                    barrier::level_at_depth(region, -(ag.planning_radius() + extra)));
      const auto level = barrier::level_set(region, grown);
      if (!level) continue;
      const Polygon outer = from_points(barrier::outer_polygon(*level, w, segments));
      if (outer.size() >= 3) set.difference(outer);
    }
  }
  std::vector<CGAL::Polygon_with_holes_2<Kernel>> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  auto ring = [](const Polygon& p) {
    std::vector<Vec2> out;
    for (auto v = p.vertices_begin(); v != p.vertices_end(); ++v)
      out.push_back({CGAL::to_double(v->x()), CGAL::to_double(v->y())});
    return out;
  };
  for (const auto& part : parts) {
    rings.push_back(ring(part.outer_boundary()));
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) rings.push_back(ring(*h));
  }
  return rings;
}

std::pair<Bits, Bits> Realizability::agent_literals(const automata::Cube& c, int agent) const {
  Bits inside, outside;
  auto add = [&](const Bits& literals, Bits& slots) {
    literals.for_each([&](std::size_t i) {
      if (i >= mission_.propositions.size()) return;
      const auto& p = mission_.propositions[i];
      if (p.is_region() && p.agent == agent)
        slots.set(static_cast<std::size_t>(slot_[static_cast<std::size_t>(p.region)]));
    });
  };
  add(c.pos, inside);
  add(c.neg, outside);
  return {inside, outside};
}

bool Realizability::realizable(const automata::Cube& c) {
  // Each agent's literals, in one pass over the cube (large teams: the cube
  // mentions few of the agents).
  std::map<int, std::pair<Bits, Bits>> by_agent;
  auto add = [&](const Bits& literals, bool positive) {
    literals.for_each([&](std::size_t i) {
      if (i >= mission_.propositions.size()) return;
      const auto& p = mission_.propositions[i];
      if (!p.is_region()) return;
      auto& sets = by_agent[p.agent];
      (positive ? sets.first : sets.second).set(static_cast<std::size_t>(slot_[static_cast<std::size_t>(p.region)]));
    });
  };
  add(c.pos, true);
  add(c.neg, false);
  for (const auto& [agent, sets] : by_agent)
    if (!realizable(agent, sets.first, sets.second)) return false;
  return !coupled_conflict(c);
}

std::optional<Realizability::CoupledConflict> Realizability::coupled_conflict(const automata::Cube& c) {
  if (!c.variables().intersects(constraint_bits_)) return std::nullopt;
  // Each agent's box: the workspace shrunk by its clearance, cut to the
  // bounding boxes of the regions it must visit.
  std::vector<std::pair<Vec2, Vec2>> boxes;
  const auto& w = mission_.workspace;
  for (std::size_t a = 0; a < mission_.agents.size(); ++a) {
    const double R = mission_.agents[a].planning_radius();
    Vec2 lo{w.xmin + R, w.ymin + R}, hi{w.xmax - R, w.ymax - R};
    const Bits inside = agent_literals(c, static_cast<int>(a)).first;
    for (std::size_t k = inside.lowest(); k != Bits::npos && k < impl_->inner.size(); k = inside.next(k + 1))
      if (impl_->inner[k].size() >= 3) {
        const auto b = impl_->inner[k].bbox();
        lo = {std::max(lo.x, b.xmin()), std::max(lo.y, b.ymin())};
        hi = {std::min(hi.x, b.xmax()), std::min(hi.y, b.ymax())};
      }
    if (lo.x > hi.x || lo.y > hi.y) return std::nullopt;  // the agent's own literals already fail
    boxes.push_back({lo, hi});
  }
  const Bits constraint_literals = c.variables() & constraint_bits_;
  for (std::size_t i = constraint_literals.lowest(); i != Bits::npos; i = constraint_literals.next(i + 1)) {
    const auto& p = mission_.propositions[i];
    const bool pos = c.pos.test(i), neg = c.neg.test(i);
    const auto r = barrier::constraint_range(mission_.constraints[static_cast<std::size_t>(p.constraint)], boxes);
    if ((pos && r.hi < 0) || (neg && r.lo >= 0)) return CoupledConflict{i, pos, r.lo, r.hi};
  }
  return std::nullopt;
}

bool Realizability::visit_implies_outside(int agent, const Bits& visit, std::size_t slot) {
  const std::size_t a = static_cast<std::size_t>(agent);
  const Polygon& around = impl_->outer_of(mission_, a, slot, used_regions_[slot]);
  if (visit.none() || around.size() < 3 || impl_->workspace[a].size() < 3) return false;
  PolygonSet set(impl_->workspace[a]);
  for (std::size_t k = visit.lowest(); k != Bits::npos && k < impl_->inner.size(); k = visit.next(k + 1)) {
    if (impl_->inner[k].size() < 3) return false;
    set.intersection(impl_->inner[k]);
  }
  set.intersection(around);
  return set.is_empty();
}

}  // namespace ltl2cbf::geometry
