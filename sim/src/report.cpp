#include "ltl2cbf/sim/report.hpp"

#include "ltl2cbf_rt/host/to_string.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace ltl2cbf::sim {

std::string csv_text(const mission::Mission& m, const SimulationResult& r) {
  std::ostringstream out;
  out << "t";
  for (const auto& a : m.agents) {
    out << ',' << a.name << ".x," << a.name << ".y";
    if (a.dynamics == mission::Dynamics::Unicycle) out << ',' << a.name << ".theta";
  }
  out << ",problem";
  for (const auto& p : m.propositions) out << ",h_" << p.name;
  out << ",status\n";
  char buf[64];
  for (const auto& s : r.samples) {
    std::snprintf(buf, sizeof buf, "%.4f", s.t);
    out << buf;
    for (double v : s.pose) {
      std::snprintf(buf, sizeof buf, ",%.6g", v);
      out << buf;
    }
    out << ',' << s.problem + 1;
    for (double v : s.h) {
      std::snprintf(buf, sizeof buf, ",%.6g", v);
      out << buf;
    }
    out << ',' << rt::to_string(s.status) << '\n';
  }
  return out.str();
}

std::optional<std::vector<Sample>> read_csv(const mission::Mission& m, const SourceBuffer& csv, Diagnostics& d) {
  const std::string& text = csv.text();
  // The header csv_text writes for this mission.
  std::string header = "t";
  std::size_t pose_size = 0;
  for (const auto& a : m.agents) {
    header += "," + a.name + ".x," + a.name + ".y";
    pose_size += 2;
    if (a.dynamics == mission::Dynamics::Unicycle) header += "," + a.name + ".theta", ++pose_size;
  }
  header += ",problem";
  for (const auto& p : m.propositions) header += ",h_" + p.name;
  header += ",status";
  std::vector<Sample> out;
  std::size_t line_start = 0;
  for (std::size_t line = 0; line_start < text.size(); ++line) {
    std::size_t end = text.find('\n', line_start);
    if (end == std::string::npos) end = text.size();
    std::string row = text.substr(line_start, end - line_start);
    if (!row.empty() && row.back() == '\r') row.pop_back();
    const std::size_t at = line_start;
    line_start = end + 1;
    if (line == 0) {
      if (row != header) {
        d.error(
            &csv, {at, at + row.size()},
            "this is not a run of mission '" + m.name + "': expected the header of 'ltl2cbf simulate --csv' for it");
        return std::nullopt;
      }
      continue;
    }
    if (row.empty()) continue;
    Sample s;
    std::size_t field = 0, pos = 0;
    const std::size_t fields = 1 + pose_size + 1 + m.propositions.size() + 1;
    while (true) {
      std::size_t comma = row.find(',', pos);
      const std::string value = row.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
      const SourceRange range{at + pos, at + pos + std::max<std::size_t>(value.size(), 1)};
      if (field + 1 == fields) {
        bool known = false;
        for (int k = 0; k <= static_cast<int>(rt::StepStatus::kInvalidInput); ++k)
          if (value == rt::to_string(static_cast<rt::StepStatus>(k)))
            s.status = static_cast<rt::StepStatus>(k), known = true;
        if (!known) {
          d.error(&csv, range,
                  "expected an executor status (tracking, switched, reach_relaxed, ...), found '" + value + "'");
          return std::nullopt;
        }
      } else if (field < fields) {
        char* stop = nullptr;
        const double v = std::strtod(value.c_str(), &stop);
        if (value.empty() || stop != value.c_str() + value.size()) {
          d.error(&csv, range, "expected a number, found '" + value + "'");
          return std::nullopt;
        }
        if (field == 0)
          s.t = v;
        else if (field <= pose_size)
          s.pose.push_back(v);
        else if (field == pose_size + 1) {
          if (v < 1 || v > 1e9 || v != std::floor(v)) {
            d.error(&csv, range, "expected a problem number (1, 2, ...), found '" + value + "'");
            return std::nullopt;
          }
          s.problem = static_cast<std::size_t>(v) - 1;
        } else
          s.h.push_back(v);
      }
      ++field;
      if (comma == std::string::npos) break;
      pos = comma + 1;
    }
    if (field != fields) {
      d.error(&csv, {at, at + row.size()},
              "expected " + std::to_string(fields) + " fields, found " + std::to_string(field));
      return std::nullopt;
    }
    out.push_back(std::move(s));
  }
  if (out.empty()) {
    d.file_error(&csv, "the run has no steps");
    return std::nullopt;
  }
  return out;
}

