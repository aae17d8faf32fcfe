#include "ltl2cbf/mission/eigenvalues.hpp"

#include <cmath>

namespace ltl2cbf::mission {

Eigenvalues eigenvalues(const std::array<double, 4>& P) {
  // The mean of the diagonal ± half the spread, both without overflow.
  const double mean = 0.5 * P[0] + 0.5 * P[3], half = std::hypot(0.5 * P[0] - 0.5 * P[3], P[1]);
  return {mean - half, mean + half};
}

}  // namespace ltl2cbf::mission
