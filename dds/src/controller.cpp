#include "ltl2cbf/dds/controller.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "ltl2cbf/plan/plan_file.hpp"
#include "ltl2cbf/sim/events.hpp"
#include "ltl2cbf/sim/stall_report.hpp"
#include "ltl2cbf/support/number_text.hpp"
#include "ltl2cbf_rt/host/to_string.hpp"

namespace ltl2cbf::dds {
namespace {

constexpr std::size_t kStatsCap = 1'000'000;

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

void record(std::vector<float>& v, double x) {
  if (v.size() < kStatsCap) v.push_back(static_cast<float>(x));
}

}  // namespace

Controller::Controller(const mission::Mission& m, const plan::Plan& plan, Node& node, const ControllerOptions& o)
    : mission_(m),
      node_(node),
      options_(o),
      plan_(std::make_unique<sim::HostPlan>(m, plan, m.params.dt)),
      exec_(std::make_unique<sim::HostExecutor>(*plan_, o.executor)),
      plan_now_(&plan),
      plant_(m, o.executor.unicycle) {
  for (const auto& a : m.agents) unicycles_ = unicycles_ || a.dynamics == mission::Dynamics::Unicycle;
  stale_after_ = o.stale_after > 0 ? o.stale_after : 5 * m.params.dt;
  newest_.resize(m.agents.size());
  stale_.assign(m.agents.size(), false);
  max_commanded_.assign(m.agents.size(), 0.0);
  poses_.resize(3 * m.agents.size());
  dxu_.resize(2 * m.agents.size());
  h_.resize(m.propositions.size());
  if (!node.ok()) {
    error_ = node.error();
    return;
  }
  for (const auto& a : m.agents) {
    pose_readers_.push_back(node.pose_reader(expand_topic(o.pose_topic, a.name), o.pose_type, o.pose_qos));
    command_writers_.push_back(
        node.command_writer(expand_topic(o.command_topic, a.name), o.command_type, o.command_qos));
  }
  state_writer_ = node.string_writer(o.state_topic, default_qos());
  if (!o.events_topic.empty()) event_reader_ = node.string_reader(o.events_topic, default_qos());
  if (!o.plan_topic.empty()) plan_writer_ = node.string_writer(o.plan_topic, plan_qos());
  if (node.sim_time()) clock_reader_ = node.clock_reader();
  if (!node.ok()) error_ = node.error();
}

void Controller::record_letter() {
  automata::Letter letter;
  for (std::size_t i = 0; i < h_.size(); ++i)
    if (h_[i] >= 0) letter.set(i);
  if (trace_.empty() || !(trace_.back() == letter)) trace_.push_back(std::move(letter));
}

void Controller::take_events() {
  if (event_reader_ < 0) return;
  std::string lines;
  for (const auto& text : node_.take_strings(event_reader_)) lines += "0 " + text + "\n";
  if (lines.empty()) return;
  ::ltl2cbf::run::Replan record;
  record.t = t_;
  Diagnostics d;
  const SourceBuffer source(options_.events_topic, lines);
  const auto events = sim::parse_events(source, mission_, d);
  if (!events) {
    record.event = lines;
    record.note = format_diagnostics(d);
    replans_.push_back(std::move(record));
    return;
  }
  for (sim::WorldEvent e : *events) {
    e.t = t_;
    sim::apply_event(e, changes_);
    record.event += (record.event.empty() ? "" : "; ") + e.text.substr(2);
  }
  replan_from_here(record, true);
}

// A plan from here under changes_, for the reason in `record`: swapped in
// when made; otherwise the robots hold (`hold_on_failure`) or keep to the
// plan. Recorded in replans_ either way.
bool Controller::replan_from_here(::ltl2cbf::run::Replan& record, bool hold_on_failure) {
  const auto start = std::chrono::steady_clock::now();
  std::optional<plan::Replanned> made;
  if (options_.replanner)
    made = options_.replanner(plan::ReplanRequest{trace_, poses_, changes_}, record.note);
  else
    record.note = "this controller has no replanner";
  record.ok = made.has_value();
  record.from_lasso = plan::lasso_text(*mission_now_, *plan_now_);
  holding_ = record.ok ? false : holding_ || hold_on_failure;
  if (made) {
    replanned_ = std::make_unique<plan::Replanned>(std::move(*made));
    mission_now_ = &replanned_->mission;
    plan_now_ = &replanned_->result.plan;
    const std::size_t cycles = exec_->cycles_completed();
    plan_ = std::make_unique<sim::HostPlan>(replanned_->mission, replanned_->result.plan, mission_.params.dt);
    exec_ = std::make_unique<sim::HostExecutor>(*plan_, options_.executor);
    exec_->resume(0, cycles);
    record.note = plan::problems_text(replanned_->result.plan);
    record.lasso = plan::lasso_text(replanned_->mission, replanned_->result.plan);
    ++plan_index_;
    if (plan_writer_ >= 0) {
      const nlohmann::json published{
          {"plan_index", plan_index_},
          {"plan", nlohmann::json::parse(plan::write_plan_json(replanned_->mission, replanned_->result.plan))}};
      node_.write_string(plan_writer_, published.dump());
    }
  }
  // Until the new plan can take its first step: the executor built too.
  record.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  replans_.push_back(std::move(record));
  return replans_.back().ok;
}

// The active problem's goal set aside from where the team is, and a plan
// from here without it; without one the team keeps trying that goal.
void Controller::replan_for_stall() {
  const std::size_t j = exec_->problem();
  const plan::Letter& goal = plan_now_->problem(j).goal;
  changes_.set_aside.push_back(goal);
  set_aside_at_ = trace_.size();
  ::ltl2cbf::run::Replan record;
  record.t = t_;
  record.event = "stall in R" + std::to_string(j + 1) + " (";
  for (const plan::Literal& l : goal.literals())
    record.event += std::string(record.event.back() == '(' ? "" : ", ") + (l.positive ? "" : "!") +
                    mission_now_->propositions[l.proposition].name;
  record.event += " set aside)";
  replan_from_here(record, false);
}

void Controller::take_poses() {
  for (std::size_t a = 0; a < pose_readers_.size(); ++a)
    for (const PoseSample& p : node_.take_poses(pose_readers_[a])) {
      // The newest measurement wins, whatever order they came in; a pose
      // that is not finite is no pose.
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw) || !std::isfinite(p.stamp)) continue;
      if (!newest_[a] || p.stamp >= newest_[a]->stamp) newest_[a] = p;
    }
}

