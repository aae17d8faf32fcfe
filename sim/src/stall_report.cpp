#include "ltl2cbf/sim/stall_report.hpp"

#include <algorithm>

#include "ltl2cbf/barrier/region_barrier.hpp"
#include "ltl2cbf/support/number_text.hpp"

namespace ltl2cbf::sim {
namespace {

std::string where(const SourceBuffer* source, SourceRange range) {
  if (!source || range.end <= range.begin) return "";  // (an obstacle reported while running)
  return ", line " + std::to_string(source->position(range.begin).line);
}

}  // namespace

std::string stall_report(const mission::Mission& m, const HostPlan& host, const HostExecutor& exec, const Plant& plant,
                         const SourceBuffer* source) {
  const auto& p = host.problem(exec.problem());
  std::string out = "problem R" + std::to_string(exec.problem() + 1) + ":";
  const double* x = plant.points().data();
  for (std::size_t i = 0; i < p.goal_count; ++i) {
    const auto& l = p.goal[i];
    const double ell = exec.literal(l, x), target = exec.target(l);
    if (ell >= target) continue;
    const auto& prop = m.propositions[l.proposition];
    out += " goal " + std::string(l.sense > 0 ? "" : "!") + prop.name + " not reached (" + short_text(ell, 4) + " of " +
           short_text(target, 4) + ")";
    if (prop.is_region()) {
      const std::size_t a = static_cast<std::size_t>(prop.agent);
      out += ", " + m.agents[a].name + " at (" + short_text(x[2 * a], 4) + ", " + short_text(x[2 * a + 1], 4) + ")";
    }
    out += ";";
  }
  out += " blocked by:";
  std::vector<std::string> rows;  // each blocking row once
  if (exec.blocking_count() == 0) out += " no row at this step (the robots go back and forth; see the CSV)";
  for (int k = 0; k < exec.blocking_count(); ++k) {
    const rt::RowTag t = exec.blocking(k);
    std::string row;
    switch (t.kind) {
      case rt::RowKind::kReach: row += " the composite reach row"; break;
      case rt::RowKind::kGoal:
      case rt::RowKind::kSafe: {
        const auto& l = t.kind == rt::RowKind::kGoal ? p.goal[t.index] : p.safe[t.index];
        const auto& prop = m.propositions[l.proposition];
        row += std::string(t.kind == rt::RowKind::kGoal ? " goal " : " keep ") + (l.sense > 0 ? "" : "!") + prop.name;
        if (prop.is_region())
          row += " (region " + m.regions[static_cast<std::size_t>(prop.region)].name +
                 where(source, m.regions[static_cast<std::size_t>(prop.region)].range) + ")";
        else
          row += " (constraint " + prop.name +
                 where(source, m.constraints[static_cast<std::size_t>(prop.constraint)].range) + ")";
        break;
      }
      case rt::RowKind::kWorkspace:
        row += " the workspace's " +
               std::string(t.other == 0   ? "left"
                           : t.other == 1 ? "right"
                           : t.other == 2 ? "bottom"
                                          : "top") +
               " edge for " + m.agents[t.index].name;
        break;
      case rt::RowKind::kCollision:
        row += " collision avoidance " + m.agents[t.index].name + "/" + m.agents[t.other].name;
        break;
      case rt::RowKind::kSpeed:
        row += " the speed limit of " + m.agents[t.index].name + " (agent " + m.agents[t.index].name +
               where(source, m.agents[t.index].range) + ")";
        break;
    }
    if (std::find(rows.begin(), rows.end(), row) == rows.end()) rows.push_back(row);
  }
  for (std::size_t k = 0; k < rows.size(); ++k) out += (k ? "," : "") + rows[k];
  // What a user can change: a region to avoid on the straight way to a goal
  // (where a route would have gone around it).
  for (std::size_t i = 0; i < p.goal_count; ++i) {
    const auto& l = p.goal[i];
    const auto& prop = m.propositions[l.proposition];
    if (l.sense < 0 || !prop.is_region() || exec.literal(l, x) >= exec.target(l)) continue;
    const std::size_t a = static_cast<std::size_t>(prop.agent);
    const auto& goal = m.regions[static_cast<std::size_t>(prop.region)];
    mission::Vec2 aim{0, 0};
    const auto outline = barrier::outline(goal, m.workspace);
    for (const auto& v : outline)
      aim = {aim.x + v.x / static_cast<double>(outline.size()), aim.y + v.y / static_cast<double>(outline.size())};
    for (std::size_t k = 0; k < p.safe_count; ++k) {
      const auto& s = p.safe[k];
      const auto& sp = m.propositions[s.proposition];
      if (s.sense > 0 || !sp.is_region() || sp.agent != prop.agent) continue;
      const auto& obstacle = m.regions[static_cast<std::size_t>(sp.region)];
      bool crosses = false;
      for (int q = 1; q <= 64 && !crosses; ++q) {
        const mission::Vec2 pt{x[2 * a] + (aim.x - x[2 * a]) * q / 64, x[2 * a + 1] + (aim.y - x[2 * a + 1]) * q / 64};
        crosses = barrier::distance(obstacle, pt) <= m.agents[a].clearance_radius();
      }
      if (!crosses) continue;
      const std::string line = where(source, obstacle.range);
      out += "; the straight way from " + m.agents[a].name + " to " + goal.name + " crosses region " + obstacle.name +
             (line.empty() ? "" : " (" + line.substr(2) + ")") +
             (exec.route(static_cast<int>(a)) ? " (it is on a route: see the plan's routes)"
              : m.params.plans_routes()
                  ? " and the plan has no route around it (the compiler found none for its body: see its warning)"
                  : " and the plan has no route around it (param routes = 1 plans one)");
    }
  }
  return out;
}

}  // namespace ltl2cbf::sim
