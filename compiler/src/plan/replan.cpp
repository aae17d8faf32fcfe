#include "ltl2cbf/plan/replan.hpp"

#include <algorithm>
#include <cstdint>
#include <iomanip>
#include <sstream>
#include <string>

#include "ltl2cbf/automata/start_at.hpp"

namespace ltl2cbf::plan {

namespace {

/// The proposition "agent a in region r", appended when the mission lacks it.
std::uint32_t region_proposition(mission::Mission& m, std::size_t a, std::size_t r) {
  for (std::size_t p = 0; p < m.propositions.size(); ++p)
    if (m.propositions[p].agent == static_cast<int>(a) && m.propositions[p].region == static_cast<int>(r))
      return static_cast<std::uint32_t>(p);
  mission::Proposition p;
  p.name = m.agents[a].name + "." + m.regions[r].name;
  p.agent = static_cast<int>(a);
  p.region = static_cast<int>(r);
  m.propositions.push_back(std::move(p));
  return static_cast<std::uint32_t>(m.propositions.size() - 1);
}

/// Whether proposition p's truth depends on agent a's position.
bool involves(const mission::Mission& m, const mission::Proposition& p, std::size_t a) {
  if (p.is_region()) return p.agent == static_cast<int>(a);
  const auto& h = m.constraints[static_cast<std::size_t>(p.constraint)].h;
  return h.depends_on(static_cast<int>(2 * a)) || h.depends_on(static_cast<int>(2 * a + 1));
}

/// What every letter from here must have: blocked regions (the mission's,
/// and the obstacles appended to `m`) empty of agents, lost agents'
/// propositions as they are now.
automata::Cube allowed(mission::Mission& m, const ReplanRequest& request) {
  automata::Cube keep;
  const std::size_t original = m.propositions.size();
  std::vector<std::size_t> blocked = request.changes.blocked;
  for (std::size_t k = 0; k < request.changes.obstacles.size(); ++k)
    blocked.push_back(m.regions.size() - request.changes.obstacles.size() + k);
  for (std::size_t r : blocked)
    for (std::size_t a = 0; a < m.agents.size(); ++a)
      keep = keep & automata::Cube::literal(region_proposition(m, a, r), false);
  const automata::Letter& now = request.trace.back();
  for (std::size_t a : request.changes.lost)
    for (std::size_t p = 0; p < original; ++p)
      if (involves(m, m.propositions[p], a)) keep = keep & automata::Cube::literal(p, now.test(p));
  return keep;
}

/// The literals of `letter`, by name ("r1.A, !r2.B").
std::string letter_text(const mission::Mission& m, const Letter& letter) {
  std::string text;
  for (const Literal& l : letter.literals())
    text += (text.empty() ? "" : ", ") + std::string(l.positive ? "" : "!") + m.propositions[l.proposition].name;
  return text.empty() ? "true" : text;
}

/// What the planner was told, after its reason: each change in force.
void note_changes(const mission::Mission& m, const ReplanRequest& request, const SourceBuffer& source,
                  Diagnostics& diagnostics) {
  for (std::size_t r : request.changes.blocked)
    diagnostics.note(&source, m.regions[r].range, "region " + m.regions[r].name + " is blocked for every agent");
  for (const mission::Region& r : request.changes.obstacles)
    diagnostics.note(&source, m.formula_range,
                     "obstacle " + r.name + " (reported while running) is blocked for every agent");
  const automata::Letter& now = request.trace.back();
  for (std::size_t k = 0; k < request.changes.lost.size(); ++k) {
    const std::size_t a = request.changes.lost[k];
    std::string fixed;
    for (std::size_t p = 0; p < m.propositions.size(); ++p)
      if (involves(m, m.propositions[p], a))
        fixed += (fixed.empty() ? "" : ", ") + m.propositions[p].name + (now.test(p) ? " true" : " false");
    diagnostics.note(&source, m.agents[a].range,
                     m.agents[a].name + " is lost" + lost_since_text(request.changes, k) +
                         ": its propositions keep their values (" + (fixed.empty() ? std::string("none") : fixed) +
                         ")");
  }
  for (const Letter& goal : request.changes.set_aside)
    if (std::all_of(goal.pos.begin(), goal.pos.end(), [&](std::uint32_t p) { return p < m.propositions.size(); }) &&
        std::all_of(goal.neg.begin(), goal.neg.end(), [&](std::uint32_t p) { return p < m.propositions.size(); }))
      diagnostics.note(&source, m.formula_range,
                       "the team stalled on " + letter_text(m, goal) + ", set aside as the first move from here");
}

}  // namespace

std::string lost_since_text(const WorldChanges& changes, std::size_t k) {
  if (k >= changes.lost_since.size()) return "";
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << changes.lost_since[k];
  return " since " + s.str() + " s";
}

std::optional<Replanned> replan(const mission::Mission& mission, const std::vector<PartAutomata>& parts,
                                const ReplanRequest& request, const SourceBuffer& source, Diagnostics& diagnostics,
                                const PlanOptions& options) {
  Replanned out;
  out.mission = mission;
  for (std::size_t a = 0; a < out.mission.agents.size(); ++a) {
    auto& agent = out.mission.agents[a];
    agent.start = {request.poses[3 * a], request.poses[3 * a + 1]};
    if (agent.dynamics == mission::Dynamics::Unicycle) agent.heading = request.poses[3 * a + 2];
  }
  out.mission.regions.insert(out.mission.regions.end(), request.changes.obstacles.begin(),
                             request.changes.obstacles.end());
  const automata::Cube keep = allowed(out.mission, request);
  if (!keep.satisfiable()) {
    diagnostics.error(&source, mission.formula_range,
                      "the changes contradict each other: a lost robot is in a blocked region");
    return std::nullopt;
  }
  std::vector<std::string> names;
  for (const auto& p : out.mission.propositions) names.push_back(p.name);
  for (const PartAutomata& part : parts) {
    const auto states = automata::states_after(part.automaton, request.trace);
    if (std::find(states.begin(), states.end(), true) == states.end()) {
      diagnostics.error(&source, mission.formula_range,
                        "no model of the formula starts with the trace observed so far: nothing to replan from");
      return std::nullopt;
    }
    PartAutomata started{automata::start_at(part.automaton, states, keep),
                         automata::start_at(part.negated, automata::states_after(part.negated, request.trace))};
    started.automaton.propositions = names;
    started.negated.propositions = names;
    out.parts.push_back(std::move(started));
  }
  const std::size_t said = diagnostics.all().size();
  PlanOptions held = options;
  held.held_agents.insert(held.held_agents.end(), request.changes.lost.begin(), request.changes.lost.end());
  // (A goal's literals over propositions appended for blocked regions say
  // nothing the blocked regions do not.)
  for (const Letter& goal : request.changes.set_aside) {
    std::vector<Literal> own;
    for (const Literal& l : goal.literals())
      if (l.proposition < mission.propositions.size()) own.push_back(l);
    if (!own.empty()) held.set_aside.push_back(to_cube(Letter::of(own)));
  }
  auto result = build_plan_in_parts(out.mission, out.parts, nullptr, source, diagnostics, held);
  if (!result) {
    note_changes(mission, request, source, diagnostics);
    return std::nullopt;
  }
  // A compiled plan whose robot has no way to its goal is a warning (the
  // mission's author sees it before running); here it is a plan the team
  // would stall in, so none.
  for (std::size_t k = said; k < diagnostics.all().size(); ++k) {
    const Diagnostic& d = diagnostics.all()[k];
    if (d.severity == Severity::Warning && d.message.rfind("no route", 0) == 0) {
      diagnostics.error(&source, mission.formula_range, "no plan from here: " + d.message);
      return std::nullopt;
    }
  }
  out.result = std::move(*result);
  return out;
}

}  // namespace ltl2cbf::plan
