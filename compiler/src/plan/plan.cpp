#include "ltl2cbf/plan/plan.hpp"

#include <algorithm>
#include <iterator>

namespace ltl2cbf::plan {

std::string problems_text(const Plan& plan) {
  return std::to_string(plan.prefix_problems.size()) + " prefix and " + std::to_string(plan.cycle_problems.size()) +
         " cycle problems";
}

Letter to_letter(const automata::Cube& c) {
  Letter l;
  c.pos.for_each([&](std::size_t i) { l.pos.push_back(static_cast<std::uint32_t>(i)); });
  c.neg.for_each([&](std::size_t i) { l.neg.push_back(static_cast<std::uint32_t>(i)); });
  return l;
}

automata::Cube to_cube(const Letter& l) {
  automata::Cube c;
  for (std::uint32_t i : l.pos) c.pos.set(i);
  for (std::uint32_t i : l.neg) c.neg.set(i);
  return c;
}

bool Letter::requires_true(std::uint32_t i) const { return std::binary_search(pos.begin(), pos.end(), i); }
bool Letter::requires_false(std::uint32_t i) const { return std::binary_search(neg.begin(), neg.end(), i); }

std::vector<Literal> Letter::literals() const {
  std::vector<Literal> out;
  std::size_t a = 0, b = 0;
  while (a < pos.size() || b < neg.size()) {
    if (b == neg.size() || (a < pos.size() && pos[a] <= neg[b]))
      out.push_back({pos[a++], true});
    else
      out.push_back({neg[b++], false});
  }
  return out;
}

Letter Letter::of(const std::vector<Literal>& literals) {
  Letter l;
  for (const Literal& x : literals) (x.positive ? l.pos : l.neg).push_back(x.proposition);
  for (auto* v : {&l.pos, &l.neg}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  return l;
}

std::vector<RegionRole> region_roles(const mission::Mission& m, const Plan& plan) {
  std::vector<RegionRole> role(m.regions.size(), RegionRole::Free);
  auto mark = [&](const std::vector<std::uint32_t>& literals, RegionRole r) {
    for (std::uint32_t i : literals)
      if (i < m.propositions.size() && m.propositions[i].is_region()) {
        auto& current = role[static_cast<std::size_t>(m.propositions[i].region)];
        if (current != RegionRole::Goal) current = r;
      }
  };
  for (std::size_t j = 0; j < plan.num_problems(); ++j) mark(plan.problem(j).safe.neg, RegionRole::Avoid);
  for (std::size_t j = 0; j < plan.num_problems(); ++j) mark(plan.problem(j).goal.pos, RegionRole::Goal);
  return role;
}

ReachProblem make_problem(const Letter& from, const Letter& to) {
  auto difference = [](const std::vector<std::uint32_t>& x, const std::vector<std::uint32_t>& y) {
    std::vector<std::uint32_t> out;
    std::set_difference(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(out));
    return out;
  };
  auto intersection = [](const std::vector<std::uint32_t>& x, const std::vector<std::uint32_t>& y) {
    std::vector<std::uint32_t> out;
    std::set_intersection(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(out));
    return out;
  };
  ReachProblem p;
  p.from = from;
  p.to = to;
  p.goal = {difference(to.pos, from.pos), difference(to.neg, from.neg)};
  p.safe = {intersection(to.pos, from.pos), intersection(to.neg, from.neg)};
  return p;
}

}  // namespace ltl2cbf::plan
