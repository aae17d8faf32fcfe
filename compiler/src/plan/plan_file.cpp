#include "ltl2cbf/plan/plan_file.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/barrier/state_layout.hpp"
#include "ltl2cbf/ltl/parse.hpp"
#include "ltl2cbf/ltl/print.hpp"
#include "ltl2cbf/plan/routes.hpp"
#include "ltl2cbf/plan/time_bounds.hpp"
#include "ltl2cbf/resolve/limits.hpp"
#include "ltl2cbf/resolve/uncertainty.hpp"

namespace ltl2cbf::plan {
namespace {

using Json = nlohmann::ordered_json;
using mission::Mission;
using mission::Region;
using Expr = mission::Expression;

const char* const kShapes[] = {"circle", "ellipse", "box", "polygon", "halfplane"};

// --- Writing --------------------------------------------------------------------------------

Json pair(double x, double y) { return Json::array({x, y}); }

Json names(const Mission& m, const std::vector<std::uint32_t>& props) {
  Json out = Json::array();
  for (std::uint32_t i : props) out.push_back(m.propositions[i].name);
  return out;
}

Json letter_json(const Mission& m, const Letter& l) { return {{"true", names(m, l.pos)}, {"false", names(m, l.neg)}}; }

/// A constraint's expression as a tree: a number, a coordinate name, or
/// [operator, operands...] with operators + - * / ^ neg sqrt.
Json expression_json(const Expr& e, const std::vector<std::string>& coordinates) {
  switch (e.op) {
    case Expr::Op::Constant: return e.value;
    case Expr::Op::Variable: return coordinates.at(static_cast<std::size_t>(e.variable));
    default: break;
  }
  static const std::map<Expr::Op, const char*> ops{
      {Expr::Op::Negate, "neg"}, {Expr::Op::Add, "+"},   {Expr::Op::Subtract, "-"}, {Expr::Op::Multiply, "*"},
      {Expr::Op::Divide, "/"},   {Expr::Op::Power, "^"}, {Expr::Op::Sqrt, "sqrt"}};
  Json out = Json::array({ops.at(e.op)});
  for (const Expr& a : e.args) out.push_back(expression_json(a, coordinates));
  return out;
}

Json function_json(const Mission& m, Literal l, bool goal) {
  const auto& p = m.propositions[l.proposition];
  Json f = {{"proposition", p.name}, {"sense", l.positive ? "true" : "false"}};
  const std::string h_name = "h_" + (p.is_region() ? m.regions[static_cast<std::size_t>(p.region)].name : p.name);
  if (p.is_region()) {
    f["agent"] = m.agents[static_cast<std::size_t>(p.agent)].name;
    f["region"] = m.regions[static_cast<std::size_t>(p.region)].name;
  } else {
    f["constraint"] = p.name;
  }
  // ℓ as used in the QP: h for "true", avoid_level − h for "false" (the body
  // and Remark 2's ε); a goal counts once ℓ reaches its target.
  f["h"] = l.positive ? h_name : "avoid_level - " + h_name;
  if (l.positive)
    f["visit_level"] = barrier::visit_level(m, l.proposition);
  else
    f["avoid_level"] = barrier::avoid_level(m, l.proposition);
  if (goal && p.is_region()) {
    const GoalBound b = goal_bound(m, l);
    f["bound"] = b.max;
    f["time_bound_alone"] = b.time_alone;
  }
  return f;
}

Json functions_json(const Mission& m, const Letter& l, bool goal, const Letter* implied = nullptr) {
  Json out = Json::array();
  for (const Literal& x : l.literals()) {
    Json f = function_json(m, x, goal);
    if (implied)
      f["implied"] = x.positive ? implied->requires_true(x.proposition) : implied->requires_false(x.proposition);
    out.push_back(std::move(f));
  }
  return out;
}

Json routes_json(const Mission& m, const ReachProblem& p, double rate) {
  Json out = Json::array();
  for (const Route& r : p.routes) {
    Json points = Json::array();
    for (const auto& w : r.waypoints) points.push_back(pair(w.x, w.y));
    out.push_back({{"agent", m.agents[r.agent].name},
                   {"required", r.required},
                   {"start", pair(r.start.x, r.start.y)},
                   {"waypoints", points},
                   {"length", r.length()},
                   {"time_bound", r.required && rate > 0 ? Json(r.length() / rate) : Json(nullptr)}});
  }
  return out;
}

Json problem_json(const Mission& m, const ReachProblem& p) {
  const TimeBounds b = worst_case_bounds(m, p);
  return {{"from", letter_json(m, p.from)},
          {"to", letter_json(m, p.to)},
          {"goal", functions_json(m, p.goal, true, &p.implied)},
          {"safe", functions_json(m, p.safe, false)},
          {"routes", routes_json(m, p, b.rate)},
          {"shortest_time", p.shortest_time},
          {"waypoint_tolerance", waypoint_tolerance(m)},
          {"gamma", m.params.gamma},
          {"rho", m.params.rho},
          {"epsilon", m.params.epsilon},
          {"alpha", m.params.alpha},
          {"reach_rate", b.rate},
          {"time_bound", {{"composite", b.composite}, {"invariance", b.invariance}}}};
}

Json region_json(const Region& r) {
  Json j = {{"name", r.name}, {"shape", kShapes[static_cast<int>(r.shape)]}};
  switch (r.shape) {
    case Region::Shape::Circle:
    case Region::Shape::Ellipse:
      j["center"] = pair(r.center.x, r.center.y);
      if (r.shape == Region::Shape::Circle) j["radius"] = r.radius;
      j["P"] = Json::array({pair(r.P[0], r.P[1]), pair(r.P[2], r.P[3])});
      j["h"] = r.formulation == mission::Formulation::Paper
                   ? "1 - (p - center)' P (p - center)"
                   : "b (1 - sqrt((p - center)' P (p - center))), b = 1/sqrt(max eigenvalue of P)";
      break;
    case Region::Shape::Box:
    case Region::Shape::Polygon: {
      Json v = Json::array();
      for (const auto& p : r.vertices) v.push_back(pair(p.x, p.y));
      j["vertices"] = v;
      j["h"] = "min over edges of the signed distance, positive inside";
      break;
    }
    case Region::Shape::HalfPlane:
      j["normal"] = pair(r.normal.x, r.normal.y);
      j["offset"] = r.offset;
      j["h"] = "offset - normal . p";
      break;
  }
  return j;
}

// --- Reading --------------------------------------------------------------------------------

/// Thrown inside this file only, caught by read_plan_json: a JSON path and what is wrong there.
struct BadPlan {
  std::string path, message;
};

struct Node {
  const Json& j;
  std::string path;

