#include "ltl2cbf/sim/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/support/number_text.hpp"

namespace ltl2cbf::sim {

Proportion wilson(std::size_t k, std::size_t n, double z) {
  Proportion p{k, n, 0, 1};
  if (n == 0) return p;
  // Wilson (1927): the interval of the proportions whose score test at z
  // accepts k of n.
  const double nn = static_cast<double>(n), phat = static_cast<double>(k) / nn, z2 = z * z;
  const double centre = (phat + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z * std::sqrt(phat * (1 - phat) / nn + z2 / (4 * nn * nn)) / (1 + z2 / nn);
  p.low = std::max(0.0, centre - half);
  p.high = std::min(1.0, centre + half);
  return p;
}

namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

/// The agent.region propositions some problem of `plan` keeps false.
std::vector<std::size_t> must_false_regions(const mission::Mission& m, const plan::Plan& plan) {
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < plan.num_problems(); ++j)
    for (const auto& l : plan.problem(j).safe.literals())
      if (!l.positive && m.propositions[l.proposition].is_region() &&
          std::find(out.begin(), out.end(), l.proposition) == out.end())
        out.push_back(l.proposition);
  std::sort(out.begin(), out.end());
  return out;
}

/// The smallest avoid level − h of each of `regions` at the steps where the
/// compiled plan's active problem keeps it false (NaN: never).
std::vector<double> clearances(const mission::Mission& m, const plan::Plan& plan, const SimulationResult& r,
                               const std::vector<std::size_t>& regions) {
  std::vector<double> least(regions.size(), kNone);
  for (const auto& sample : r.samples) {
    if (sample.plan != 0 || sample.problem >= plan.num_problems() || sample.h.size() < m.propositions.size()) continue;
    const auto& safe = plan.problem(sample.problem).safe;
    for (std::size_t k = 0; k < regions.size(); ++k) {
      if (std::find(safe.neg.begin(), safe.neg.end(), regions[k]) == safe.neg.end()) continue;
      const double c = barrier::avoid_level(m, regions[k]) - sample.h[regions[k]];
      if (std::isnan(least[k]) || c < least[k]) least[k] = c;
    }
  }
  return least;
}

SweepRun one_run(const mission::Mission& m, const plan::Plan& plan,
                 const std::vector<automata::BuchiAutomaton>& automata, SimulationOptions o, std::uint64_t seed,
                 const std::vector<std::size_t>& regions) {
  o.faults.seed = seed;
  o.progress = nullptr;
  const SimulationResult r = simulate(m, plan, automata, o);
  SweepRun run;
  run.seed = seed;
  run.safe = r.safety_violations == 0;
  run.completed = r.cycles >= o.cycles;
  run.min_body_gap = r.min_body_gap;
  run.time = r.time;
  run.cycle_time = r.cycles > 0 ? r.time / static_cast<double>(r.cycles) : 0.0;
  run.stop_reason = run::to_string(r.stop_reason);
  if (r.stop_reason == run::StopReason::kStalled) run.stall_cause = r.stall_report.substr(0, r.stall_report.find('\n'));
  if (!r.violations.empty()) run.first_problem = r.violations.front().what;
  run.clearance = clearances(m, plan, r, regions);
  return run;
}

std::string percent(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f %%", 100 * v);
  return b;
}

std::string proportion_text(const Proportion& p, const char* what) {
  return std::to_string(p.k) + " " + what + " (" + percent(p.n ? double(p.k) / double(p.n) : 0) + ", Wilson 95 % [" +
         percent(p.low) + ", " + percent(p.high) + "])";
}

nlohmann::json proportion_json(const Proportion& p) {
  return {{"k", p.k}, {"n", p.n}, {"wilson_low", p.low}, {"wilson_high", p.high}};
}

void rate(SweepResult& r) {
  std::size_t safe = 0, completed = 0;
  for (const SweepRun& x : r.runs) {
    safe += x.safe;
    completed += x.completed;
  }
  r.safe = wilson(safe, r.runs.size());
  r.completed = wilson(completed, r.runs.size());
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) && v < 1e299 ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

SweepResult sweep(const mission::Mission& m, const plan::Plan& plan,
                  const std::vector<automata::BuchiAutomaton>& automata, const SweepOptions& o) {
  SweepResult out;
  out.runs.resize(o.runs);
  const std::vector<std::size_t> regions = must_false_regions(m, plan);
  for (std::size_t i : regions) out.regions.push_back(m.propositions[i].name);
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  std::mutex progress;
  auto work = [&] {
    for (std::size_t k = next++; k < o.runs; k = next++) {
      out.runs[k] = one_run(m, plan, automata, o.run, o.seed + k, regions);
      if (o.progress) {
        const std::lock_guard<std::mutex> lock(progress);
        o.progress(++finished, o.runs);
      }
    }
  };
  const unsigned jobs = std::max(1u, std::min<unsigned>(o.jobs, static_cast<unsigned>(o.runs)));
  std::vector<std::thread> threads;
  for (unsigned j = 1; j < jobs; ++j) threads.emplace_back(work);
  work();
  for (auto& t : threads) t.join();
  rate(out);
  return out;
}

std::string sweep_json(const SweepResult& r) {
  nlohmann::json runs = nlohmann::json::array();
  for (const SweepRun& x : r.runs) {
    nlohmann::json clearance = nlohmann::json::object();
    for (std::size_t k = 0; k < r.regions.size() && k < x.clearance.size(); ++k)
      clearance[r.regions[k]] = number_or_null(x.clearance[k]);
    runs.push_back({{"seed", x.seed},
                    {"safe", x.safe},
                    {"completed", x.completed},
                    {"min_body_gap", number_or_null(x.min_body_gap)},
                    {"clearance", clearance},
                    {"time", x.time},
                    {"cycle_time", x.cycle_time},
                    {"stop_reason", x.stop_reason},
                    {"stall_cause", x.stall_cause},
                    {"first_problem", x.first_problem}});
  }
  return nlohmann::json{{"safe", proportion_json(r.safe)},
                        {"completed", proportion_json(r.completed)},
                        {"regions", r.regions},
                        {"runs", runs}}
             .dump(1) +
         "\n";
}

std::string sweep_csv(const SweepResult& r) {
  std::string out = "seed,safe,completed,min_body_gap,time,cycle_time,stop_reason,stall_cause,first_problem";
  for (const auto& name : r.regions) out += ",clearance_" + name;
  out += "\n";
  auto quoted = [](const std::string& text) {
    std::string q = "\"";
    for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  for (const SweepRun& x : r.runs) {
    char line[160];
    std::snprintf(line, sizeof line, "%llu,%d,%d,%.6g,%.4f,%.4f,", static_cast<unsigned long long>(x.seed), x.safe,
                  x.completed, x.min_body_gap < 1e299 ? x.min_body_gap : -1.0, x.time, x.cycle_time);
    out += line + x.stop_reason + "," + quoted(x.stall_cause) + "," + quoted(x.first_problem);
    for (std::size_t k = 0; k < r.regions.size(); ++k) {
      const double c = k < x.clearance.size() ? x.clearance[k] : kNone;
      std::snprintf(line, sizeof line, std::isnan(c) ? "," : ",%.6g", c);
      out += line;
    }
    out += "\n";
  }
  return out;
}

namespace {

/// A quantity over the runs (those where it was measured), sorted.
struct Distribution {
  std::string name, unit;
  std::vector<double> values;
  double quantile(double q) const {
    return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5)];
  }
};

std::vector<Distribution> distributions(const SweepResult& r) {
  std::vector<Distribution> out;
  auto add = [&](std::string name, std::string unit, auto value) {
    Distribution d{std::move(name), std::move(unit), {}};
    for (const SweepRun& x : r.runs) {
      const double v = value(x);
      if (std::isfinite(v) && v < 1e299) d.values.push_back(v);
    }
    std::sort(d.values.begin(), d.values.end());
    if (!d.values.empty()) out.push_back(std::move(d));
  };
  add("smallest gap between bodies", "m", [](const SweepRun& x) { return x.min_body_gap; });
  for (std::size_t k = 0; k < r.regions.size(); ++k)
    add("smallest clearance to " + r.regions[k] + " (kept false)", "m",
        [k](const SweepRun& x) { return k < x.clearance.size() ? x.clearance[k] : kNone; });
  add("time per cycle", "s", [](const SweepRun& x) { return x.cycle_time > 0 ? x.cycle_time : kNone; });
  return out;
}

std::string number(double v) { return short_text(v, 4); }

}  // namespace