bool Controller::all_seen() const {
  for (const auto& p : newest_)
    if (!p) return false;
  return true;
}

double Controller::speed_bound(std::size_t a) const {
  const double v = exec_->speed_bound(static_cast<int>(a));
  return v > 0 ? v : max_commanded_[a];  // no bound declared: the fastest command sent
}

// Which problem the poses say the mission is in: the plan's first if every
// robot is at its start (a fresh start); else the first, in the plan's order
// from the cycle, whose predecessor's goal holds now (as a letter), whose own
// does not and whose safety literals hold (the robots stand where a switch
// happened); failing that, the problem with safety holding whose
// goal is nearest (the least total shortfall). Cycles completed before
// cannot be observed: they count from 0 again.
void Controller::resume_from_observation() {
  const double* x = plant_.points().data();
  const std::size_t n = plan_->num_problems();
  // A goal holds as a letter does (h ≥ 0 for "true"): robots that switched
  // and moved on may have left the visit level already.
  auto goal_holds = [&](std::size_t j) {
    const auto& p = plan_->problem(j);
    for (std::size_t i = 0; i < p.goal_count; ++i)
      if (exec_->literal(p.goal[i], x) < 0) return false;
    return true;
  };
  auto safety_holds = [&](std::size_t j) {
    const auto& p = plan_->problem(j);
    for (std::size_t i = 0; i < p.safe_count; ++i)
      if (exec_->literal(p.safe[i], x) < 0) return false;
    return true;
  };
  auto shortfall = [&](std::size_t j) {
    const auto& p = plan_->problem(j);
    double s = 0;
    for (std::size_t i = 0; i < p.goal_count; ++i)
      s += std::max(0.0, exec_->target(p.goal[i]) - exec_->literal(p.goal[i], x));
    return s;
  };
  bool at_start = true;
  for (std::size_t a = 0; a < mission_.agents.size(); ++a) {
    const auto& ag = mission_.agents[a];
    at_start =
        at_start && std::hypot(plant_.poses()[3 * a] - ag.start.x, plant_.poses()[3 * a + 1] - ag.start.y) <= 0.02;
  }
  std::optional<std::size_t> chosen;
  if (at_start) chosen = 0;
  const std::size_t first = plan_->first_cycle_problem();
  // The cycle's problems, then the prefix's.
  auto in_order = [&](std::size_t k) { return k < n - first ? first + k : k - (n - first); };
  for (std::size_t k = 0; k < n && !chosen; ++k) {
    // A cycle problem's predecessor wraps around; the plan's first problem has none.
    const std::size_t j = in_order(k);
    if (j == 0 && first > 0) continue;
    const std::size_t before = j == first ? n - 1 : j - 1;
    if (goal_holds(before) && safety_holds(j) && !goal_holds(j)) chosen = j;
  }
  if (!chosen) {
    double best = 1e300;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t j = in_order(k);  // a tie goes to the cycle: its problems repeat, the prefix's do not
      if (safety_holds(j) && shortfall(j) < best) {
        best = shortfall(j);
        chosen = j;
      }
    }
  }
  resumed_at_ = chosen ? *chosen : 0;
  exec_->resume(*resumed_at_, 0);
}