std::string report_text(const mission::Mission& m, const SimulationResult& r, const SimulationOptions& o) {
  std::string out;
  char line[512];
  auto add = [&](int n) { out.append(line, static_cast<std::size_t>(std::min<int>(n, sizeof line - 1))); };
  add(std::snprintf(line, sizeof line, "simulated %.2f s (%zu steps of %g s): %zu of %zu cycles completed\n", r.time,
                    r.steps, o.dt > 0 ? o.dt : m.params.dt, r.cycles, o.cycles));
  std::size_t next_replan = 0;
  // Each replan where it happened, before the problems that started after it.
  auto replans_until = [&](double t) {
    for (; next_replan < r.replans.size() && r.replans[next_replan].t <= t + 1e-9; ++next_replan) {
      const auto& rp = r.replans[next_replan];
      if (rp.ok) {
        add(std::snprintf(line, sizeof line, "replanned at %.2f s (%s) in %.1f ms: %s\n", rp.t, rp.event.c_str(),
                          rp.milliseconds, rp.note.c_str()));
        continue;
      }
      add(std::snprintf(line, sizeof line,
                        "no plan from here at %.2f s (%s), found in %.1f ms; the team holds where it is:\n", rp.t,
                        rp.event.c_str(), rp.milliseconds));
      out += rp.note;
      if (!rp.note.empty() && rp.note.back() != '\n') out += "\n";
    }
  };
  for (const auto& pr : r.problems) {
    replans_until(pr.start);
    if (pr.end < 0)
      add(std::snprintf(line, sizeof line, "  R%-3zu started at %8.2f s, still running (bound %.1f s)\n",
                        pr.problem + 1, pr.start, pr.bound));
    else
      add(std::snprintf(line, sizeof line, "  R%-3zu %8.2f s to %8.2f s: %7.2f s (bound %.1f s%s)\n", pr.problem + 1,
                        pr.start, pr.end, pr.end - pr.start, pr.bound,
                        pr.relaxed ? "; reach row relaxed, so it does not apply" : ""));
  }
  replans_until(r.time);
  if (r.stop_reason == StopReason::kNoPlan)
    out += "the run ends: no plan from where the team is under the facts in force (no_plan)\n";
  if (r.first_pass_time >= 0 && r.first_pass_shortest > 0)
    add(std::snprintf(
        line, sizeof line,
        "navigation: the prefix and the first cycle took %.2f s; the robots' shortest paths at their speed "
        "limits take %.2f s (%.2fx)\n",
        r.first_pass_time, r.first_pass_shortest, r.first_pass_time / r.first_pass_shortest));
  out += "barrier values over the run (min / max of h):\n";
  for (std::size_t i = 0; i < m.propositions.size(); ++i)
    add(std::snprintf(line, sizeof line, "  h_%-12s %10.4g / %-10.4g\n", m.propositions[i].name.c_str(), r.min_h[i],
                      r.max_h[i]));
  add(std::snprintf(line, sizeof line,
                    "QP: %d steps with the reach row relaxed, %d with safety rows relaxed (recovery), %d frozen, "
                    "%d stalled\n",
                    r.relaxed_steps, r.safety_relaxed_steps, r.frozen_steps, r.stalled_steps));
  if (m.agents.size() > 1)
    add(std::snprintf(line, sizeof line, "bodies: smallest gap between two bodies %.4f m (at %.2f s)%s\n",
                      r.min_body_gap, r.min_body_gap_time, m.params.collisions ? "" : "; collision avoidance is off"));
  add(std::snprintf(line, sizeof line,
                    "checked %d times per step: %d substeps with a body in a region it must avoid or outside the "
                    "workspace, %d with bodies overlapping\n",
                    std::max(1, o.substeps), r.body_overlap_steps, r.collision_steps));
  bool unicycles = false;
  for (const auto& a : m.agents) unicycles = unicycles || a.dynamics == mission::Dynamics::Unicycle;
  if (unicycles)
    add(std::snprintf(line, sizeof line, "actuators: %d of %zu steps beyond the wheel limits\n", r.actuator_exceedances,
                      r.steps));
  add(std::snprintf(line, sizeof line, "trace: %zu letters; %s; %s\n", r.trace.size(),
                    r.trace_in_automaton ? "every prefix agrees with the formula's automaton" : "LEFT the automaton",
                    r.lasso_satisfies ? "with its last cycle repeated it satisfies the formula"
                                      : "no completed cycle satisfies the formula when repeated"));
  for (const auto& v : r.violations) {
    add(std::snprintf(line, sizeof line, "violation at %.2f s: ", v.t));
    out += v.what + "\n";
  }
  return out;
}

}  // namespace ltl2cbf::sim
