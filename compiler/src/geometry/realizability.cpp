// The only translation unit that includes CGAL.
#include "ltl2cbf/geometry/realizability.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>

#include <cmath>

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
  Polygon workspace;
  std::vector<Polygon> inner, outer;  // per region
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
  impl_->workspace = from_points({{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}});
  slot_.assign(m.regions.size(), -1);
  for (const auto& p : m.propositions)
    if (p.is_region()) slot_[static_cast<std::size_t>(p.region)] = 0;
  for (std::size_t r = 0; r < m.regions.size(); ++r)
    if (slot_[r] == 0) {
      slot_[r] = static_cast<int>(used_regions_.size());
      used_regions_.push_back(r);
    }
  for (std::size_t r : used_regions_) {
    // Sound approximations of curved regions (barrier::inner_polygon / outer_polygon).
    impl_->inner.push_back(from_points(barrier::inner_polygon(m.regions[r], w, segments)));
    impl_->outer.push_back(from_points(barrier::outer_polygon(m.regions[r], w, segments)));
  }
}

Realizability::~Realizability() = default;

bool Realizability::realizable(std::uint64_t inside, std::uint64_t outside) {
  if (inside & outside) return false;
  const auto key = std::make_pair(inside, outside);
  if (auto it = memo_.find(key); it != memo_.end()) return it->second;
  PolygonSet set(impl_->workspace);
  for (std::size_t r = 0; r < impl_->inner.size() && !set.is_empty(); ++r) {
    if (inside >> r & 1) {
      if (impl_->inner[r].size() < 3) {
        set.clear();
        break;
      }
      set.intersection(impl_->inner[r]);
    }
  }
  for (std::size_t r = 0; r < impl_->outer.size() && !set.is_empty(); ++r)
    if ((outside >> r & 1) && impl_->outer[r].size() >= 3) set.difference(impl_->outer[r]);
  const bool ok = !set.is_empty();
  memo_.emplace(key, ok);
  return ok;
}

std::optional<Vec2> Realizability::witness(std::uint64_t inside, std::uint64_t outside) {
  if (!realizable(inside, outside)) return std::nullopt;
  // The grid point with the largest margin (min over the literals' h, with
  // the sign that the literal asks for); exact h values, not approximations.
  const auto& w = mission_.workspace;
  constexpr int kGrid = 64;
  std::optional<Vec2> best;
  double best_margin = -1e300;
  for (int i = 0; i <= kGrid; ++i)
    for (int j = 0; j <= kGrid; ++j) {
      const Vec2 p{w.xmin + (w.xmax - w.xmin) * i / kGrid, w.ymin + (w.ymax - w.ymin) * j / kGrid};
      double margin = 1e300;
      for (std::size_t k = 0; k < used_regions_.size(); ++k) {
        const Region& r = mission_.regions[used_regions_[k]];
        if (inside >> k & 1) margin = std::min(margin, barrier::value(r, p));
        if (outside >> k & 1) margin = std::min(margin, -barrier::value(r, p));
      }
      if (margin > best_margin) {
        best_margin = margin;
        best = p;
      }
    }
  return best;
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
    if ((inside | outside) && !realizable(inside, outside)) return false;
  }
  return true;
}

}  // namespace ltl2cbf::geometry