void Controller::wait_for_tick_poses(double t) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(options_.sim_wait);
  for (;;) {
    take_poses();
    bool complete = true;
    for (std::size_t a = 0; a < newest_.size() && complete; ++a)
      complete = !(!newest_[a] || (newest_[a]->sent < t - 1e-9 && t - newest_[a]->stamp <= stale_after_));
    if (complete) return;
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) return;
    node_.wait(std::min(left, 0.01));
  }
}

void Controller::publish(const std::vector<double>& dxu) {
  for (std::size_t a = 0; a < command_writers_.size(); ++a) {
    Command c;
    double u0 = dxu[2 * a], u1 = dxu[2 * a + 1];
    if (!std::isfinite(u0) || !std::isfinite(u1)) u0 = u1 = 0;  // never a non-finite command
    if (mission_.agents[a].dynamics == mission::Dynamics::Unicycle) {
      c.linear_x = u0;
      c.angular_z = u1;
    } else {
      c.linear_x = u0;
      c.linear_y = u1;
      max_commanded_[a] = std::max(max_commanded_[a], std::hypot(u0, u1));
    }
    node_.write_command(command_writers_[a], c, options_.frame);
  }
  node_.write_string(state_writer_, state_json());
}

void Controller::step() {
  const double cpu0 = thread_cpu_seconds();
  take_poses();
  t_ = node_.now();
  const std::size_t na = mission_.agents.size();
  std::vector<double>& dxu = dxu_;
  std::fill(dxu.begin(), dxu.end(), 0.0);
  if (!all_seen()) {
    ++stats_.waiting_steps;
    publish(dxu);
    return;
  }
  std::vector<double>& poses = poses_;
  for (std::size_t a = 0; a < na; ++a) {
    poses[3 * a] = newest_[a]->x;
    poses[3 * a + 1] = newest_[a]->y;
    poses[3 * a + 2] = newest_[a]->yaw;
  }
  plant_.set_poses(poses.data());
  for (std::size_t i = 0; i < h_.size(); ++i) h_[i] = plan_->value(i, plant_.points().data());
  record_letter();
  if (stats_.steps == 0 && options_.resume) resume_from_observation();
  if (!changes_.set_aside.empty() && trace_.size() != set_aside_at_) changes_.set_aside.clear();
  take_events();
  if (stall_replan_due_ && !holding_) replan_for_stall();
  stall_replan_due_ = false;
  if (holding_) {
    // No plan under the changes in force: every robot stands still until
    // the next event.
    ++stats_.steps;
    publish(dxu);
    record(stats_.step_cpu, thread_cpu_seconds() - cpu0);
    return;
  }
  bool any_stale = false;
  for (std::size_t a = 0; a < na; ++a) {
    const double age = std::max(0.0, t_ - newest_[a]->stamp);
    stale_[a] = age > stale_after_;
    any_stale = any_stale || stale_[a];
    // How far the robot can have moved since the pose was measured: at its
    // speed while it was commanded, until it stops after the commands end.
    const double moving = std::min(age, stale_after_ + options_.stop_within);
    const int i = static_cast<int>(a);
    exec_->set_pose_margin(i, speed_bound(a) * moving + options_.pose_error);
    const bool lost = std::find(changes_.lost.begin(), changes_.lost.end(), a) != changes_.lost.end();
    exec_->set_held(i, stale_[a] || lost);
  }
  stats_.stale_steps += any_stale;
  status_ =
      unicycles_ ? exec_->step_unicycle(poses.data(), dxu.data()) : exec_->step(plant_.points().data(), dxu.data());
  for (std::size_t a = 0; a < na; ++a)
    if (stale_[a] || std::find(changes_.lost.begin(), changes_.lost.end(), a) != changes_.lost.end())
      dxu[2 * a] = dxu[2 * a + 1] = 0;
  // A stall is replanned once, at the next step after it is first reported.
  stall_replan_due_ =
      options_.replan_on_stall && options_.replanner && status_ == rt::StepStatus::kStalled && stall_report_.empty();
  // The report is text built from the geometry: once a second while stalled, not every step.
  if (status_ != rt::StepStatus::kStalled) {
    stall_report_.clear();
  } else if (stall_report_.empty() || t_ - stall_report_time_ >= 1.0) {
    stall_report_ = sim::stall_report(*mission_now_, *plan_, *exec_, plant_, options_.source);
    stall_report_time_ = t_;
  }
  ++stats_.steps;
  if (samples_.size() < kStatsCap) {
    ::ltl2cbf::run::Sample s;
    s.t = t_;
    s.pose = plant_.pose_sample();
    s.problem = exec_->problem();
    s.plan = plan_index_;
    s.h = h_;
    s.status = status_;
    samples_.push_back(std::move(s));
  }
  publish(dxu);
  record(stats_.step_cpu, thread_cpu_seconds() - cpu0);
}

