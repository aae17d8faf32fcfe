// Which slice of the team's stacked state belongs to which agent: the one
// place that knows the layout [x0, y0, x1, y1, ...] of controlled points.
// Constraint expressions number their variables the same way.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ltl2cbf::barrier {

/// Coordinates per agent in the stacked state (the controlled point's x, y).
inline constexpr std::size_t kAgentDim = 2;

/// Offset of agent `agent`'s slice in the stacked state.
constexpr std::size_t agent_offset(std::size_t agent) { return kAgentDim * agent; }
/// The stacked state's dimension for `agents` agents.
constexpr std::size_t state_dim(std::size_t agents) { return kAgentDim * agents; }
/// Index of agent `agent`'s coordinate `axis` (0 = x, 1 = y).
constexpr std::size_t coordinate_index(std::size_t agent, std::size_t axis) { return agent_offset(agent) + axis; }
/// The agent that state coordinate `index` belongs to, and its axis.
constexpr std::size_t agent_of_coordinate(std::size_t index) { return index / kAgentDim; }
constexpr std::size_t axis_of_coordinate(std::size_t index) { return index % kAgentDim; }

/// Names of the state's coordinates: "r1.x", "r1.y", ... for `agent_names`.
std::vector<std::string> coordinate_names(const std::vector<std::string>& agent_names);

}  // namespace ltl2cbf::barrier