std::string sweep_summary(const SweepResult& r) {
  std::string out = std::to_string(r.runs.size()) +
                    " runs: " + proportion_text(r.safe, "kept every safety literal and body gap") + "; " +
                    proportion_text(r.completed, "completed their cycles") + "\n";
  for (const Distribution& d : distributions(r))
    out += "  " + d.name + ": smallest " + number(d.values.front()) + " " + d.unit + ", 1st percentile " +
           number(d.quantile(0.01)) + ", median " + number(d.quantile(0.5)) + ", largest " + number(d.values.back()) +
           " " + d.unit + " (" + std::to_string(d.values.size()) + " runs)\n";
  std::map<std::string, std::size_t> stalls;
  for (const SweepRun& x : r.runs)
    if (!x.stall_cause.empty()) ++stalls[x.stall_cause];
  for (const auto& [cause, count] : stalls) out += "  stalled in " + std::to_string(count) + " runs: " + cause + "\n";
  return out;
}

namespace {

std::string escape_html(const std::string& text) {
  std::string e;
  for (char c : text) e += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return e;
}

/// One sweep's summary and histograms (inline SVG), headings at `level`.
std::string html_section(const SweepResult& r, int level) {
  const std::string h = "h" + std::to_string(level);
  std::string page = "<pre class=\"summary\">" + escape_html(sweep_summary(r)) + "</pre>\n";
  constexpr int kBins = 30, kWidth = 600, kHeight = 140;
  for (const Distribution& d : distributions(r)) {
    const double lo = d.values.front(), hi = d.values.back(), span = hi > lo ? hi - lo : 1.0;
    std::vector<std::size_t> bins(kBins, 0);
    for (double v : d.values)
      ++bins[std::min<std::size_t>(kBins - 1, static_cast<std::size_t>((v - lo) / span * kBins))];
    const std::size_t most = *std::max_element(bins.begin(), bins.end());
    page += "<" + h + ">" + escape_html(d.name) + " (" + d.unit + ")</" + h + ">\n<svg class=\"histogram\" width=\"" +
            std::to_string(kWidth) + "\" height=\"" + std::to_string(kHeight + 20) + "\">\n";
    for (int b = 0; b < kBins; ++b) {
      const std::size_t count = bins[static_cast<std::size_t>(b)];
      const double share = most ? static_cast<double>(count) / static_cast<double>(most) : 0;
      char bar[200];
      std::snprintf(bar, sizeof bar,
                    "<rect class=\"bar\" x=\"%d\" y=\"%.1f\" width=\"%d\" height=\"%.1f\"><title>%zu runs</title>"
                    "</rect>\n",
                    b * kWidth / kBins, kHeight * (1 - share), kWidth / kBins - 1, kHeight * share, count);
      page += bar;
    }
    page += "<text x=\"0\" y=\"" + std::to_string(kHeight + 14) + "\">" + number(lo) + "</text><text x=\"" +
            std::to_string(kWidth - 60) + "\" y=\"" + std::to_string(kHeight + 14) + "\">" + number(hi) +
            "</text>\n</svg>\n";
  }
  return page;
}

std::string html_page(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + escape_html(title) +
         "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:60em}"
         "svg{display:block;margin:0.5em 0 1.5em}rect.bar{fill:#4a78b5}text{font-size:11px}"
         "</style></head><body>\n<h1>" +
         escape_html(title) + "</h1>\n" + body + "</body></html>\n";
}

}  // namespace