double percentile(std::vector<float> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))];
}

std::string Controller::summary() const {
  const auto& s = stats_;
  std::ostringstream out;
  out << "steps: " << s.steps << " (" << s.waiting_steps << " periods waiting for the first poses), " << s.stale_steps
      << " with a stale robot, " << s.missed_deadlines << " missed deadlines\n"
      << "problem R" << problem() + 1 << ", " << cycles() << " cycles completed";
  if (resumed_at_) out << " (resumed at R" << *resumed_at_ + 1 << ")";
  out << "\nCPU per step: p50 " << short_text(percentile(s.step_cpu, 0.5) * 1e6, 4) << " us, p99 "
      << short_text(percentile(s.step_cpu, 0.99) * 1e6, 4) << " us, max "
      << short_text(percentile(s.step_cpu, 1.0) * 1e6, 4) << " us";
  if (!s.jitter.empty()) out << "; jitter p99 " << short_text(percentile(s.jitter, 0.99) * 1e6, 4) << " us";
  for (const auto& rp : replans_)
    out << "\n"
        << (rp.ok ? "replanned" : "no plan") << " at " << short_text(rp.t, 6) << " s (" << rp.event << ") in "
        << short_text(rp.milliseconds, 3) << " ms: " << rp.note;
  return out.str() + "\n";
}

