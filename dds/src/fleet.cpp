#include "ltl2cbf/dds/fleet.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <thread>

namespace ltl2cbf::dds {

Fleet::Fleet(const mission::Mission& m, Node& node, const FleetOptions& o)
    : mission_(m), node_(node), options_(o), plant_(m), rng_(o.seed * 0x9E3779B97F4A7C15ull + 1) {
  if (options_.period <= 0) options_.period = m.params.dt;
  if (!node.ok()) {
    error_ = node.error();
    return;
  }
  auto index_of = [&](const std::string& name) -> std::optional<std::size_t> {
    for (std::size_t a = 0; a < m.agents.size(); ++a)
      if (m.agents[a].name == name) return a;
    return std::nullopt;
  };
  std::vector<std::size_t> chosen;
  for (const auto& name : o.agents) {
    const auto a = index_of(name);
    if (!a) {
      error_ = "the mission has no agent '" + name + "'";
      return;
    }
    chosen.push_back(*a);
  }
  for (const auto& out : o.outages)
    if (!index_of(out.agent)) {
      error_ = "the mission has no agent '" + out.agent + "'";
      return;
    }
  if (o.agents.empty() && o.robots)
    for (std::size_t a = 0; a < m.agents.size(); ++a) chosen.push_back(a);
  for (std::size_t a : chosen) {
    const std::string& name = m.agents[a].name;
    Robot r{a,
            node.command_reader(expand_topic(o.command_topic, name), o.command_type, default_qos()),
            node.pose_writer(expand_topic(o.pose_topic, name), o.pose_type, sensor_data_qos()),
            o.truth_topic.empty()
                ? -1
                : node.pose_writer(expand_topic(o.truth_topic, name), PoseType::kPoseStamped, default_qos()),
            {},
            false,
            {},
            {},
            {},
            false,
            false};
    robots_.push_back(std::move(r));
  }
  if (node.sim_time()) {
    clock_reader_ = node.clock_reader();
    if (o.publish_clock) {
      clock_writer_ = node.clock_writer();
      state_reader_ = node.string_reader(o.state_topic, default_qos());
    }
  }
  if (!o.events.empty()) event_writer_ = node.string_writer(o.events_topic, default_qos());
  if (!node.ok()) error_ = node.error();
}

double Fleet::uniform(double half_width) {
  // splitmix64: reproducible from the seed, the same on every platform.
  rng_ += 0x9E3779B97F4A7C15ull;
  std::uint64_t z = rng_;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  const double u = static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
  return half_width * (2 * u - 1);
}

bool Fleet::down(const Robot& r, double t) const {
  for (const auto& o : options_.outages)
    if (o.agent == mission_.agents[r.agent].name && t >= o.from && t < o.to) return true;
  return false;
}

void Fleet::take_commands() {
  for (auto& r : robots_)
    for (const Command& c : node_.take_commands(r.command_reader)) {
      if (!std::isfinite(c.linear_x) || !std::isfinite(c.linear_y) || !std::isfinite(c.angular_z)) continue;
      r.command = c;
      r.has_command = true;
    }
}

void Fleet::advance(double from, double to) {
  std::vector<double> dxu(2 * mission_.agents.size(), 0.0);
  for (const auto& r : robots_) {
    if (down(r, from) || !r.has_command || from - r.command.sent > options_.command_timeout) continue;
    const bool unicycle = mission_.agents[r.agent].dynamics == mission::Dynamics::Unicycle;
    dxu[2 * r.agent] = r.command.linear_x;
    dxu[2 * r.agent + 1] = unicycle ? r.command.angular_z : r.command.linear_y;
  }
  plant_.advance(dxu.data(), to - from);
}

void Fleet::publish(double t) {
  for (; next_event_ < options_.events.size() && options_.events[next_event_].t <= t + 1e-9; ++next_event_) {
    const std::string& text = options_.events[next_event_].text;  // "TIME EVENT NAME": the time stays here
    node_.write_string(event_writer_, text.substr(text.find(' ') + 1));
  }
  const auto& pose = plant_.poses();
  for (auto& r : robots_) {
    if (down(r, t)) {
      r.in_flight.clear();
      continue;
    }
    const PoseSample exact{t, t, pose[3 * r.agent], pose[3 * r.agent + 1], pose[3 * r.agent + 2]};
    if (r.truth_writer >= 0) node_.write_pose(r.truth_writer, exact, options_.frame);
    r.last_truth = exact;
    r.has_truth = true;
    PoseSample measured = exact;
    measured.x += uniform(options_.noise);
    measured.y += uniform(options_.noise);
    measured.yaw += uniform(options_.yaw_noise);
    r.in_flight.push_back(measured);
    // The newest measurement old enough to be delivered now; older ones are
    // superseded (a late robot does not flood the network).
    std::size_t ready = r.in_flight.size();
    for (std::size_t k = 0; k < r.in_flight.size(); ++k)
      if (t - r.in_flight[k].stamp >= options_.delay - 1e-9) ready = k;
    if (ready == r.in_flight.size()) continue;
    const PoseSample out = r.in_flight[ready];
    r.in_flight.erase(r.in_flight.begin(), r.in_flight.begin() + static_cast<std::ptrdiff_t>(ready) + 1);
    if (options_.drop > 0 && uniform(0.5) + 0.5 < options_.drop) {
      ++dropped_;
      continue;
    }
    node_.write_pose(r.pose_writer, out, options_.frame);
    r.last_sent = out;
    r.has_sent = true;
    ++published_;
  }
}

void Fleet::republish() {
  for (auto& r : robots_) {
    if (r.truth_writer >= 0 && r.has_truth) node_.write_pose(r.truth_writer, r.last_truth, options_.frame);
    if (r.has_sent) node_.write_pose(r.pose_writer, r.last_sent, options_.frame);
  }
}

void Fleet::run(const std::atomic<bool>& stop, double duration) {
  const double period = options_.period;
  if (!node_.sim_time()) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    const double t0 = node_.now();
    double last = t0;
    auto next = start;
    while (!stop) {
      std::this_thread::sleep_until(next);
      const double now = node_.now();
      if (duration > 0 && now - t0 >= duration) return;
      take_commands();
      advance(last, now);
      last = now;
      publish(now);
      next += std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(period));
    }
    return;
  }
  // Simulated time: on each tick, apply the last tick's command over the
  // period, then publish; the clock's owner ticks once the controller has
  // stepped (its state names the tick's time) or clock_wait has passed.
  double t = 0;
  bool started = false;
  std::size_t tick = 0;
  auto last_publish = std::chrono::steady_clock::now();
  while (!stop) {
    double now;
    if (clock_writer_ >= 0) {
      now = static_cast<double>(tick++) * period;
      node_.write_clock(clock_writer_, now);
    } else {
      node_.wait(0.05);
      take_commands();  // (what woke the wait may be a command: taken, it stops triggering)
      const auto c = node_.take_clock(clock_reader_);
      if (!c || (started && *c <= t + 1e-12)) {
        // Time stands still (a controller not yet up, a lost tick): say the
        // last poses again, so that no one waits for a sample lost before
        // discovery matched the readers.
        if (started && std::chrono::steady_clock::now() - last_publish > std::chrono::milliseconds(100)) {
          republish();
          last_publish = std::chrono::steady_clock::now();
        }
        continue;
      }
      now = *c;
    }
    if (duration > 0 && now >= duration) return;
    if (started) {
      // The command of the last tick (its source timestamp is that tick's time).
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(options_.sim_wait);
      for (;;) {
        take_commands();
        bool all = true;
        for (const auto& r : robots_) all = all && (down(r, t) || (r.has_command && r.command.sent >= t - 1e-9));
        if (all || std::chrono::steady_clock::now() >= deadline) break;
        node_.wait(0.005);
      }
      advance(t, now);
    }
    started = true;
    t = now;
    publish(now);
    last_publish = std::chrono::steady_clock::now();
    if (clock_writer_ >= 0) {
      // Wait for the controller's step on this tick (on the first, for a
      // controller that has every robot's pose: the start is in step).
      const double wait = tick == 1 ? options_.startup_wait : options_.clock_wait;
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait);
      bool stepped = false;
      while (!stepped && !stop && std::chrono::steady_clock::now() < deadline) {
        node_.wait(0.01);
        for (const auto& text : node_.take_strings(state_reader_)) {
          const auto j = nlohmann::json::parse(text, nullptr, false);
          if (j.is_object() && j.contains("t") && j["t"].is_number() && j["t"].get<double>() >= now - 1e-9 &&
              j.value("status", "") != "waiting")
            stepped = true;
        }
        take_commands();
        if (!stepped && std::chrono::steady_clock::now() - last_publish > std::chrono::milliseconds(100)) {
          republish();
          last_publish = std::chrono::steady_clock::now();
          if (tick == 1) node_.write_clock(clock_writer_, now);  // a late controller's first tick
        }
      }
    }
  }
}

}  // namespace ltl2cbf::dds
