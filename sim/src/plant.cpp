#include "ltl2cbf/sim/plant.hpp"

#include <cmath>

#include "ltl2cbf/barrier/state_layout.hpp"

namespace ltl2cbf::sim {

using mission::Dynamics;

Plant::Plant(const mission::Mission& m, rt::UnicycleLimits limits)
    : mission_(m), limits_(limits), pose_(3 * m.agents.size()), points_(barrier::state_dim(m.agents.size())) {
  for (std::size_t i = 0; i < m.agents.size(); ++i) {
    pose_[3 * i] = m.agents[i].start.x;
    pose_[3 * i + 1] = m.agents[i].start.y;
    pose_[3 * i + 2] = m.agents[i].dynamics == Dynamics::Unicycle ? m.agents[i].heading : 0.0;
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

void Plant::advance(const double* dxu, double dt, const double* drift) {
  for (std::size_t i = 0; i < mission_.agents.size(); ++i) {
    double* pose = &pose_[3 * i];
    if (drift) {
      pose[0] += dt * drift[2 * i];
      pose[1] += dt * drift[2 * i + 1];
    }
    const double a = dxu[2 * i], b = dxu[2 * i + 1];
    if (mission_.agents[i].dynamics == Dynamics::SingleIntegrator) {
      pose[0] += dt * a;
      pose[1] += dt * b;
      continue;
    }
    const double v = a, w = b, th = pose[2];
    if (std::abs(w * dt) < 1e-9) {
      pose[0] += v * dt * std::cos(th + 0.5 * w * dt);
      pose[1] += v * dt * std::sin(th + 0.5 * w * dt);
    } else {
      pose[0] += v / w * (std::sin(th + w * dt) - std::sin(th));
      pose[1] -= v / w * (std::cos(th + w * dt) - std::cos(th));
    }
    pose[2] = std::remainder(th + w * dt, 2 * 3.14159265358979323846);
  }
  project();
}

void Plant::set_poses(const double* poses) {
  for (std::size_t i = 0; i < mission_.agents.size(); ++i) {
    pose_[3 * i] = poses[3 * i];
    pose_[3 * i + 1] = poses[3 * i + 1];
    pose_[3 * i + 2] = mission_.agents[i].dynamics == Dynamics::Unicycle ? poses[3 * i + 2] : 0.0;
  }
  project();
}

bool Plant::within_limits(const double* dxu) const {
  for (std::size_t i = 0; i < mission_.agents.size(); ++i) {
    if (mission_.agents[i].dynamics != Dynamics::Unicycle) continue;
    const double v = dxu[2 * i], w = dxu[2 * i + 1], half = 0.5 * limits_.base_length * w;
    if (std::abs((v - half) / limits_.wheel_radius) > limits_.max_wheel() ||
        std::abs((v + half) / limits_.wheel_radius) > limits_.max_wheel())
      return false;
  }
  return true;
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

mission::Vec2 Plant::body_centre(std::size_t i) const {
  const double d = mission_.agents[i].dynamics == Dynamics::Unicycle ? mission_.agents[i].body_offset : 0.0;
  return {pose_[3 * i] + d * std::cos(pose_[3 * i + 2]), pose_[3 * i + 1] + d * std::sin(pose_[3 * i + 2])};
}

}  // namespace ltl2cbf::sim
