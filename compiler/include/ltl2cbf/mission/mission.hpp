// The typed mission: what a .ltl file declares, resolved and checked.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/mission/expression.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace ltl2cbf::mission {

struct Vec2 {
  double x = 0, y = 0;
  friend bool operator==(Vec2, Vec2) = default;
};

struct Workspace {
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  bool contains(Vec2 p) const { return p.x >= xmin && p.x <= xmax && p.y >= ymin && p.y <= ymax; }
};

enum class Dynamics { SingleIntegrator, Unicycle };

struct Agent {
  std::string name;
  Dynamics dynamics = Dynamics::SingleIntegrator;
  Vec2 start;
  double heading = 0;                 ///< unicycle only (rad)
  std::optional<double> max_speed;    ///< m/s
  double projection_distance = 0.05;  ///< unicycle: the point p + l·[cos θ, sin θ] is controlled
  /// The body: a disc of this radius (m) centred `body_offset` ahead of the
  /// pose along the heading. Defaults: a point for single integrators; the
  /// Robotarium's GRITSbot collider (radius 0.0675 m, 0.025 m ahead) for unicycles.
  double radius = 0;
  double body_offset = 0;
  /// What the mission's declared uncertainty costs this agent (set by the
  /// resolver from rt::uncertainty_cost, docs/uncertainty.md): the room its
  /// rows keep (m) and the velocity they reserve (m/s). 0 without uncertainty.
  double uncertainty_margin = 0;
  double uncertainty_rate = 0;
  SourceRange range;  ///< the declaration

  /// The radius of a disc around the controlled point that contains the
  /// body whatever the heading: keeping this disc clear keeps the body clear.
  double clearance_radius() const {
    const double l = dynamics == Dynamics::Unicycle ? projection_distance : 0.0;
    return radius + (l > body_offset ? l - body_offset : body_offset - l);
  }
  /// The disc the planner keeps clear around the measured controlled point:
  /// the body's and the declared uncertainty's margin (routes, realizability).
  double planning_radius() const { return clearance_radius() + uncertainty_margin; }
};

/// Robotarium GRITSbot defaults for unicycles (rps robotarium_abc.py).
inline constexpr double kGritsbotRadius = 0.0675, kGritsbotBodyOffset = 0.025;

/// How region barrier functions are written (region_barrier.hpp): `Distance`
/// (the default) makes every h a 1-Lipschitz function in metres, so rates are
/// speeds and margins are distances; `Paper` keeps the paper's quadratic h for
/// circles and ellipses (Fig. 1 and Fig. 2 reproduce).
enum class Formulation { Distance, Paper };

/// A region r = {p : h_r(p) ≥ 0}.
struct Region {
  enum class Shape { Circle, Ellipse, Box, Polygon, HalfPlane };
  std::string name;
  Shape shape = Shape::Ellipse;
  Vec2 center;                          ///< circle, ellipse
  std::array<double, 4> P{1, 0, 0, 1};  ///< ellipse and circle: h = 1 − (p−c)ᵀP(p−c), P row-major, SPD
  double radius = 0;                    ///< circle
  std::array<double, 2> axes{0, 0};     ///< ellipse semi-axes, when given that way
  double rotation = 0;                  ///< ellipse rotation (rad)
  std::vector<Vec2> vertices;           ///< box (4, counter-clockwise) and polygon (convex, counter-clockwise)
  Vec2 normal;                          ///< half-plane: h = offset − normal·p
  double offset = 0;
  Formulation formulation = Formulation::Distance;  ///< the mission's, copied here by the resolver
  SourceRange range;
  // Its barrier function h_r — value, gradient, bounds, polygons, outline and
  // generated code — is in ltl2cbf/barrier/region_barrier.hpp.
};

struct Constraint {
  std::string name;
  Expression h;  ///< over the stacked agent positions
  std::vector<std::string> variable_names;
  SourceRange range;
};

struct Parameters {
  double gamma = 1.0;     ///< finite-time convergence rate γ
  double rho = 0.5;       ///< exponent ρ ∈ [0, 1) of the invariance conditions
  double epsilon = 0.01;  ///< margin ε for propositions that must stay false (Remark 2)
  double alpha = 1.0;     ///< weight α of every goal function in Theorem 1
  double dt = 0.01;       ///< control period (s)
  Formulation formulation = Formulation::Distance;
  double visit_margin = 0.02;       ///< m: a visit puts the controlled point this far inside the region
  double collision_margin = 0.005;  ///< m: bodies keep at least this gap
  bool collisions = true;           ///< collision avoidance between every pair of agents
  /// Plan routes around what must be avoided (plan/routes.hpp); unset: on in
  /// the distance formulation, off in the paper's (its QP as published).
  std::optional<bool> routes;
  bool plans_routes() const { return routes.value_or(formulation == Formulation::Distance); }
  double route_clearance = 0.05;  ///< m: routes keep this much more than the body from what they avoid
  /// Bounds on what the controller cannot see (docs/uncertainty.md); 0: exact.
  struct Uncertainty {
    double position_error = 0;  ///< m: measured position to true position
    double heading_error = 0;   ///< rad: measured heading to true heading
    double delay = 0;           ///< s: from measuring a pose to the input acting
    double disturbance = 0;     ///< m/s: an additive velocity's norm
    bool any() const { return position_error > 0 || heading_error > 0 || delay > 0 || disturbance > 0; }
  } uncertainty;
};

/// What an atomic proposition of the formula means.
struct Proposition {
  std::string name;     ///< as written: "r1.A" or "link"
  int agent = -1;       ///< agent-in-region: the agent's index
  int region = -1;      ///< and the region's; -1 for a global constraint
  int constraint = -1;  ///< global constraint index, or -1
  bool is_region() const { return region >= 0; }
};

struct Mission {
  std::string name;  ///< the file's stem ("paper")
  Workspace workspace;
  Parameters params;
  std::vector<Agent> agents;
  std::vector<Region> regions;
  std::vector<Constraint> constraints;
  ltl::Formula formula = nullptr;
  std::string formula_text;
  SourceRange formula_range;
  std::vector<Proposition> propositions;  ///< the formula's, in order of first occurrence
  // The barrier function behind each proposition, over the stacked state, is in
  // ltl2cbf/barrier/proposition_barrier.hpp.
};

}  // namespace ltl2cbf::mission
