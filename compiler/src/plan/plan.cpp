#include "ltl2cbf/plan/plan.hpp"

#include <algorithm>
#include <iterator>

namespace ltl2cbf::plan {

std::string problems_text(const Plan& plan) {
  return std::to_string(plan.prefix_problems.size()) + " prefix and " + std::to_string(plan.cycle_problems.size()) +
         " cycle problems";
}

std::string lasso_text(const mission::Mission& m, const Plan& plan) {
  auto name = [&](const Literal& l) { return std::string(l.positive ? "" : "!") + m.propositions[l.proposition].name; };
  auto goals = [&](const std::vector<ReachProblem>& problems) {
    std::string out;
    for (const ReachProblem& p : problems) {
      std::string goal;
      for (const Literal& l : p.goal.literals()) goal += (goal.empty() ? "" : " & ") + name(l);
      out += (out.empty() ? "" : ", ") + (goal.empty() ? std::string("true") : goal);
    }
    return out;
  };
  const std::string prefix = goals(plan.prefix_problems);
  std::string text = (prefix.empty() ? "" : prefix + "; ") + "cycle: " + goals(plan.cycle_problems);
  // What every problem keeps: where two plans of one mission differ when
  // their goals do not (a region blocked, an obstacle).
  std::vector<Literal> always;
  if (plan.num_problems() > 0) always = plan.problem(0).safe.literals();
  for (std::size_t j = 1; j < plan.num_problems(); ++j) {
    const Letter& safe = plan.problem(j).safe;
    std::erase_if(always, [&](const Literal& l) {
      return l.positive ? !safe.requires_true(l.proposition) : !safe.requires_false(l.proposition);
    });
  }
  constexpr std::size_t kShown = 12;
  for (std::size_t k = 0; k < std::min(always.size(), kShown); ++k)
    text += (k ? " & " : "; always: ") + name(always[k]);
  if (always.size() > kShown) text += " and " + std::to_string(always.size() - kShown) + " more";
  return text;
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

Letter Letter::restricted_to(const Bits& keep) const {
  Letter out;
  for (std::uint32_t i : pos)
    if (keep.test(i)) out.pos.push_back(i);
  for (std::uint32_t i : neg)
    if (keep.test(i)) out.neg.push_back(i);
  return out;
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