std::string Controller::state_json() const {
  nlohmann::json j;
  j["t"] = t_;
  j["problem"] = exec_->problem() + 1;
  j["problems"] = plan_->num_problems();
  j["status"] = stats_.steps == 0 ? "waiting" : holding_ ? "no_plan" : rt::to_string(status_);
  j["cycles"] = exec_->cycles_completed();
  j["steps"] = stats_.steps;
  j["missed_deadlines"] = stats_.missed_deadlines;
  auto& props = j["propositions"] = nlohmann::json::object();
  const bool seen = all_seen();
  for (std::size_t i = 0; i < mission_.propositions.size(); ++i)
    props[mission_.propositions[i].name] = seen && h_[i] >= 0;
  auto& stale = j["stale"] = nlohmann::json::array();
  auto& unseen = j["unseen"] = nlohmann::json::array();
  for (std::size_t a = 0; a < newest_.size(); ++a) {
    if (!newest_[a])
      unseen.push_back(mission_.agents[a].name);
    else if (stale_[a])
      stale.push_back(mission_.agents[a].name);
  }
  if (resumed_at_) j["resumed_at"] = *resumed_at_ + 1;
  j["stall"] = stall_report_;
  j["plan"] = replanned_ ? "replanned" : "compiled";
  j["plan_index"] = plan_index_;
  if (!replans_.empty()) {
    const auto& rp = replans_.back();
    j["last_replan"] = {{"t", rp.t}, {"event", rp.event}, {"ok", rp.ok}, {"note", rp.note}, {"ms", rp.milliseconds}};
  }
  return j.dump();
}

void Controller::run(const std::atomic<bool>& stop, double duration) {
  const double dt = mission_.params.dt;
  if (node_.sim_time()) {
    std::optional<double> last;
    double start = -1;
    while (!stop) {
      node_.wait(0.05);
      take_poses();  // (what woke the wait may be a pose: taken, it stops triggering)
      const auto now = node_.take_clock(clock_reader_);
      if (!now || (last && *now < *last + dt - 1e-9)) continue;
      if (start < 0) start = *now;
      if (duration > 0 && *now - start >= duration) return;
      wait_for_tick_poses(*now);
      step();
      // A tick without every robot's first pose is stepped again when it
      // comes once more (the clock repeats its first tick until the
      // controller has stepped on it): a slow discovery shifts no step.
      if (stats_.steps > 0) last = *now;
    }
    return;
  }
  if (options_.step_on_poses) {
    const double start = node_.now();
    std::vector<double> stepped(newest_.size(), -1e300);  // each robot's stamp at the last step
    while (!stop && !(duration > 0 && node_.now() - start >= duration)) {
      node_.wait(0.05);
      take_poses();
      bool fresh = true;
      for (std::size_t a = 0; a < newest_.size() && fresh; ++a) fresh = newest_[a] && newest_[a]->stamp > stepped[a];
      if (!fresh) continue;
      for (std::size_t a = 0; a < newest_.size(); ++a) stepped[a] = newest_[a]->stamp;
      step();
    }
    return;
  }
  using clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(dt));
  const auto start = clock::now();
  auto next = start;
  while (!stop) {
    if (duration > 0 && std::chrono::duration<double>(clock::now() - start).count() >= duration) return;
    std::this_thread::sleep_until(next);
    record(stats_.jitter, std::chrono::duration<double>(clock::now() - next).count());
    step();
    next += period;
    // A step that ends after its period is a missed deadline; the schedule
    // skips the periods it overran instead of bursting to catch up.
    if (clock::now() > next) {
      ++stats_.missed_deadlines;
      while (next < clock::now()) next += period;
    }
  }
}

}  // namespace ltl2cbf::dds
