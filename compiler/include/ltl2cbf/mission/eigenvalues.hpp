// The eigenvalues of an ellipse's matrix P: what sizes an ellipse (its
// semi-axes are 1/√λ), needed by the resolver's checks and the barrier maths.
#pragma once

#include <array>

namespace ltl2cbf::mission {

/// The eigenvalues of a symmetric 2×2 P (row-major), computed without forming
/// the determinant, which overflows for large entries.
struct Eigenvalues {
  double smallest = 0, largest = 0;
};
Eigenvalues eigenvalues(const std::array<double, 4>& P);

}  // namespace ltl2cbf::mission
