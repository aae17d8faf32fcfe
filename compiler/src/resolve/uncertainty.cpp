#include "ltl2cbf/resolve/uncertainty.hpp"

#include <algorithm>
#include <cmath>

#include "ltl2cbf_rt/uncertainty.hpp"

namespace ltl2cbf::mission {

double executor_speed_bound(const Agent& a) {
  const rt::UnicycleLimits lim;
  return rt::agent_speed_bound(
      a.dynamics == Dynamics::Unicycle ? rt::Dynamics::kUnicycle : rt::Dynamics::kSingleIntegrator,
      a.max_speed ? *a.max_speed : -1.0, a.projection_distance, lim.max_linear, lim.base_length);
}

double isotropic_speed(const Agent& a) {
  constexpr double kCos8 = 0.92387953251128674;  // the executor's octagon
  double v = a.max_speed ? *a.max_speed * kCos8 : 0.0;
  if (a.dynamics == Dynamics::Unicycle) {
    // The disc inside the wheel diamond |v| + |ω|·L/2 ≤ r·ω_max (executor.hpp).
    const rt::UnicycleLimits lim;
    const double k = 0.5 * lim.base_length / a.projection_distance;
    const double disc = lim.max_linear / std::sqrt(1 + k * k);
    v = v > 0 ? std::min(v, disc) : disc;
  }
  return v;
}

void cost_uncertainty(Mission& m) {
  const auto& u = m.params.uncertainty;
  const rt::Uncertainty declared{u.position_error, u.heading_error, u.delay, u.disturbance};
  for (Agent& a : m.agents) {
    const double l = a.dynamics == Dynamics::Unicycle ? a.projection_distance : 0.0;
    const auto cost = rt::uncertainty_cost<double>(declared, executor_speed_bound(a), l);
    a.uncertainty_margin = declared.any() ? cost.margin : 0.0;
    a.uncertainty_rate = declared.any() ? cost.rate : 0.0;
  }
}

}  // namespace ltl2cbf::mission
