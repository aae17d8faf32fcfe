// The simulated robots: poses, the points the controller steers (the
// Robotarium's near-identity projection for unicycles), and integration of
// the controller's input over one period.
#pragma once

#include <cstddef>
#include <vector>

#include "ltl2cbf/mission/mission.hpp"

namespace ltl2cbf::sim {

/// Robotarium GRITSbot limits: linear speed, wheel speed, geometry.
struct UnicycleLimits {
  double max_linear = 0.2, max_wheel = 12.5, wheel_radius = 0.016, base_length = 0.105;
};

class Plant {
 public:
  /// The agents at their start poses. `mission` outlives the plant.
  Plant(const mission::Mission& mission, UnicycleLimits limits = {});

  /// Applies the input u (one velocity of the controlled point per agent,
  /// stacked like the state) for dt: single integrators move exactly;
  /// unicycles get v and ω from the projection, scaled to their linear and
  /// wheel limits, and are integrated by RK4.
  void step(const double* u, double dt);
  /// The controlled points, stacked [x0, y0, x1, y1, ...].
  const std::vector<double>& points() const { return points_; }
  /// x, y per agent, and θ for unicycles.
  std::vector<double> pose_sample() const;

 private:
  void project();
  const mission::Mission& mission_;
  UnicycleLimits limits_;
  std::vector<double> pose_;    ///< x, y, θ per agent
  std::vector<double> points_;  ///< controlled points
};

}  // namespace ltl2cbf::sim
