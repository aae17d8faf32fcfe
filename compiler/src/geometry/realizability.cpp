// The only translation unit that includes CGAL.
#include "ltl2cbf/geometry/realizability.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Polygon_set_2.h>

#include <cmath>

#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/barrier/region_barrier.hpp"
#include <vector>

namespace ltl2cbf::geometry {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;
using mission::Region;
using mission::Vec2;

struct Realizability::Impl {
  std::vector<Polygon> workspace;           // per agent: shrunk by its clearance radius (may be empty)
  std::vector<Polygon> inner;               // per slot: inside the visit level set
  std::vector<std::vector<Polygon>> outer;  // per agent, per slot: around the avoid level set
};

namespace {

Polygon from_points(const std::vector<Vec2>& pts) {
  Polygon p;
  for (Vec2 v : pts) p.push_back(Point(v.x, v.y));
  if (p.size() >= 3 && p.is_clockwise_oriented()) p.reverse_orientation();
  return p;
}

}  // namespace

Realizability::Realizability(const mission::Mission& m, int segments) : impl_(std::make_unique<Impl>()), mission_(m) {
  const auto& w = m.workspace;
  slot_.assign(m.regions.size(), -1);
  for (const auto& p : m.propositions)
    if (p.is_region()) slot_[static_cast<std::size_t>(p.region)] = 0;
  for (std::size_t i = 0; i < m.propositions.size() && i < 64; ++i)
    if (!m.propositions[i].is_region()) constraint_bits_ |= std::uint64_t{1} << i;
  for (std::size_t r = 0; r < m.regions.size(); ++r)
    if (slot_[r] == 0) {
      slot_[r] = static_cast<int>(used_regions_.size());
      used_regions_.push_back(r);
    }
  // The levels as barrier::visit_level and avoid_level define them, per
  // region and agent (they do not depend on which proposition names the pair).
  for (std::size_t r : used_regions_) {
    const Region& region = m.regions[r];
    const auto visit = barrier::level_set(region, barrier::visit_level(m, region));
    // Sound approximations of curved regions (barrier::inner_polygon / outer_polygon).
    impl_->inner.push_back(visit ? from_points(barrier::inner_polygon(*visit, w, segments)) : Polygon());
  }
  for (const auto& agent : m.agents) {
    const double R = agent.clearance_radius();
    if (w.xmin + R < w.xmax - R && w.ymin + R < w.ymax - R)
      impl_->workspace.push_back(
          from_points({{w.xmin + R, w.ymin + R}, {w.xmax - R, w.ymin + R}, {w.xmax - R, w.ymax - R}, {w.xmin + R, w.ymax - R}}));
    else
      impl_->workspace.push_back(Polygon());
    std::vector<Polygon> outer;
    for (std::size_t r : used_regions_) {
      const Region& region = m.regions[r];
      const auto avoid = barrier::level_set(region, barrier::avoid_level(m, agent, region));
      outer.push_back(avoid ? from_points(barrier::outer_polygon(*avoid, w, segments)) : Polygon());
    }
    impl_->outer.push_back(std::move(outer));
  }
}

Realizability::~Realizability() = default;

bool Realizability::realizable(int agent, std::uint64_t inside, std::uint64_t outside) {
  if (inside & outside) return false;
  const auto key = std::make_tuple(agent, inside, outside);
  if (auto it = memo_.find(key); it != memo_.end()) return it->second;
  const std::size_t a = static_cast<std::size_t>(agent);
  bool ok = impl_->workspace[a].size() >= 3;
  if (ok) {
    PolygonSet set(impl_->workspace[a]);
    for (std::size_t r = 0; r < impl_->inner.size() && !set.is_empty(); ++r) {
      if (inside >> r & 1) {
        if (impl_->inner[r].size() < 3) {
          set.clear();
          break;
        }
        set.intersection(impl_->inner[r]);
      }
    }
    for (std::size_t r = 0; r < impl_->outer[a].size() && !set.is_empty(); ++r)
      if ((outside >> r & 1) && impl_->outer[a][r].size() >= 3) set.difference(impl_->outer[a][r]);
    ok = !set.is_empty();
  }
  memo_.emplace(key, ok);
  return ok;
}

bool Realizability::visitable(int agent, std::size_t slot) { return realizable(agent, std::uint64_t{1} << slot, 0); }

std::optional<Vec2> Realizability::witness(int agent, std::uint64_t inside, std::uint64_t outside) {
  if (!realizable(agent, inside, outside)) return std::nullopt;
  const auto key = std::make_tuple(agent, inside, outside);
  if (auto it = witness_memo_.find(key); it != witness_memo_.end()) return it->second;
  // The grid point with the largest margin (min over the literals' margins
  // above their levels); exact h values, not approximations.
  const auto& w = mission_.workspace;
  const mission::Agent& agent_ = mission_.agents[static_cast<std::size_t>(agent)];
  const double R = agent_.clearance_radius();
  constexpr int kGrid = 64;
  std::optional<Vec2> best;
  double best_margin = -1e300;
  for (int i = 0; i <= kGrid; ++i)
    for (int j = 0; j <= kGrid; ++j) {
      const Vec2 p{w.xmin + R + (w.xmax - w.xmin - 2 * R) * i / kGrid, w.ymin + R + (w.ymax - w.ymin - 2 * R) * j / kGrid};
      double margin = 1e300;
      for (std::size_t k = 0; k < used_regions_.size(); ++k) {
        const Region& r = mission_.regions[used_regions_[k]];
        if (inside >> k & 1) margin = std::min(margin, barrier::value(r, p) - barrier::visit_level(mission_, r));
        if (outside >> k & 1) margin = std::min(margin, barrier::avoid_level(mission_, agent_, r) - barrier::value(r, p));
      }
      if (margin > best_margin) {
        best_margin = margin;
        best = p;
      }
    }
  witness_memo_.emplace(key, best);
  return best;
}

std::vector<std::vector<Vec2>> Realizability::polygons(int agent, std::uint64_t visit, std::uint64_t stay,
                                                       std::uint64_t outside, double extra, int segments) const {
  const auto& w = mission_.workspace;
  const mission::Agent& ag = mission_.agents[static_cast<std::size_t>(agent)];
  const double R = ag.clearance_radius() + extra;
  std::vector<std::vector<Vec2>> rings;
  if (!(w.xmin + R < w.xmax - R && w.ymin + R < w.ymax - R)) return rings;
  PolygonSet set(from_points({{w.xmin + R, w.ymin + R}, {w.xmax - R, w.ymin + R}, {w.xmax - R, w.ymax - R}, {w.xmin + R, w.ymax - R}}));
  for (std::size_t k = 0; k < used_regions_.size() && !set.is_empty(); ++k) {
    const Region& region = mission_.regions[used_regions_[k]];
    const bool in_visit = visit >> k & 1, in_stay = stay >> k & 1;
    if (in_visit || in_stay) {
      const double depth = (in_visit ? mission_.params.visit_margin : 0.0) + extra;
      const auto level = barrier::level_set(region, barrier::level_at_depth(region, depth));
      if (!level) return rings;
      const Polygon inner = from_points(barrier::inner_polygon(*level, w, segments));
      if (inner.size() < 3) return rings;
      set.intersection(inner);
    }
    if (outside >> k & 1) {
      const double grown = std::min(barrier::avoid_level(mission_, ag, region),
                                    barrier::level_at_depth(region, -(ag.clearance_radius() + extra)));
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

std::pair<std::uint64_t, std::uint64_t> Realizability::agent_literals(automata::Cube c, int agent) const {
  std::uint64_t inside = 0, outside = 0;
  for (std::size_t i = 0; i < mission_.propositions.size(); ++i) {
    const auto& p = mission_.propositions[i];
    if (!p.is_region() || p.agent != agent) continue;
    const auto bit = std::uint64_t{1} << slot_[static_cast<std::size_t>(p.region)];
    if (c.pos >> i & 1) inside |= bit;
    if (c.neg >> i & 1) outside |= bit;
  }
  return {inside, outside};
}

bool Realizability::realizable(automata::Cube c) {
  for (std::size_t a = 0; a < mission_.agents.size(); ++a) {
    const auto [inside, outside] = agent_literals(c, static_cast<int>(a));
    if ((inside | outside) && !realizable(static_cast<int>(a), inside, outside)) return false;
  }
  return !coupled_conflict(c);
}

std::optional<Realizability::CoupledConflict> Realizability::coupled_conflict(automata::Cube c) {
  if (!((c.pos | c.neg) & constraint_bits_)) return std::nullopt;
  // Each agent's box: the workspace shrunk by its clearance, cut to the
  // bounding boxes of the regions it must visit.
  std::vector<std::pair<Vec2, Vec2>> boxes;
  const auto& w = mission_.workspace;
  for (std::size_t a = 0; a < mission_.agents.size(); ++a) {
    const double R = mission_.agents[a].clearance_radius();
    Vec2 lo{w.xmin + R, w.ymin + R}, hi{w.xmax - R, w.ymax - R};
    const std::uint64_t inside = agent_literals(c, static_cast<int>(a)).first;
    for (std::size_t k = 0; k < impl_->inner.size(); ++k)
      if ((inside >> k & 1) && impl_->inner[k].size() >= 3) {
        const auto b = impl_->inner[k].bbox();
        lo = {std::max(lo.x, b.xmin()), std::max(lo.y, b.ymin())};
        hi = {std::min(hi.x, b.xmax()), std::min(hi.y, b.ymax())};
      }
    if (lo.x > hi.x || lo.y > hi.y) return std::nullopt;  // the agent's own literals already fail
    boxes.push_back({lo, hi});
  }
  for (std::size_t i = 0; i < mission_.propositions.size() && i < 64; ++i) {
    const auto& p = mission_.propositions[i];
    const bool pos = c.pos >> i & 1, neg = c.neg >> i & 1;
    if (p.is_region() || !(pos || neg)) continue;
    const auto r = barrier::constraint_range(mission_.constraints[static_cast<std::size_t>(p.constraint)], boxes);
    if ((pos && r.hi < 0) || (neg && r.lo >= 0)) return CoupledConflict{i, pos, r.lo, r.hi};
  }
  return std::nullopt;
}

bool Realizability::visit_implies_outside(int agent, std::uint64_t visit, std::size_t slot) {
  const std::size_t a = static_cast<std::size_t>(agent);
  if (!visit || impl_->outer[a][slot].size() < 3 || impl_->workspace[a].size() < 3) return false;
  PolygonSet set(impl_->workspace[a]);
  for (std::size_t k = 0; k < impl_->inner.size(); ++k)
    if (visit >> k & 1) {
      if (impl_->inner[k].size() < 3) return false;
      set.intersection(impl_->inner[k]);
    }
  set.intersection(impl_->outer[a][slot]);
  return set.is_empty();
}

}  // namespace ltl2cbf::geometry
