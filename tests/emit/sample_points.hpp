// The stacked states at which a generated plan's barrier functions are
// compared with the host plan's (tests/emit/generated_builds.sh): the same
// deterministic points on both sides, spread over the workspace, and every
// proposition's value, gradient and sampled-data margins printed at each.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <vector>

namespace ltl2cbf::testing {

inline constexpr int kSamplePoints = 48;

/// Coordinate c of sample k in [lo, hi] (a low-discrepancy sequence).
inline double sample_coordinate(int k, std::size_t c, double lo, double hi) {
  const double f = std::fmod(0.6180339887498949 * (k + 1) + 0.4142135623730951 * static_cast<double>(c + 1), 1.0);
  return lo + (hi - lo) * f;
}

/// Prints "k i h g... margin_inside margin_outside" for every sample k and
/// proposition i of `plan` (generated or host: the runtime's plan interface).
template <class Plan>
void print_barrier_samples(const Plan& plan, std::size_t propositions, std::size_t dim, double xmin, double xmax,
                           double ymin, double ymax, std::FILE* out) {
  std::vector<double> x(dim), g(dim);
  for (int k = 0; k < kSamplePoints; ++k) {
    for (std::size_t c = 0; c < dim; ++c)
      x[c] = c % 2 == 0 ? sample_coordinate(k, c, xmin, xmax) : sample_coordinate(k, c, ymin, ymax);
    for (std::size_t i = 0; i < propositions; ++i) {
      for (double& v : g) v = 0;
      plan.gradient(i, x.data(), g.data());
      std::fprintf(out, "%d %zu %.17g", k, i, plan.value(i, x.data()));
      for (double v : g) std::fprintf(out, " %.17g", v);
      std::fprintf(out, " %.17g %.17g\n", plan.sampled_margin(i, true, x.data(), 0.01),
                   plan.sampled_margin(i, false, x.data(), 0.01));
    }
  }
}

}  // namespace ltl2cbf::testing
