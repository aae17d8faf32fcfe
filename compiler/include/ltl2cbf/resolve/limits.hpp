// The numeric ranges a mission accepts, and the check of a typed mission
// against them: one statement of what is valid, for mission files (the
// resolver, which also locates each error in the text) and for plan files
// (plan_file.cpp, which names the JSON path). Geometry and CGAL only ever see
// missions that pass it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ltl2cbf/mission/eigenvalues.hpp"
#include "ltl2cbf/mission/mission.hpp"

namespace ltl2cbf::mission {

inline constexpr double kMaxCoordinate = 1e6;     ///< |x|, |y| of anything, in metres
inline constexpr double kMinWorkspace = 1e-3;     ///< m, each side of the workspace
inline constexpr double kMinFeatureRatio = 1e-6;  ///< radii, semi-axes, box sides, edges ≥ this × the workspace's size
inline constexpr double kMinDt = 1e-5, kMaxDt = 10;
inline constexpr double kMinRate = 1e-6, kMaxRate = 1e6;  ///< gamma, alpha
inline constexpr double kMaxEpsilon = 1e3;
/// m/s. Below a millimetre a second every time bound is past any mission's
/// length and a simulated run is all control steps.
inline constexpr double kMinSpeed = 1e-3, kMaxSpeed = 1e3;
inline constexpr double kMaxRadius = 10;                            ///< m, a body's radius and offset
inline constexpr double kMaxMargin = 10;                            ///< m, visit and collision margins
inline constexpr double kMaxHeadingError = 3.15;                    ///< rad (π and a little): heading_error
inline constexpr double kMaxDelay = 10;                             ///< s: delay
inline constexpr double kMinProjection = 1e-4, kMaxProjection = 1;  ///< m, a unicycle's projection distance

/// The smallest radius, semi-axis, box side or polygon edge in `workspace`.
double min_feature(const Workspace& workspace);

/// Whether `h` and its gradient are finite at `x`.
bool finite_with_gradient(const Expression& h, const std::vector<double>& x);

/// Why a constraint whose derivatives exceed kMaxDerivativeNodes is refused
/// (one text for mission files and plan files).
std::string too_large_to_differentiate();

/// What is wrong with a mission, if anything: `where` is "parameters/gamma",
/// "agents/0/start", "regions/2", "constraints/0" (a JSON path below /mission).
struct MissionProblem {
  std::string where, what;
};
/// Checks every number of `mission` against the ranges above: finite, in
/// range, sizes above min_feature, P positive definite, polygons strictly
/// convex and counter-clockwise, regions and starts inside the workspace, and
/// every constraint and its gradient finite at the start positions.
std::optional<MissionProblem> check_mission(const Mission& mission);

}  // namespace ltl2cbf::mission
