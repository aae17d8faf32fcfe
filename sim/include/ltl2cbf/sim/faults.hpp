// Faults and noise injected into a simulated run, seeded and reproducible:
// what a real team meets that the ideal model does not. The controller is
// given poses measured with noise and a delay, some control steps are lost
// (the robots keep their last input), and a velocity disturbance pushes the
// robots; the monitor checks the true poses.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/resolve/resolve.hpp"

namespace ltl2cbf::sim {

struct FaultModel {
  enum class Noise { Uniform, Gaussian };
  std::uint64_t seed = 1;
  /// Bounded noise is uniform within ±position_noise per coordinate (and
  /// ±heading_noise); Gaussian has these as standard deviations.
  Noise noise = Noise::Uniform;
  double position_noise = 0;  ///< m, on each measured x and y
  double heading_noise = 0;   ///< rad, on each measured θ (unicycles)
  /// s from measurement to actuation: the controller steps on the poses of
  /// this long ago, to the plant's substep (whole control periods and fractions).
  double delay = 0;
  /// m/s: an additive world-frame velocity on every robot, uniform in the
  /// disc of this radius, drawn anew each control period (wheel slip, wind).
  double disturbance = 0;
  double drop_rate = 0;  ///< the chance that a control step is lost (the last input is held)
  /// m: every agent starts displaced uniformly within ±start_noise on each
  /// axis from its declared start (drawn first, from the same seed).
  double start_noise = 0;

  bool any() const {
    return position_noise > 0 || heading_noise > 0 || delay > 0 || disturbance > 0 || drop_rate > 0 || start_noise > 0;
  }
};

/// "position_noise must be in [0, 1] m, not -1", for the first value of
/// `model` outside its range, or nothing.
std::optional<std::string> check_faults(const FaultModel& model);

/// "uniform ±1 cm position, ±0.0175 rad heading, 0.033 s delay, ...": the
/// model as the report states it.
std::string faults_text(const FaultModel& model);

/// The bounds `model` injects, as a mission declares them (param
/// position_error, heading_error, delay, disturbance; docs/uncertainty.md):
/// what `simulate --robust` compiles with, so that the robust rows cover
/// what is injected. Uniform noise of ±M on each axis is within √2·M of the
/// true position. A Gaussian has no bound: 3σ is declared (√2·3σ, 3σ heading).
/// Lost steps are not declared (a lost step acts on the pose one period old).
mission::ParameterOverrides declared_bounds(const FaultModel& model);

/// "rows robust to 0.0141 m position error, 0.0175 rad heading error, 0.033 s
/// delay, 0.02 m/s disturbance (declared)", or "rows for exact poses (no
/// uncertainty declared)": what the plan's rows assume, as reports state it.
std::string declared_text(const mission::Mission& mission);

/// A run's faults as they unfold. One generator, drawn in a fixed order, so
/// that a run is the same for the same seed.
class FaultInjector {
 public:
  /// `mission` outlives the injector. The true poses are recorded every
  /// `period / substeps` seconds.
  FaultInjector(const mission::Mission& mission, const FaultModel& model, double period, int substeps);

  /// The true poses (x, y, θ per agent) now: the sensor's history.
  void record(const std::vector<double>& poses);
  /// The poses the controller measures now: those recorded `delay` ago (the
  /// oldest recorded, at the start), with noise. Precondition: record was called.
  const std::vector<double>& measure();
  /// Whether this control step is lost.
  bool drop_step();
  /// This period's disturbance, (v_x, v_y) per agent; zero without one.
  const std::vector<double>& draw_disturbance();
  /// The start poses (x, y, θ per agent) displaced by start_noise; as given without it.
  void perturb_start(std::vector<double>& poses);

 private:
  double noise(double scale);
  const mission::Mission& mission_;
  FaultModel model_;
  std::size_t lag_ = 0;  ///< substeps
  std::mt19937_64 random_;
  std::deque<std::vector<double>> history_;
  std::vector<double> measured_, disturbance_;
};

}  // namespace ltl2cbf::sim
