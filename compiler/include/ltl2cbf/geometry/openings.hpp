// The narrow openings of a robot's free space: gaps between two obstacles
// (regions it must avoid, or the workspace's sides) too narrow for its body,
// so that a missing route can be explained by the passage that closes it.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "ltl2cbf/mission/mission.hpp"

namespace ltl2cbf::geometry {

/// An obstacle: a region of the mission, or one side of the workspace.
struct Obstacle {
  enum class Kind { Region, WorkspaceSide };
  Kind kind = Kind::Region;
  std::size_t index = 0;  ///< the region's index, or the side: 0 x = xmin, 1 x = xmax, 2 y = ymin, 3 y = ymax
};

struct Opening {
  Obstacle first, second;
  mission::Vec2 at;  ///< the middle of the narrowest place
  double width = 0;  ///< m, the gap between the two obstacles there
};

/// The opening narrower than `width_needed` (m) nearest to the segment from
/// `from` to `to`, among the gaps between the regions `obstacles` and the
/// workspace's sides; nothing if every gap is at least that wide or closed
/// (obstacles that touch or overlap leave no opening). Curved regions are
/// measured on their outlines (barrier::outline), so widths are exact for
/// boxes, polygons and half-planes and within a few millimetres per metre of
/// radius for circles and ellipses. Cost: quadratic in the obstacles' count
/// and in their outlines' vertices.
std::optional<Opening> narrow_opening(const mission::Mission& mission, const std::vector<std::size_t>& obstacles,
                                      double width_needed, mission::Vec2 from, mission::Vec2 to);

}  // namespace ltl2cbf::geometry
