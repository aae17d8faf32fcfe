#include "ltl2cbf/dds/monitor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "ltl2cbf/support/number_text.hpp"

namespace ltl2cbf::dds {

LiveMonitor::LiveMonitor(const mission::Mission& m, const plan::Plan& plan,
                         const std::vector<automata::BuchiAutomaton>& automata, Node& node, const MonitorOptions& o)
    : mission_(m), node_(node), options_(o), plan_(m, plan, m.params.dt), plant_(m), watch_(m, plan_, automata) {
  recent_.resize(m.agents.size());
  if (!node.ok()) {
    error_ = node.error();
    return;
  }
  for (const auto& a : m.agents)
    pose_readers_.push_back(node.pose_reader(expand_topic(o.pose_topic, a.name), o.pose_type, default_qos()));
  state_reader_ = node.string_reader(o.state_topic, default_qos());
  if (!o.plan_topic.empty()) plan_reader_ = node.string_reader(o.plan_topic, plan_qos());
  if (node.sim_time()) clock_reader_ = node.clock_reader();
  if (!node.ok()) error_ = node.error();
}

void LiveMonitor::read_state(const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object() || !j.contains("t") || !j["t"].is_number()) return;
  const auto steps = j.value("steps", std::size_t{0});
  const auto cycles = j.value("cycles", std::size_t{0});
  if (starts_ == 0 || steps < last_steps_) {
    // A controller (re)started: its counts begin again.
    if (starts_ > 0) cycles_before_ += cycles_;
    ++starts_;
    if (j.contains("resumed_at") && j["resumed_at"].is_number()) resumed_at_.push_back(j["resumed_at"]);
  }
  last_steps_ = steps;
  cycles_ = cycles;
  StepToCheck step;
  step.t = j["t"];
  step.problem = problem_;
  // (A controller that names no plan_index: its plan is the compiled one
  // unless it says it replanned.)
  const std::size_t unnamed = j.value("plan", std::string("compiled")) == "compiled" ? 0 : 1;
  step.plan = j.value("plan_index", unnamed);
  const auto problem = j.value("problem", std::size_t{1});
  if (problem >= 1 && problem <= 1'000'000) step.problem = problem - 1;
  step.stale.assign(mission_.agents.size(), false);
  step.arrived = last_state_ = std::chrono::steady_clock::now();
  const std::string status = j.value("status", "");
  if (std::find(statuses_.begin(), statuses_.end(), status) == statuses_.end()) statuses_.push_back(status);
  if (j.contains("stale") && j["stale"].is_array())
    for (const auto& s : j["stale"]) {
      if (!s.is_string()) continue;
      if (std::find(stale_seen_.begin(), stale_seen_.end(), s) == stale_seen_.end()) stale_seen_.push_back(s);
      for (std::size_t a = 0; a < mission_.agents.size(); ++a)
        if (mission_.agents[a].name == s.get<std::string>()) step.stale[a] = true;
    }
  steps_.push_back(std::move(step));
  if (j.contains("stall") && j["stall"].is_string() && !j["stall"].get<std::string>().empty()) last_stall_ = j["stall"];
}

void LiveMonitor::read_plan(const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object() || !j.contains("plan_index") || !j["plan_index"].is_number_unsigned() || !j.contains("plan")) {
    bad_plans_.push_back("a message on " + options_.plan_topic + " that is not {plan_index, plan}");
    return;
  }
  const std::size_t k = j["plan_index"];
  const SourceBuffer source(options_.plan_topic, j["plan"].dump());
  Diagnostics d;
  auto file = plan::read_plan_json(source, *factory_, d);
  if (!file || file->mission.agents.size() != mission_.agents.size()) {
    bad_plans_.push_back("plan " + std::to_string(k) + ": " + (file ? "another team" : format_diagnostics(d)));
    return;
  }
  MadePlan& made = made_[k];
  made.file = std::move(*file);
  made.host = std::make_unique<sim::HostPlan>(made.file.mission, made.file.plan, mission_.params.dt);
  if (checking_plan_ == k) checking_plan_ = static_cast<std::size_t>(-1);  // (to be switched to it again)
}

void LiveMonitor::check_with_plan(std::size_t k) {
  if (k == checking_plan_) return;
  checking_plan_ = k;
  if (k == 0) {
    watch_.set_plan(mission_, plan_);
    return;
  }
  const auto made = made_.find(k);
  if (made == made_.end()) {
    watch_.forget_problems();
    ++unchecked_plans_;
    return;
  }
  watch_.set_plan(made->second.file.mission, *made->second.host);
}

