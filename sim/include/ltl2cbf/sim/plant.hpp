// The simulated robots: poses, the points the controller steers (the
// Robotarium's near-identity projection for unicycles), their bodies, and
// exact integration of held inputs.
#pragma once

#include <cstddef>
#include <vector>

#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf_rt/plan_types.hpp"

namespace ltl2cbf::sim {

class Plant {
 public:
  /// The agents at their start poses. `mission` outlives the plant.
  explicit Plant(const mission::Mission& mission, rt::UnicycleLimits limits = {});

  /// Holds `dxu` for dt — per agent (u_x, u_y) for single integrators, (v, ω)
  /// for unicycles — integrating exactly (unicycles move on circular arcs).
  /// Nothing is scaled: commands beyond the actuator limits are applied as
  /// given and counted by within_limits(). `drift`, if given, is a
  /// world-frame velocity (v_x, v_y) per agent added to each robot's motion
  /// (a disturbance, sim/faults.hpp).
  void advance(const double* dxu, double dt, const double* drift = nullptr);
  /// Whether every unicycle command of `dxu` keeps both wheels within the
  /// limits, as the Robotarium checks it: |(v ± ω·L/2)/r| ≤ max_wheel.
  bool within_limits(const double* dxu) const;
  /// Places the agents at `poses` (x, y, θ per agent; θ ignored for single
  /// integrators): for checking poses measured elsewhere (sim/run_monitor.hpp).
  void set_poses(const double* poses);

  /// The controlled points, stacked [x0, y0, x1, y1, ...].
  const std::vector<double>& points() const { return points_; }
  /// x, y, θ per agent (θ = 0 for single integrators).
  const std::vector<double>& poses() const { return pose_; }
  /// x, y per agent, and θ for unicycles.
  std::vector<double> pose_sample() const;
  /// The centre of agent i's body disc (radius mission.agents[i].radius).
  mission::Vec2 body_centre(std::size_t agent) const;

 private:
  void project();
  const mission::Mission& mission_;
  rt::UnicycleLimits limits_;
  std::vector<double> pose_;    ///< x, y, θ per agent
  std::vector<double> points_;  ///< controlled points
};

}  // namespace ltl2cbf::sim