std::string sweep_html(const SweepResult& r, const std::string& title) { return html_page(title, html_section(r, 2)); }

std::string sweep_html(const std::vector<std::pair<std::string, SweepResult>>& sections, const std::string& title) {
  std::string body;
  for (const auto& [heading, r] : sections) body += "<h2>" + escape_html(heading) + "</h2>\n" + html_section(r, 3);
  return html_page(title, body);
}

std::optional<SweepResult> read_sweep_json(const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("runs") || !j["runs"].is_array()) return std::nullopt;
  SweepResult r;
  try {
    for (const auto& name : j.value("regions", nlohmann::json::array())) r.regions.push_back(name.get<std::string>());
    for (const auto& x : j["runs"]) {
      SweepRun run;
      run.seed = x.at("seed").get<std::uint64_t>();
      run.safe = x.at("safe").get<bool>();
      run.completed = x.at("completed").get<bool>();
      run.min_body_gap = x.at("min_body_gap").is_null() ? 1e300 : x.at("min_body_gap").get<double>();
      run.time = x.at("time").get<double>();
      run.cycle_time = x.at("cycle_time").get<double>();
      run.stop_reason = x.at("stop_reason").get<std::string>();
      run.stall_cause = x.at("stall_cause").get<std::string>();
      run.first_problem = x.at("first_problem").get<std::string>();
      for (const auto& name : r.regions) {
        const auto& c = x.at("clearance").at(name);
        run.clearance.push_back(c.is_null() ? kNone : c.get<double>());
      }
      r.runs.push_back(std::move(run));
    }
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
  rate(r);
  return r;
}

SweepResult merge_sweeps(const std::vector<SweepResult>& parts) {
  SweepResult r;
  if (!parts.empty()) r.regions = parts.front().regions;
  for (const SweepResult& p : parts) r.runs.insert(r.runs.end(), p.runs.begin(), p.runs.end());
  rate(r);
  return r;
}

}  // namespace ltl2cbf::sim
