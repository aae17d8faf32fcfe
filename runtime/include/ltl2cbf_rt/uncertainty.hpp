// What the declared uncertainty (plan_types.hpp, Uncertainty) costs one
// agent: the room its rows keep and the rate they reserve. The executor's
// robust rows and the compiler's tightened sets and rates both come from here.
//
// Derivation (docs/uncertainty.md, after Cosner et al., IROS 2021, "Measurement-
// robust control barrier functions", and Kolathaya & Ames 2019, "Input-to-
// state safety with control barrier functions", IEEE L-CSS): the controlled point the
// executor is given, p̂, is within `margin` of the true point when the input
// acts, and the true point's velocity is within `rate` of the input u.
//   margin = position_error + projection·heading_error + (speed + rate)·delay
//     the position error; the heading error moves the near-identity point by
//     at most l·|Δθ| (a chord is shorter than its arc); during the delay the
//     point travels at most (speed + rate)·delay.
//   rate = disturbance + heading_error·speed
//     the disturbance adds at most its bound; a unicycle steered with a
//     heading off by Δθ moves its point at R(−Δθ)·u, at most 2|sin(Δθ/2)|·|u|
//     ≤ |Δθ|·speed from u.
// A literal ℓ kept at ℓ(p̂) − Σₐ‖∇ₐℓ‖·marginₐ − c(margin + reach) ≥ 0 with
// ∇ℓ·u ≥ −κ(that) + Σₐ‖∇ₐℓ‖·rateₐ (c: the curvature bound over a ball) keeps
// the true ℓ ≥ 0 a period later, whatever the error and disturbance within
// the bounds.
#pragma once

#include "ltl2cbf_rt/plan_types.hpp"

namespace ltl2cbf::rt {

template <class S>
struct UncertaintyCost {
  S margin = 0;  ///< m: how far the measured controlled point may be from the true one
  S rate = 0;    ///< m/s: how far the point's velocity may be from its input
};

/// Precondition: speed ≥ 0 (the agent's speed bound, m/s; 0 when none is
/// known), projection ≥ 0 (0 for single integrators).
template <class S>
UncertaintyCost<S> uncertainty_cost(const Uncertainty& u, S speed, S projection) {
  UncertaintyCost<S> c;
  c.rate = S(u.disturbance) + (projection > 0 ? S(u.heading_error) * speed : S(0));
  c.margin = S(u.position_error) + projection * S(u.heading_error) + (speed + c.rate) * S(u.delay);
  return c;
}

/// A unicycle's controlled point's speed bound (m/s): `declared` (0: none)
/// but at most the wheel diamond's largest |u| (max_linear, base_length;
/// projection l). In S throughout: a float build converts nothing per call.
template <class S>
S unicycle_speed_bound(S declared, S projection, S max_linear, S base_length) {
  const S k = S(0.5) * base_length / projection;
  const S widest = max_linear > max_linear / k ? max_linear : max_linear / k;
  return declared > 0 && declared < widest ? declared : widest;
}

/// An agent's controlled point's speed bound (m/s), as the executor keeps it:
/// its declared speed (≤ 0: none), for unicycles unicycle_speed_bound; 0
/// when none is known.
template <class S>
S agent_speed_bound(Dynamics dynamics, S declared, S projection, S max_linear, S base_length) {
  const S v = declared > 0 ? declared : S(0);
  return dynamics == Dynamics::kUnicycle ? unicycle_speed_bound(v, projection, max_linear, base_length) : v;
}

}  // namespace ltl2cbf::rt