void LiveMonitor::take() {
  for (std::size_t a = 0; a < pose_readers_.size(); ++a)
    for (const PoseSample& p : node_.take_poses(pose_readers_[a])) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) continue;
      auto& r = recent_[a];
      if (!r.empty() && p.stamp <= r.back().stamp) continue;  // (a repeat, or late)
      r.push_back(p);
      if (r.size() > 64) r.erase(r.begin());  // (enough for the steps still to check)
    }
  if (plan_reader_ >= 0)
    for (const auto& text : node_.take_strings(plan_reader_)) read_plan(text);
  for (const auto& text : node_.take_strings(state_reader_)) read_state(text);
  if (clock_reader_ >= 0) node_.take_clock(clock_reader_);
}

void LiveMonitor::observe(double t) {
  std::vector<double> poses(3 * recent_.size());
  for (std::size_t a = 0; a < recent_.size(); ++a) {
    const PoseSample* at = nullptr;  // the newest measured by t: one instant for the whole team
    for (const auto& p : recent_[a])
      if (p.stamp <= t + 1e-9) at = &p;
    if (!at) return;  // every robot seen once first
    poses[3 * a] = at->x;
    poses[3 * a + 1] = at->y;
    poses[3 * a + 2] = at->yaw;
  }
  if (t <= observed_t_) return;
  observed_t_ = t;
  plant_.set_poses(poses.data());
  watch_.observe(t, plant_, problem_);
  ++observations_;
}

void LiveMonitor::check_steps(bool wait) {
  const auto now = std::chrono::steady_clock::now();
  while (!steps_.empty()) {
    const StepToCheck& step = steps_.front();
    // With simulated time the robots' poses of a step are stamped at its tick.
    bool all = true;
    for (std::size_t a = 0; a < recent_.size() && node_.sim_time(); ++a)
      all = all && (step.stale[a] || (!recent_[a].empty() && recent_[a].back().stamp >= step.t - 1e-9));
    if (wait && !all && now - step.arrived < std::chrono::duration<double>(options_.sim_wait)) return;
    check_with_plan(step.plan);
    problem_ = step.problem;
    observe(step.t);
    steps_.pop_front();
  }
}

void LiveMonitor::run(const std::atomic<bool>& stop, double duration, std::size_t cycles) {
  const double start = node_.now();
  last_state_ = std::chrono::steady_clock::now();
  while (!stop) {
    node_.wait(steps_.empty() ? 0.02 : 0.005);
    take();
    check_steps(true);
    if ((duration > 0 && node_.now() - start >= duration) || (cycles > 0 && this->cycles() >= cycles)) break;
    const auto now = std::chrono::steady_clock::now();
    if (steps_.empty() && std::chrono::duration<double>(now - last_state_).count() > options_.silence) {
      // No controller: the latest instant every robot has been measured at.
      double t = 1e300;
      for (const auto& r : recent_) t = r.empty() ? -1e300 : std::min(t, r.back().stamp);
      observe(t);
    }
  }
  check_steps(false);  // the steps still waiting, on the poses there are
}

std::string LiveMonitor::report() const {
  std::string out = "monitor: " + std::to_string(observations_) + " observations, " + std::to_string(cycles()) +
                    " cycles, " + std::to_string(starts_) + " controller start" + (starts_ == 1 ? "" : "s");
  for (std::size_t k = 0; k < resumed_at_.size(); ++k)
    out += k == 0 ? " (resumed at R" + std::to_string(resumed_at_[k]) : ", R" + std::to_string(resumed_at_[k]);
  if (!resumed_at_.empty()) out += ")";
  out += "\nstatuses:";
  for (const auto& s : statuses_) out += " " + s;
  out += "\nstale robots:";
  if (stale_seen_.empty()) out += " none";
  for (const auto& s : stale_seen_) out += " " + s;
  out += "\nclosest bodies: " +
         (watch_.min_body_gap() < 1e299
              ? short_text(watch_.min_body_gap(), 4) + " m at t = " + short_text(watch_.min_body_gap_time(), 5) + " s"
              : std::string("-"));
  out += "\ntrace: " + std::string(watch_.trace_in_automaton() ? "every prefix extends to a model of the formula"
                                                               : "left the formula's automaton");
  if (!last_stall_.empty()) out += "\nlast stall: " + last_stall_;
  if (!made_.empty() || unchecked_plans_ > 0 || !bad_plans_.empty()) {
    out += "\nplans made while running: " + std::to_string(made_.size()) +
           " received, each step checked with its own plan's problems";
    if (unchecked_plans_ > 0)
      out += "; " + std::to_string(unchecked_plans_) + " switches to a plan not received (its problems unchecked)";
    for (const auto& b : bad_plans_) out += "\n  unreadable: " + b;
  }
  out += "\nviolations: " + std::to_string(watch_.violations().size());
  for (const auto& v : watch_.violations()) out += "\n  t = " + short_text(v.t, 6) + " s: " + v.what;
  return out + "\n";
}

}  // namespace ltl2cbf::dds
