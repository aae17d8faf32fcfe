#include "ltl2cbf/sim/report.hpp"

#include "ltl2cbf_rt/host/to_string.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace ltl2cbf::sim {

namespace {

/// The header csv_text writes for `m`, and the number of pose columns.
std::string csv_header(const mission::Mission& m, std::size_t& pose_size) {
  std::string header = "t";
  pose_size = 0;
  for (const auto& a : m.agents) {
    header += "," + a.name + ".x," + a.name + ".y";
    pose_size += 2;
    if (a.dynamics == mission::Dynamics::Unicycle) header += "," + a.name + ".theta", ++pose_size;
  }
  header += ",problem,plan";
  for (const auto& p : m.propositions) header += ",h_" + p.name;
  return header + ",status,replan";
}

constexpr const char* kReplanSeparator = " || ";

/// A replan as the CSV's replan column writes it: "3.000 s (26.4 ms): EVENT
/// | FROM => TO" (TO: "(no plan)" when none was made).
std::string replan_field(const run::Replan& rp) {
  char head[64];
  std::snprintf(head, sizeof head, "%.3f s (%.1f ms): ", rp.t, rp.milliseconds);
  return head + rp.event + " | " + rp.from_lasso + " => " + (rp.ok ? rp.lasso : std::string("(no plan)"));
}

/// replan_field read back; nothing when `text` is not one.
std::optional<run::Replan> parse_replan_field(const std::string& text) {
  run::Replan rp;
  char* stop = nullptr;
  rp.t = std::strtod(text.c_str(), &stop);
  const std::size_t time_end = static_cast<std::size_t>(stop - text.c_str());
  if (time_end == 0 || text.compare(time_end, 4, " s (") != 0) return std::nullopt;
  rp.milliseconds = std::strtod(text.c_str() + time_end + 4, &stop);
  const std::size_t head = static_cast<std::size_t>(stop - text.c_str());
  const std::size_t bar = text.find(" | "), arrow = text.find(" => ");
  if (text.compare(head, 6, " ms): ") != 0 || bar == std::string::npos || arrow == std::string::npos || arrow < bar ||
      bar < head || !std::isfinite(rp.t) || !std::isfinite(rp.milliseconds))
    return std::nullopt;
  rp.event = text.substr(head + 6, bar - head - 6);
  rp.from_lasso = text.substr(bar + 3, arrow - bar - 3);
  rp.lasso = text.substr(arrow + 4);
  rp.ok = rp.lasso != "(no plan)";
  if (!rp.ok) rp.lasso.clear();
  return rp;
}

/// A CSV field: quoted (RFC 4180) when it holds a comma or a quote.
std::string quoted(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// The last field of a row (from `pos` to its end), unquoted; nothing when a quote is unbalanced.
std::optional<std::string> unquoted(const std::string& row, std::size_t pos) {
  if (pos >= row.size() || row[pos] != '"') return row.substr(pos);
  std::string out;
  for (std::size_t i = pos + 1; i < row.size(); ++i) {
    if (row[i] != '"') {
      out += row[i];
    } else if (i + 1 < row.size() && row[i + 1] == '"') {
      out += '"';
      ++i;
    } else {
      return i + 1 == row.size() ? std::optional<std::string>(out) : std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace

std::string csv_text(const mission::Mission& m, const SimulationResult& r) {
  std::ostringstream out;
  std::size_t pose_size = 0;
  out << csv_header(m, pose_size) << '\n';
  // Each replan goes on the first sample at or after it.
  std::vector<std::string> replans(r.samples.size());
  std::size_t at = 0;
  for (const auto& rp : r.replans) {
    while (at + 1 < r.samples.size() && r.samples[at].t < rp.t - 1e-9) ++at;
    if (at < replans.size()) replans[at] += (replans[at].empty() ? "" : kReplanSeparator) + replan_field(rp);
  }
  char buf[64];
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const Sample& s = r.samples[k];
    std::snprintf(buf, sizeof buf, "%.4f", s.t);
    out << buf;
    for (double v : s.pose) {
      std::snprintf(buf, sizeof buf, ",%.6g", v);
      out << buf;
    }
    out << ',' << s.problem + 1 << ',' << s.plan;
    for (double v : s.h) {
      std::snprintf(buf, sizeof buf, ",%.6g", v);
      out << buf;
    }
    out << ',' << rt::to_string(s.status) << ',' << quoted(replans[k]) << '\n';
  }
  return out.str();
}

namespace {

/// One sample's number fields into `s`; false with the error reported.
bool number_field(const SourceBuffer& csv, SourceRange range, const std::string& value, std::size_t field,
                  std::size_t pose_size, Sample& s, Diagnostics& d) {
  char* stop = nullptr;
  const double v = std::strtod(value.c_str(), &stop);
  if (value.empty() || stop != value.c_str() + value.size()) {
    d.error(&csv, range, "expected a number, found '" + value + "'");
    return false;
  }
  const bool whole = v == std::floor(v) && v <= 1e9;
  if (field == 0) {
    s.t = v;
  } else if (field <= pose_size) {
    s.pose.push_back(v);
  } else if (field == pose_size + 1) {
    if (!whole || v < 1) {
      d.error(&csv, range, "expected a problem number (1, 2, ...), found '" + value + "'");
      return false;
    }
    s.problem = static_cast<std::size_t>(v) - 1;
  } else if (field == pose_size + 2) {
    if (!whole || v < 0) {
      d.error(&csv, range, "expected a plan number (0 for the compiled plan, 1, ...), found '" + value + "'");
      return false;
    }
    s.plan = static_cast<std::size_t>(v);
  } else {
    s.h.push_back(v);
  }
  return true;
}

bool status_field(const SourceBuffer& csv, SourceRange range, const std::string& value, Sample& s, Diagnostics& d) {
  for (int k = 0; k <= static_cast<int>(rt::StepStatus::kInvalidInput); ++k)
    if (value == rt::to_string(static_cast<rt::StepStatus>(k))) {
      s.status = static_cast<rt::StepStatus>(k);
      return true;
    }
  d.error(&csv, range, "expected an executor status (tracking, switched, reach_relaxed, ...), found '" + value + "'");
  return false;
}

/// The replan column's replans into `replans`; false with the error reported.
bool replan_fields(const SourceBuffer& csv, SourceRange range, const std::string& row, std::size_t pos,
                   std::vector<run::Replan>* replans, Diagnostics& d) {
  const auto text = unquoted(row, pos);
  if (!text) {
    d.error(&csv, range, "the replan field's quotes are not closed");
    return false;
  }
  for (std::size_t from = 0; !text->empty() && from <= text->size();) {
    std::size_t to = text->find(kReplanSeparator, from);
    if (to == std::string::npos) to = text->size();
    const auto rp = parse_replan_field(text->substr(from, to - from));
    if (!rp) {
      d.error(&csv, range, "expected a replan (TIME s (MS ms): EVENT | LASSO => LASSO), found '" + *text + "'");
      return false;
    }
    if (replans) replans->push_back(*rp);
    from = to + std::string(kReplanSeparator).size();
  }
  return true;
}

}  // namespace

std::optional<std::vector<Sample>> read_csv(const mission::Mission& m, const SourceBuffer& csv, Diagnostics& d,
                                            std::vector<run::Replan>* replans) {
  const std::string& text = csv.text();
  std::size_t pose_size = 0;
  const std::string header = csv_header(m, pose_size);
  const std::size_t fields = 1 + pose_size + 2 + m.propositions.size() + 2;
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
    while (true) {
      const bool last = field + 1 == fields;  // (the replan text may hold commas)
      const std::size_t comma = last ? std::string::npos : row.find(',', pos);
      const std::string value = row.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
      const SourceRange range{at + pos, at + pos + std::max<std::size_t>(value.size(), 1)};
      const bool ok = last                  ? replan_fields(csv, range, row, pos, replans, d)
                      : field + 2 == fields ? status_field(csv, range, value, s, d)
                      : field < fields      ? number_field(csv, range, value, field, pose_size, s, d)
                                            : true;
      if (!ok) return std::nullopt;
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
  if (o.faults.any()) {
    out += "faults injected: " + faults_text(o.faults);
    add(std::snprintf(line, sizeof line, "; %d of %zu control steps lost\n", r.dropped_steps, r.steps));
  }
  if (o.faults.any() || m.params.uncertainty.any()) out += declared_text(m) + "\n";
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
