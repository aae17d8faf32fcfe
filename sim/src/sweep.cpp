#include "ltl2cbf/sim/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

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

SweepRun one_run(const mission::Mission& m, const plan::Plan& plan,
                 const std::vector<automata::BuchiAutomaton>& automata, SimulationOptions o, std::uint64_t seed) {
  o.faults.seed = seed;
  o.progress = nullptr;
  const SimulationResult r = simulate(m, plan, automata, o);
  SweepRun run;
  run.seed = seed;
  run.safe = r.safety_violations == 0;
  run.completed = r.cycles >= o.cycles;
  run.min_body_gap = r.min_body_gap;
  run.time = r.time;
  run.stop_reason = run::to_string(r.stop_reason);
  if (!r.violations.empty()) run.first_problem = r.violations.front().what;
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

}  // namespace

SweepResult sweep(const mission::Mission& m, const plan::Plan& plan,
                  const std::vector<automata::BuchiAutomaton>& automata, const SweepOptions& o) {
  SweepResult out;
  out.runs.resize(o.runs);
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  std::mutex progress;
  auto work = [&] {
    for (std::size_t k = next++; k < o.runs; k = next++) {
      out.runs[k] = one_run(m, plan, automata, o.run, o.seed + k);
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
  std::size_t safe = 0, completed = 0;
  for (const SweepRun& r : out.runs) {
    safe += r.safe;
    completed += r.completed;
  }
  out.safe = wilson(safe, o.runs);
  out.completed = wilson(completed, o.runs);
  return out;
}

std::string sweep_json(const SweepResult& r) {
  nlohmann::json runs = nlohmann::json::array();
  for (const SweepRun& x : r.runs)
    runs.push_back({{"seed", x.seed},
                    {"safe", x.safe},
                    {"completed", x.completed},
                    {"min_body_gap", x.min_body_gap < 1e299 ? nlohmann::json(x.min_body_gap) : nlohmann::json()},
                    {"time", x.time},
                    {"stop_reason", x.stop_reason},
                    {"first_problem", x.first_problem}});
  return nlohmann::json{{"safe", proportion_json(r.safe)}, {"completed", proportion_json(r.completed)}, {"runs", runs}}
             .dump(1) +
         "\n";
}

std::string sweep_csv(const SweepResult& r) {
  std::string out = "seed,safe,completed,min_body_gap,time,stop_reason,first_problem\n";
  for (const SweepRun& x : r.runs) {
    std::string problem = "\"";
    for (char c : x.first_problem) problem += c == '"' ? std::string("\"\"") : std::string(1, c);
    char line[128];
    std::snprintf(line, sizeof line, "%llu,%d,%d,%.6g,%.4f,", static_cast<unsigned long long>(x.seed), x.safe,
                  x.completed, x.min_body_gap < 1e299 ? x.min_body_gap : -1.0, x.time);
    out += line + x.stop_reason + "," + problem + "\"\n";
  }
  return out;
}

std::string sweep_summary(const SweepResult& r) {
  return std::to_string(r.runs.size()) + " runs: " + proportion_text(r.safe, "kept every safety literal and body gap") +
         "; " + proportion_text(r.completed, "completed their cycles") + "\n";
}

}  // namespace ltl2cbf::sim
