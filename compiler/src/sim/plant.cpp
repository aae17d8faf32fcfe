#include "ltl2cbf/sim/plant.hpp"

#include <cmath>

#include "ltl2cbf/barrier/state_layout.hpp"

namespace ltl2cbf::sim {
namespace {

using mission::Dynamics;

// Unicycle (x, y, θ) under constant (v, ω) for dt, by RK4.
void unicycle_step(double* pose, double v, double w, double dt) {
  auto f = [&](double th, double* d) {
    d[0] = v * std::cos(th);
    d[1] = v * std::sin(th);
    d[2] = w;
  };
  double k1[3], k2[3], k3[3], k4[3];
  f(pose[2], k1);
  f(pose[2] + 0.5 * dt * k1[2], k2);
  f(pose[2] + 0.5 * dt * k2[2], k3);
  f(pose[2] + dt * k3[2], k4);
  for (int i = 0; i < 3; ++i) pose[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

}  // namespace

Plant::Plant(const mission::Mission& m, UnicycleLimits limits)
    : mission_(m), limits_(limits), pose_(3 * m.agents.size()), points_(barrier::state_dim(m.agents.size())) {
  for (std::size_t i = 0; i < m.agents.size(); ++i) {
    pose_[3 * i] = m.agents[i].start.x;
    pose_[3 * i + 1] = m.agents[i].start.y;
    pose_[3 * i + 2] = m.agents[i].heading;
  }
  project();
}

void Plant::project() {
  for (std::size_t i = 0; i < mission_.agents.size(); ++i) {
    const auto& a = mission_.agents[i];
    const double l = a.dynamics == Dynamics::Unicycle ? a.projection_distance : 0;
    points_[barrier::coordinate_index(i, 0)] = pose_[3 * i] + l * std::cos(pose_[3 * i + 2]);
    points_[barrier::coordinate_index(i, 1)] = pose_[3 * i + 1] + l * std::sin(pose_[3 * i + 2]);
  }
}

void Plant::step(const double* u, double dt) {
  for (std::size_t i = 0; i < mission_.agents.size(); ++i) {
    const double ux = u[barrier::coordinate_index(i, 0)], uy = u[barrier::coordinate_index(i, 1)];
    double* pose = &pose_[3 * i];
    if (mission_.agents[i].dynamics == Dynamics::SingleIntegrator) {
      pose[0] += dt * ux;
      pose[1] += dt * uy;
      continue;
    }
    // Near-identity projection: the point p = x + l[cos θ, sin θ] moves with u.
    const double th = pose[2], l = mission_.agents[i].projection_distance;
    double v = std::cos(th) * ux + std::sin(th) * uy;
    double w = (-std::sin(th) * ux + std::cos(th) * uy) / l;
    // Robotarium limits: linear speed, then each wheel's speed.
    double scale = 1;
    if (std::abs(v) > limits_.max_linear) scale = limits_.max_linear / std::abs(v);
    const double wheel = (std::abs(v) + std::abs(w) * limits_.base_length / 2) / limits_.wheel_radius * scale;
    if (wheel > limits_.max_wheel) scale *= limits_.max_wheel / wheel;
    unicycle_step(pose, v * scale, w * scale, dt);
  }
  project();
}

std::vector<double> Plant::pose_sample() const {
  std::vector<double> out;
  for (std::size_t i = 0; i < mission_.agents.size(); ++i) {
    out.push_back(pose_[3 * i]);
    out.push_back(pose_[3 * i + 1]);
    if (mission_.agents[i].dynamics == Dynamics::Unicycle) out.push_back(pose_[3 * i + 2]);
  }
  return out;
}

}  // namespace ltl2cbf::sim
