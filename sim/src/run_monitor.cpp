#include "ltl2cbf/sim/run_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "ltl2cbf/barrier/region_barrier.hpp"
#include "ltl2cbf/support/number_text.hpp"

namespace ltl2cbf::sim {

RunMonitor::RunMonitor(const mission::Mission& m, const HostPlan& plan,
                       const std::vector<automata::BuchiAutomaton>& automata)
    : mission_(&m),
      plan_(&plan),
      letter_propositions_(m.propositions.size()),
      automaton_(automata),
      h_(m.propositions.size()),
      min_h_(m.propositions.size(), 1e300),
      max_h_(m.propositions.size(), -1e300),
      reported_(2 * m.propositions.size(), false) {
  for (const auto& agent : m.agents) max_radius_ = std::max(max_radius_, agent.radius);
}

void RunMonitor::set_plan(const mission::Mission& mission, const HostPlan& plan) {
  mission_ = &mission;
  plan_ = &plan;
  const std::size_t np = mission.propositions.size();
  h_.resize(np);
  min_h_.resize(np, 1e300);
  max_h_.resize(np, -1e300);
  reported_.resize(2 * np, false);
  problems_known_ = true;
}

void RunMonitor::observe(double now, const Plant& plant, std::size_t problem) {
  const auto& m = *mission_;
  const std::size_t np = m.propositions.size(), na = m.agents.size();
  centres_.resize(na);
  for (std::size_t a = 0; a < na; ++a) centres_[a] = plant.body_centre(a);
  Bits letter;
  for (std::size_t i = 0; i < np; ++i) {
    h_[i] = plan_->value(i, plant.points().data());
    min_h_[i] = std::min(min_h_[i], h_[i]);
    max_h_[i] = std::max(max_h_[i], h_[i]);
    if (h_[i] >= 0 && i < letter_propositions_) letter.set(i);
  }
  if (trace_.empty() || trace_.back() != letter) {
    trace_.push_back(letter);
    trace_times_.push_back(now);
    if (trace_in_automaton_ && !automaton_.read(letter)) {
      trace_in_automaton_ = false;
      violations_.push_back({now, "the trace left the formula's automaton: no model of the formula starts so"});
    }
  }
  // (A problem the plan does not have is a controller's report gone wrong:
  // its safety literals cannot be checked.)
  const bool known = problems_known_ && problem < plan_->num_problems();
  bool overlap = false;
  for (std::size_t k = 0; known && k < plan_->problem(problem).safe_count; ++k) {
    const auto& l = plan_->problem(problem).safe[k];
    const bool holds = l.sense > 0 ? h_[l.proposition] >= 0 : h_[l.proposition] < 0;
    const std::size_t key = 2 * l.proposition + (l.sense > 0);
    if (!holds && !reported_[key]) {
      reported_[key] = true;
      violations_.push_back({now, (l.sense > 0 ? "" : "!") + m.propositions[l.proposition].name +
                                      " was required during problem R" + std::to_string(problem + 1) +
                                      " but failed (h = " + std::to_string(h_[l.proposition]) + ")"});
    }
    const auto& prop = m.propositions[l.proposition];
    if (l.sense < 0 && prop.is_region()) {
      const std::size_t a = static_cast<std::size_t>(prop.agent);
      const auto& region = m.regions[static_cast<std::size_t>(prop.region)];
      const mission::Vec2 centre = centres_[a];
      double gap = barrier::distance_lower_bound(region, centre) - m.agents[a].radius;
      if (gap < 0) gap = barrier::distance(region, centre) - m.agents[a].radius;  // exact when close
      if (gap < 0) {
        overlap = true;
        if (!reported_overlap_)
          violations_.push_back({now, "the body of " + m.agents[a].name + " overlapped region " + region.name + " by " +
                                          short_text(-gap, 3) + " m"});
        reported_overlap_ = true;
      }
    }
  }
  const auto& w = m.workspace;
  for (std::size_t a = 0; a < na; ++a) {
    const mission::Vec2 c = centres_[a];
    const double rad = m.agents[a].radius;
    if (c.x - rad < w.xmin || c.x + rad > w.xmax || c.y - rad < w.ymin || c.y + rad > w.ymax) {
      if (!reported_overlap_) violations_.push_back({now, "the body of " + m.agents[a].name + " left the workspace"});
      reported_overlap_ = overlap = true;
    }
  }
  body_overlap_steps_ += overlap;
  // Gaps between bodies, from the pairs whose centres are within `reach`
  // plus the two largest radii: the smallest gap is among them once it is
  // at most `reach` (else `reach` doubles, up to the workspace's diagonal).
  bool collided = false;
  std::pair<std::uint32_t, std::uint32_t> first_overlap{0, 0};
  const double diagonal = std::hypot(w.xmax - w.xmin, w.ymax - w.ymin);
  double smallest = 1e300;
  for (double reach = 0.5; na > 1; reach *= 2) {
    close_pairs_.for_each(centres_, reach + 2 * max_radius_, [&](std::uint32_t a, std::uint32_t b) {
      const mission::Vec2 ca = centres_[a], cb = centres_[b];
      const double gap = std::hypot(ca.x - cb.x, ca.y - cb.y) - m.agents[a].radius - m.agents[b].radius;
      smallest = std::min(smallest, gap);
      if (gap < 0 && (!collided || std::make_pair(a, b) < first_overlap)) first_overlap = {a, b};  // reported in order
      collided = collided || gap < 0;
    });
    if (smallest <= reach || reach > diagonal) break;
  }
  if (collided && m.params.collisions && !reported_collision_) {
    violations_.push_back({now, "the bodies of " + m.agents[first_overlap.first].name + " and " +
                                    m.agents[first_overlap.second].name + " overlapped"});
    reported_collision_ = true;
  }
  if (smallest < min_body_gap_) {
    min_body_gap_ = smallest;
    min_body_gap_time_ = now;
  }
  collision_steps_ += collided;
}

}  // namespace ltl2cbf::sim