  [[noreturn]] void fail(const std::string& message) const { throw BadPlan{path.empty() ? "/" : path, message}; }
  static std::string kind(const Json& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return "a boolean";
    if (v.is_number()) return "a number";
    if (v.is_string()) return "a string";
    if (v.is_array()) return "an array";
    return "an object";
  }
  Node operator[](const char* key) const {
    if (!j.is_object()) fail("expected an object, found " + kind(j));
    auto it = j.find(key);
    if (it == j.end()) fail(std::string("missing field '") + key + "'");
    return {*it, path + "/" + key};
  }
  bool has(const char* key) const { return j.is_object() && j.contains(key); }
  Node at(std::size_t i) const { return {j[i], path + "/" + std::to_string(i)}; }
  std::size_t size(std::size_t min = 0, std::size_t max = SIZE_MAX) const {
    if (!j.is_array()) fail("expected an array, found " + kind(j));
    if (j.size() < min || j.size() > max)
      fail(min == max ? "expected " + std::to_string(min) + " elements, found " + std::to_string(j.size())
           : max == SIZE_MAX
               ? "expected at least " + std::to_string(min) + " element(s), found " + std::to_string(j.size())
               : "expected " + std::to_string(min) + " to " + std::to_string(max) + " elements, found " +
                     std::to_string(j.size()));
    return j.size();
  }
  double number() const {
    if (!j.is_number()) fail("expected a number, found " + kind(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail("expected a finite number");
    return v;
  }
  double positive() const {
    const double v = number();
    if (!(v > 0)) fail("expected a positive number, found " + j.dump());
    return v;
  }
  std::size_t count() const {
    if (!j.is_number_unsigned()) fail("expected a non-negative integer, found " + kind(j));
    return j.get<std::size_t>();
  }
  std::string string() const {
    if (!j.is_string()) fail("expected a string, found " + kind(j));
    return j.get<std::string>();
  }
  mission::Vec2 point() const {
    size(2, 2);
    return {at(0).number(), at(1).number()};
  }
};

class Reader {
 public:
  Reader(ltl::FormulaFactory& f) : factory_(f) {}

  PlanFile read(const Json& root) {
    Node r{root, ""};
    if (!root.is_object()) r.fail("expected a plan object, found " + Node::kind(root));
    if (r["schema"].string() != kPlanSchema) r["schema"].fail("expected \"ltl2cbf-plan\": this is not an ltl2cbf plan");
    const Node version = r["version"];
    if (!version.j.is_number_integer() || version.j.get<long long>() != kPlanVersion)
      version.fail("schema version " + version.j.dump() + " is not supported (this ltl2cbf reads version " +
                   std::to_string(kPlanVersion) + "); compile the mission again");
    PlanFile out;
    read_mission(r["mission"], out.mission);
    mission::cost_uncertainty(out.mission);
    // Values: every range, size, convexity and placement, as for mission files.
    if (auto problem = mission::check_mission(out.mission)) {
      Node at = r["mission"];
      at.path += "/" + problem->where;
      at.fail(problem->what);
    }
    read_formula(r, out.mission);
    read_plan(r, out.mission, out.plan);
    return out;
  }

 private:
  void read_mission(Node n, Mission& m) {
    m.name = n["name"].string();
    const Node w = n["workspace"];
    const Node wx = w["x"], wy = w["y"];
    wx.size(2, 2);
    wy.size(2, 2);
    m.workspace = {wx.at(0).number(), wx.at(1).number(), wy.at(0).number(), wy.at(1).number()};
    const Node p = n["parameters"];
    m.params.gamma = p["gamma"].positive();
    m.params.rho = p["rho"].number();
    if (!(m.params.rho >= 0 && m.params.rho < 1)) p["rho"].fail("expected rho in [0, 1)");
    m.params.epsilon = p["epsilon"].positive();
    m.params.alpha = p["alpha"].positive();
    m.params.dt = p["dt"].positive();
    const std::string formulation = p["formulation"].string();
    if (formulation == "paper")
      m.params.formulation = mission::Formulation::Paper;
    else if (formulation == "distance")
      m.params.formulation = mission::Formulation::Distance;
    else
      p["formulation"].fail("expected \"distance\" or \"paper\", found \"" + formulation + "\"");
    m.params.visit_margin = p["visit_margin"].number();
    m.params.collision_margin = p["collision_margin"].number();
    const Node collisions = p["collisions"];
    if (!collisions.j.is_boolean()) collisions.fail("expected a boolean, found " + Node::kind(collisions.j));
    m.params.collisions = collisions.j.get<bool>();
    const Node routes = p["routes"];
    if (!routes.j.is_boolean()) routes.fail("expected a boolean, found " + Node::kind(routes.j));
    m.params.routes = routes.j.get<bool>();
    m.params.route_clearance = p["route_clearance"].number();
    if (!(m.params.route_clearance >= 0 && m.params.route_clearance <= mission::kMaxMargin))
      p["route_clearance"].fail("expected route_clearance in [0, " + std::to_string(mission::kMaxMargin) + "] m");
    if (p.has("uncertainty")) {
      // Optional: plans without declared uncertainty do not write it.
      const Node u = p["uncertainty"];
      auto& declared = m.params.uncertainty;
      declared.position_error = u["position_error"].number();
      declared.heading_error = u["heading_error"].number();
      declared.delay = u["delay"].number();
      declared.disturbance = u["disturbance"].number();
    }
    const Node agents = n["agents"];
    for (std::size_t i = 0, k = agents.size(1); i < k; ++i) {
      const Node a = agents.at(i);
      mission::Agent ag;
      ag.name = a["name"].string();
      const std::string dyn = a["dynamics"].string();
      if (dyn == "single_integrator")
        ag.dynamics = mission::Dynamics::SingleIntegrator;
      else if (dyn == "unicycle")
        ag.dynamics = mission::Dynamics::Unicycle;
      else
        a["dynamics"].fail("expected \"single_integrator\" or \"unicycle\", found \"" + dyn + "\"");
      ag.start = a["start"].point();
      if (ag.dynamics == mission::Dynamics::Unicycle) {
        ag.heading = a["heading"].number();
        ag.projection_distance = a["projection_distance"].positive();
      }
      if (a.has("max_speed")) ag.max_speed = a["max_speed"].positive();
      ag.radius = a["radius"].number();
      if (ag.dynamics == mission::Dynamics::Unicycle) ag.body_offset = a["body_offset"].number();
      if (!agent_index_.emplace(ag.name, m.agents.size()).second)
        a["name"].fail("agent '" + ag.name + "' is listed twice");
      m.agents.push_back(std::move(ag));
    }
    const Node regions = n["regions"];
    for (std::size_t i = 0, k = regions.size(); i < k; ++i) {
      m.regions.push_back(read_region(regions.at(i), m.workspace));
      m.regions.back().formulation = m.params.formulation;
      if (!region_index_.emplace(m.regions.back().name, i).second)
        regions.at(i)["name"].fail("region '" + m.regions.back().name + "' is listed twice");
    }
    std::vector<std::string> agent_names;
    for (const auto& a : m.agents) agent_names.push_back(a.name);
    coordinates_ = barrier::coordinate_names(agent_names);
    const Node constraints = n["constraints"];
    for (std::size_t i = 0, k = constraints.size(); i < k; ++i) {
      const Node c = constraints.at(i);
      mission::Constraint con;
      con.name = c["name"].string();
      con.h = read_expression(c["expression"], 0);
      con.variable_names = coordinates_;
      if (!constraint_index_.emplace(con.name, i).second)
        c["name"].fail("constraint '" + con.name + "' is listed twice");
      m.constraints.push_back(std::move(con));
    }
  }

  Region read_region(Node n, const mission::Workspace& w) {
    Region r;
    r.name = n["name"].string();
    const std::string shape = n["shape"].string();
    int s = -1;
    for (int k = 0; k < 5; ++k)
      if (shape == kShapes[k]) s = k;
    if (s < 0) n["shape"].fail("expected one of circle, ellipse, box, polygon, halfplane, found \"" + shape + "\"");
    r.shape = static_cast<Region::Shape>(s);
    switch (r.shape) {
      case Region::Shape::Circle:
      case Region::Shape::Ellipse: {
        r.center = n["center"].point();
        if (r.shape == Region::Shape::Circle) r.radius = n["radius"].positive();
        const Node P = n["P"];
        P.size(2, 2);
        const auto row0 = P.at(0).point(), row1 = P.at(1).point();
        r.P = {row0.x, row0.y, row1.x, row1.y};
        break;
      }
      case Region::Shape::Box:
      case Region::Shape::Polygon: {
        const Node v = n["vertices"];
        const std::size_t k = v.size(r.shape == Region::Shape::Box ? 4 : 3, r.shape == Region::Shape::Box ? 4 : 1000);
        for (std::size_t i = 0; i < k; ++i) r.vertices.push_back(v.at(i).point());
        break;
      }
      case Region::Shape::HalfPlane: {
        r.normal = n["normal"].point();
        r.offset = n["offset"].number();
        break;
      }
    }
    (void)w;
    return r;
  }

  Expr read_expression(Node n, int depth) {
    if (depth > 200) n.fail("the expression is nested too deeply");
    if (n.j.is_number()) return Expr::constant(n.number());
    if (n.j.is_string()) {
      const std::string name = n.string();
      for (std::size_t v = 0; v < coordinates_.size(); ++v)
        if (coordinates_[v] == name) return Expr::variable_of(static_cast<int>(v));
      n.fail("unknown coordinate '" + name + "'; expected agent.x or agent.y of a listed agent");
    }
    const std::size_t k = n.size(2, 3);
    const std::string op = n.at(0).string();
    static const std::map<std::string, std::pair<Expr::Op, std::size_t>> ops{
        {"neg", {Expr::Op::Negate, 1}}, {"sqrt", {Expr::Op::Sqrt, 1}},  {"+", {Expr::Op::Add, 2}},
        {"-", {Expr::Op::Subtract, 2}}, {"*", {Expr::Op::Multiply, 2}}, {"/", {Expr::Op::Divide, 2}},
        {"^", {Expr::Op::Power, 2}}};
    auto it = ops.find(op);
    if (it == ops.end()) n.at(0).fail("unknown operator \"" + op + "\"; expected + - * / ^ neg sqrt");
    if (k != it->second.second + 1)
      n.fail("operator \"" + op + "\" takes " + std::to_string(it->second.second) + " operand(s)");
    if (it->second.second == 1) return Expr::unary(it->second.first, read_expression(n.at(1), depth + 1));
    Expr b = read_expression(n.at(2), depth + 1);
    if (it->second.first == Expr::Op::Power && !b.is_constant()) n.at(2).fail("the exponent must be a number");
    return Expr::binary(it->second.first, read_expression(n.at(1), depth + 1), std::move(b));
  }

  void read_formula(Node r, Mission& m) {
    const Node f = r["formula"];
    m.formula_text = f.string();
    SourceBuffer text("formula", m.formula_text);
    Diagnostics d;
    const ltl::ParsedFormula parsed = ltl::parse_formula(factory_, text, d);
    if (!parsed) f.fail("not a formula: " + (d.all().empty() ? std::string("?") : d.all().front().message));
    m.formula = parsed.formula;
    const Node props = r["propositions"];
    const std::size_t k = props.size();
    std::vector<std::string> listed;
    for (std::size_t i = 0; i < k; ++i) listed.push_back(props.at(i).string());
    // The formula's, then any agent.region the formula does not name: a plan
    // made while running keeps agents out of blocked regions (plan/replan.hpp).
    const std::size_t own = parsed.ap_names.size();
    if (k < own || !std::equal(parsed.ap_names.begin(), parsed.ap_names.end(), listed.begin()))
      props.fail("expected the formula's propositions in order of first occurrence, [" + join(parsed.ap_names) +
                 "], then any agent.region it does not name");
    for (std::size_t i = own; i < k; ++i)
      if (std::find(listed.begin(), listed.begin() + static_cast<std::ptrdiff_t>(i), listed[i]) !=
              listed.begin() + static_cast<std::ptrdiff_t>(i) ||
          constraint_index_.count(listed[i]) > 0)
        props.at(i).fail("'" + listed[i] + "' is listed twice, or is a constraint the formula does not name");
    for (std::size_t i = 0; i < k; ++i) {
      mission::Proposition p;
      p.name = listed[i];
      const std::size_t dot = p.name.find('.');
      if (dot != std::string::npos) {
        auto a = agent_index_.find(p.name.substr(0, dot));
        auto g = region_index_.find(p.name.substr(dot + 1));
        if (a != agent_index_.end() && g != region_index_.end()) {
          p.agent = static_cast<int>(a->second);
          p.region = static_cast<int>(g->second);
        }
      } else if (auto c = constraint_index_.find(p.name); c != constraint_index_.end()) {
        p.constraint = static_cast<int>(c->second);
      }
      if (p.region < 0 && p.constraint < 0)
        props.at(i).fail("'" + p.name + "' is neither agent.region of the listed agents and regions nor a constraint");
      m.propositions.push_back(std::move(p));
    }
  }

  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  }

  Letter read_letter(Node n, const Mission& m) {
    std::vector<Literal> lits;
    for (const char* part : {"true", "false"}) {
      const Node list = n[part];
      for (std::size_t i = 0, k = list.size(); i < k; ++i) lits.push_back({proposition(list.at(i), m), part[0] == 't'});
    }
    return checked_letter(n, lits);
  }

  Letter read_functions(Node n, const Mission& m) {
    std::vector<Literal> lits;
    for (std::size_t i = 0, k = n.size(); i < k; ++i) {
      const Node f = n.at(i);
      const std::string sense = f["sense"].string();
      if (sense != "true" && sense != "false")
        f["sense"].fail("expected \"true\" or \"false\", found \"" + sense + "\"");
      lits.push_back({proposition(f["proposition"], m), sense == "true"});
    }
    return checked_letter(n, lits);
  }

  static Letter checked_letter(Node n, const std::vector<Literal>& lits) {
    Letter l = Letter::of(lits);
    for (std::uint32_t i : l.pos)
      if (l.requires_false(i)) n.fail("a proposition is required both true and false");
    if (l.size() != lits.size()) n.fail("a proposition is listed twice");
    return l;
  }

  static std::uint32_t proposition(Node n, const Mission& m) {
    const std::string name = n.string();
    for (std::size_t i = 0; i < m.propositions.size(); ++i)
      if (m.propositions[i].name == name) return static_cast<std::uint32_t>(i);
    n.fail("unknown proposition '" + name + "'");
  }

  void read_plan(Node r, const Mission& m, Plan& p) {
    const Node a = r["automaton"];
    p.automaton_states = a["states"].count();
    p.automaton_edges = a["edges"].count();
    p.pruned_edges = a["pruned_edges"].count();
    p.doubtful_edges = a["doubtful_edges"].count();
    p.initial_letter = read_letter(r["initial_letter"], m);
    if (p.initial_letter.size() != m.propositions.size())
      r["initial_letter"].fail("expected every proposition's value");
    const Node lasso = r["lasso"];
    const Node prefix = lasso["prefix"], cycle = lasso["cycle"];
    for (std::size_t i = 0, k = prefix.size(1); i < k; ++i) p.prefix.push_back(read_letter(prefix.at(i), m));
    for (std::size_t i = 0, k = cycle.size(1); i < k; ++i) p.cycle.push_back(read_letter(cycle.at(i), m));
    if (!(p.prefix.front() == p.initial_letter)) prefix.at(0).fail("expected the initial letter");
    p.cost = r["estimated_travel"].number();
    const Node rejected = r["lassos_rejected"];
    p.lassos_rejected = static_cast<int>(std::min<std::size_t>(rejected.count(), 1u << 30));
    const Node problems = r["problems"];
    const Node pp = problems["prefix"], cp = problems["cycle"];
    const std::size_t np = pp.size(), nc = cp.size(1);
    if (np + 1 != p.prefix.size())
      pp.fail("expected " + std::to_string(p.prefix.size() - 1) + " problem(s), one per step of /lasso/prefix, found " +
              std::to_string(np));
    if (nc != p.cycle.size())
      cp.fail("expected " + std::to_string(p.cycle.size()) + " problem(s), one per letter of /lasso/cycle, found " +
              std::to_string(nc));
    for (std::size_t i = 0; i < np; ++i) p.prefix_problems.push_back(read_problem(pp.at(i), m));
    for (std::size_t i = 0; i < nc; ++i) p.cycle_problems.push_back(read_problem(cp.at(i), m));
  }

  ReachProblem read_problem(Node n, const Mission& m) {
    ReachProblem p;
    p.from = read_letter(n["from"], m);
    p.to = read_letter(n["to"], m);
    p.goal = read_functions(n["goal"], m);
    p.safe = read_functions(n["safe"], m);
    std::vector<Literal> implied;
    const Node goal = n["goal"];
    for (std::size_t i = 0, k = goal.size(); i < k; ++i) {
      const Node f = goal.at(i)["implied"];
      if (!f.j.is_boolean()) f.fail("expected a boolean, found " + Node::kind(f.j));
      if (f.j.get<bool>())
        implied.push_back({proposition(goal.at(i)["proposition"], m), goal.at(i)["sense"].string() == "true"});
    }
    p.implied = Letter::of(implied);
    p.shortest_time = n["shortest_time"].number();
    if (p.shortest_time < 0) n["shortest_time"].fail("expected a non-negative number of seconds");
    const Node routes = n["routes"];
    for (std::size_t i = 0, k = routes.size(); i < k; ++i) {
      const Node r = routes.at(i);
      Route route;
      const std::string agent = r["agent"].string();
      const auto it = agent_index_.find(agent);
      if (it == agent_index_.end()) r["agent"].fail("unknown agent '" + agent + "'");
      route.agent = static_cast<std::uint32_t>(it->second);
      for (const auto& x : p.routes)
        if (x.agent == route.agent) r["agent"].fail("a second route for agent '" + agent + "'");
      const Node required = r["required"];
      if (!required.j.is_boolean()) required.fail("expected a boolean, found " + Node::kind(required.j));
      route.required = required.j.get<bool>();
      route.start = inside(r["start"], m);
      const Node points = r["waypoints"];
      // The runtime counts waypoints in 16 bits.
      for (std::size_t w = 0, kw = points.size(1, 65535); w < kw; ++w)
        route.waypoints.push_back(inside(points.at(w), m));
      p.routes.push_back(std::move(route));
    }
    return p;
  }

  static mission::Vec2 inside(Node n, const Mission& m) {
    const mission::Vec2 v = n.point();
    const auto& w = m.workspace;
    if (!(v.x >= w.xmin && v.x <= w.xmax && v.y >= w.ymin && v.y <= w.ymax)) n.fail("a waypoint outside the workspace");
    return v;
  }

  ltl::FormulaFactory& factory_;
  std::map<std::string, std::size_t> agent_index_, region_index_, constraint_index_;
  std::vector<std::string> coordinates_;
};

}  // namespace

namespace {

Json plan_json(const Mission& m, const Plan& plan) {
  Json mission = {
      {"name", m.name},
      {"workspace", {{"x", pair(m.workspace.xmin, m.workspace.xmax)}, {"y", pair(m.workspace.ymin, m.workspace.ymax)}}},
      {"parameters",
       {{"gamma", m.params.gamma},
        {"rho", m.params.rho},
        {"epsilon", m.params.epsilon},
        {"alpha", m.params.alpha},
        {"dt", m.params.dt},
        {"formulation", m.params.formulation == mission::Formulation::Paper ? "paper" : "distance"},
        {"visit_margin", m.params.visit_margin},
        {"collision_margin", m.params.collision_margin},
        {"collisions", m.params.collisions},
        {"routes", m.params.plans_routes()},
        {"route_clearance", m.params.route_clearance}}}};
  if (const auto& u = m.params.uncertainty; u.any())
    mission["parameters"]["uncertainty"] = {{"position_error", u.position_error},
                                            {"heading_error", u.heading_error},
                                            {"delay", u.delay},
                                            {"disturbance", u.disturbance}};
  Json agents = Json::array();
  for (const auto& a : m.agents) {
    Json j = {{"name", a.name},
              {"dynamics", a.dynamics == mission::Dynamics::Unicycle ? "unicycle" : "single_integrator"},
              {"start", pair(a.start.x, a.start.y)}};
    if (a.dynamics == mission::Dynamics::Unicycle) {
      j["heading"] = a.heading;
      j["projection_distance"] = a.projection_distance;
    }
    if (a.max_speed) j["max_speed"] = *a.max_speed;
    j["radius"] = a.radius;
    if (a.dynamics == mission::Dynamics::Unicycle) j["body_offset"] = a.body_offset;
    j["clearance_radius"] = a.clearance_radius();  // derived: recomputed, and checked (check_derived_fields)
    agents.push_back(j);
  }
  mission["agents"] = agents;
  Json regions = Json::array();
  for (const auto& r : m.regions) regions.push_back(region_json(r));
  mission["regions"] = regions;
  std::vector<std::string> agent_names;
  for (const auto& a : m.agents) agent_names.push_back(a.name);
  const auto vars = barrier::coordinate_names(agent_names);
  Json constraints = Json::array();
  for (const auto& c : m.constraints) {
    Json gradient = Json::object();
    for (std::size_t v = 0; v < vars.size(); ++v)
      if (c.h.depends_on(static_cast<int>(v))) gradient[vars[v]] = c.h.derivative(static_cast<int>(v)).to_string(vars);
    Json entry = {{"name", c.name},
                  {"h", c.h.to_string(vars)},
                  {"expression", expression_json(c.h, vars)},
                  {"gradient", gradient}};
    // Derived, for executors that read plans without the compiler (python/ltl2cbf/portable.py);
    // recomputed when read, and checked against the file. No "hessian": no curvature margin (unbounded).
    const barrier::Curvature k = barrier::constraint_curvature(m, c);
    entry["curvature"] = {{"agents", k.agents}};
    if (std::isfinite(k.hessian)) entry["curvature"]["hessian"] = k.hessian;
    constraints.push_back(entry);
  }
  mission["constraints"] = constraints;

  Json root = {{"schema", kPlanSchema}, {"version", kPlanVersion}, {"mission", mission}, {"formula", m.formula_text}};
  Json props = Json::array();
  for (const auto& p : m.propositions) props.push_back(p.name);
  root["propositions"] = props;
  root["automaton"] = {{"states", plan.automaton_states},
                       {"edges", plan.automaton_edges},
                       {"pruned_edges", plan.pruned_edges},
                       {"doubtful_edges", plan.doubtful_edges}};
  root["initial_letter"] = letter_json(m, plan.initial_letter);
  Json prefix = Json::array(), cycle = Json::array();
  for (const auto& l : plan.prefix) prefix.push_back(letter_json(m, l));
  for (const auto& l : plan.cycle) cycle.push_back(letter_json(m, l));
  root["lasso"] = {{"prefix", prefix}, {"cycle", cycle}};
  root["estimated_travel"] = plan.cost;
  root["lassos_rejected"] = plan.lassos_rejected;
  Json pp = Json::array(), cp = Json::array();
  for (const auto& p : plan.prefix_problems) pp.push_back(problem_json(m, p));
  for (const auto& p : plan.cycle_problems) cp.push_back(problem_json(m, p));
  root["problems"] = {{"prefix", pp}, {"cycle", cp}};
  return root;
}

bool numbers_agree(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}); }

/// Every field of `expected` (what the writer makes of the plan read) is in
/// `given` with the same value, numbers to rounding: the fields that are
/// derived — time bounds, rates, levels, the problems' copies of the
/// parameters, descriptions — are recomputed when a plan is read, so an edit
/// to one is refused at its path instead of being silently ignored. Fields
/// that `expected` lacks are allowed (a later writer may add some).
void require_agreement(const Json& expected, const Json& given, const std::string& path) {
  const Node at{given, path};
  auto differs = [&] {
    at.fail("expected " + expected.dump() + ", found " + given.dump() +
            ": this field is derived from the rest of the plan and recomputed when it is read; "
            "change what it is derived from (the mission) and compile again");
  };
  if (expected.is_number()) {
    if (!given.is_number()) at.fail("expected a number, found " + Node::kind(given));
    if (!numbers_agree(expected.get<double>(), given.get<double>())) differs();
  } else if (expected.is_object()) {
    for (auto it = expected.begin(); it != expected.end(); ++it)
      require_agreement(it.value(), at[it.key().c_str()].j, path + "/" + it.key());
  } else if (expected.is_array()) {
    at.size(expected.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
      require_agreement(expected[i], given[i], path + "/" + std::to_string(i));
  } else if (Node::kind(expected) != Node::kind(given)) {
    at.fail("expected " + Node::kind(expected) + ", found " + Node::kind(given));
  } else if (expected != given) {
    differs();
  }
}

}  // namespace

std::string write_plan_json(const Mission& m, const Plan& plan) { return plan_json(m, plan).dump(2) + "\n"; }

bool check_derived_fields(const SourceBuffer& source, const Mission& m, const Plan& plan, Diagnostics& d) {
  try {
    require_agreement(plan_json(m, plan), Json::parse(source.text()), "");
    return true;
  } catch (const BadPlan& e) {
    d.file_error(&source, "at " + e.path + ": " + e.message);
  } catch (const Json::exception& e) {  // read_plan_json read this text: not expected
    d.file_error(&source, std::string("not a valid plan: ") + e.what());
  }
  return false;
}

std::optional<PlanFile> read_plan_json(const SourceBuffer& source, ltl::FormulaFactory& factory, Diagnostics& d) {
  // Depth first: nlohmann's parser recurses neither on parse nor on destruction,
  // but a bound keeps hostile files cheap.
  std::size_t depth = 0, max_depth = 0;
  for (char c : source.text()) {
    if (c == '[' || c == '{')
      max_depth = std::max(max_depth, ++depth);
    else if ((c == ']' || c == '}') && depth > 0)
      --depth;
  }
  if (max_depth > 64) {
    d.file_error(&source, "the plan file nests " + std::to_string(max_depth) + " levels deep; a plan has at most 64");
    return std::nullopt;
  }
  Json root;
  try {
    root = Json::parse(source.text());
  } catch (const Json::out_of_range& e) {  // a number beyond double's range
    d.file_error(&source, "cannot read plan '" + source.name() + "': a number is out of range: " +
                              std::string(e.what()).substr(std::string(e.what()).find(']') + 2));
    return std::nullopt;
  } catch (const Json::parse_error& e) {
    const std::size_t at = e.byte > 0 ? std::min(e.byte - 1, source.text().size()) : 0;
    std::string message = e.what();
    if (auto k = message.find("syntax error while parsing value - "); k != std::string::npos)
      message = message.substr(k + 35);
    else if (auto k2 = message.find("]: "); k2 != std::string::npos)
      message = message.substr(k2 + 3);
    d.error(&source, {at, std::min(at + 1, source.text().size())},
            "cannot read plan '" + source.name() + "': invalid JSON: " + message);
    return std::nullopt;
  }
  try {
    return Reader(factory).read(root);
  } catch (const BadPlan& e) {
    d.file_error(&source, "at " + e.path + ": " + e.message);
    return std::nullopt;
  } catch (const Json::exception& e) {  // a case the checks above missed: still an error, not a crash
    d.file_error(&source, std::string("not a valid plan: ") + e.what());
    return std::nullopt;
  }
}

}  // namespace ltl2cbf::plan
