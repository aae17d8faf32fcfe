#include "ltl2cbf/emit/plan_json.hpp"

#include <charconv>
#include <cmath>
#include <ostream>

#include "ltl2cbf/automata/hoa.hpp"

namespace ltl2cbf::emit {
namespace {

using mission::Mission;
using mission::Region;
using plan::Cube;

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip
  return std::string(buf, r.ptr);
}

std::string str(const std::string& s) { return automata::quoted(s); }

std::string names(const Mission& m, std::uint64_t bits) {
  std::string out = "[";
  bool first = true;
  for (std::size_t i = 0; i < m.propositions.size(); ++i)
    if (bits >> i & 1) {
      out += (first ? "" : ", ") + str(m.propositions[i].name);
      first = false;
    }
  return out + "]";
}

std::string letter(const Mission& m, Cube c) {
  return "{\"true\": " + names(m, c.pos) + ", \"false\": " + names(m, c.neg) + "}";
}

/// Upper bound M of h over the region (Theorem 1 needs bounded goal functions).
double max_value(const Mission& m, const Region& r) {
  if (r.shape == Region::Shape::Circle || r.shape == Region::Shape::Ellipse) return 1.0;
  // Concave piecewise-affine h: sample the workspace (a bound within a grid step).
  const auto& w = m.workspace;
  double best = -1e300;
  constexpr int kGrid = 100;
  for (int i = 0; i <= kGrid; ++i)
    for (int j = 0; j <= kGrid; ++j)
      best = std::max(best, r.value({w.xmin + (w.xmax - w.xmin) * i / kGrid, w.ymin + (w.ymax - w.ymin) * j / kGrid}));
  return best;
}

/// Minimum of a concave h over the workspace box: at a corner.
double min_value(const Mission& m, const Region& r) {
  const auto& w = m.workspace;
  double lo = 1e300;
  for (mission::Vec2 c : {mission::Vec2{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmin, w.ymax}, {w.xmax, w.ymax}})
    lo = std::min(lo, r.value(c));
  return lo;
}

void function(std::ostream& out, const Mission& m, std::size_t i, bool positive, bool goal) {
  const auto& p = m.propositions[i];
  out << "{\"proposition\": " << str(p.name) << ", \"sense\": " << (positive ? "\"true\"" : "\"false\"");
  if (p.is_region()) {
    const Region& r = m.regions[static_cast<std::size_t>(p.region)];
    out << ", \"agent\": " << str(m.agents[static_cast<std::size_t>(p.agent)].name) << ", \"region\": " << str(r.name);
    // h as used in the QP: h_r for "true", −h_r − ε for "false" (Remark 2).
    out << ", \"h\": " << (positive ? "\"h_" + r.name + "\"" : "\"-h_" + r.name + " - epsilon\"");
    if (goal) {
      // M (the bound Theorem 1 needs) and Proposition 1's time for this
      // function alone, from its worst value in the workspace.
      const double worst = positive ? min_value(m, r) : -max_value(m, r) - m.params.epsilon;
      const double rho = m.params.rho;
      out << ", \"bound\": " << num(positive ? max_value(m, r) : -min_value(m, r) - m.params.epsilon)
          << ", \"time_bound_alone\": "
          << num(worst >= 0 ? 0.0 : std::pow(-worst, 1 - rho) / (m.params.gamma * (1 - rho)));
    }
  } else {
    out << ", \"constraint\": " << str(p.name);
    out << ", \"h\": " << (positive ? "\"h_" + p.name + "\"" : "\"-h_" + p.name + " - epsilon\"");
  }
  out << "}";
}

void functions(std::ostream& out, const Mission& m, Cube c, bool goal) {
  out << "[";
  bool first = true;
  for (std::size_t i = 0; i < m.propositions.size(); ++i)
    for (bool positive : {true, false})
      if (((positive ? c.pos : c.neg) >> i) & 1) {
        out << (first ? "" : ", ");
        first = false;
        function(out, m, i, positive, goal);
      }
  out << "]";
}

void problem(std::ostream& out, const Mission& m, const plan::ReachProblem& p, const char* indent) {
  const TimeBounds b = worst_case_bounds(m, p);
  out << indent << "{\"from\": " << letter(m, p.from) << ", \"to\": " << letter(m, p.to) << ",\n";
  out << indent << " \"goal\": ";
  functions(out, m, p.goal, true);
  out << ",\n" << indent << " \"safe\": ";
  functions(out, m, p.safe, false);
  out << ",\n" << indent << " \"gamma\": " << num(m.params.gamma) << ", \"rho\": " << num(m.params.rho)
      << ", \"epsilon\": " << num(m.params.epsilon) << ", \"alpha\": " << num(m.params.alpha)
      << ", \"time_bound\": {\"composite\": " << num(b.composite) << ", \"invariance\": " << num(b.invariance) << "}}";
}

void region_json(std::ostream& out, const Region& r) {
  static const char* shapes[] = {"circle", "ellipse", "box", "polygon", "halfplane"};
  out << "{\"name\": " << str(r.name) << ", \"shape\": \"" << shapes[static_cast<int>(r.shape)] << "\"";
  switch (r.shape) {
    case Region::Shape::Circle:
      out << ", \"center\": [" << num(r.center.x) << ", " << num(r.center.y) << "], \"radius\": " << num(r.radius);
      [[fallthrough]];
    case Region::Shape::Ellipse:
      if (r.shape == Region::Shape::Ellipse)
        out << ", \"center\": [" << num(r.center.x) << ", " << num(r.center.y) << "]";
      out << ", \"P\": [[" << num(r.P[0]) << ", " << num(r.P[1]) << "], [" << num(r.P[2]) << ", " << num(r.P[3]) << "]]";
      out << ", \"h\": \"1 - (p - center)' P (p - center)\"";
      break;
    case Region::Shape::Box:
    case Region::Shape::Polygon:
      out << ", \"vertices\": [";
      for (std::size_t i = 0; i < r.vertices.size(); ++i)
        out << (i ? ", " : "") << "[" << num(r.vertices[i].x) << ", " << num(r.vertices[i].y) << "]";
      out << "], \"h\": \"min over edges of the signed distance, positive inside\"";
      break;
    case Region::Shape::HalfPlane:
      out << ", \"normal\": [" << num(r.normal.x) << ", " << num(r.normal.y) << "], \"offset\": " << num(r.offset)
          << ", \"h\": \"offset - normal . p\"";
      break;
  }
  out << "}";
}

}  // namespace

TimeBounds worst_case_bounds(const Mission& m, const plan::ReachProblem& p) {
  TimeBounds b;
  const double g = m.params.gamma, rho = m.params.rho, a = m.params.alpha;
  double sum_max = 0, sum_min = 0;
  for (std::size_t i = 0; i < m.propositions.size(); ++i) {
    const auto& prop = m.propositions[i];
    const bool in_goal = ((p.goal.pos | p.goal.neg) >> i) & 1;
    if (!in_goal) continue;
    if (prop.is_region()) {
      const Region& r = m.regions[static_cast<std::size_t>(prop.region)];
      if (p.goal.pos >> i & 1) {
        sum_max += a * max_value(m, r);
        sum_min += a * min_value(m, r);
      } else {
        // −h − ε is bounded by −min h − ε; it starts at worst at −max h − ε.
        sum_max += a * (-min_value(m, r) - m.params.epsilon);
        sum_min += a * (-max_value(m, r) - m.params.epsilon);
      }
    }
  }
  b.composite = (sum_max - sum_min) / g;
  // Invariance rows start satisfied (the previous step ended inside Σ): their
  // Proposition 1 bound is 0; a violated start is reported by the simulator.
  b.invariance = 0;
  (void)rho;
  return b;
}

void write_plan_json(std::ostream& out, const Mission& m, const plan::Plan& plan) {
  out << "{\n  \"schema\": \"ltl2cbf-plan\",\n  \"version\": 1,\n";
  out << "  \"mission\": {\n    \"name\": " << str(m.name) << ",\n";
  const auto& w = m.workspace;
  out << "    \"workspace\": {\"x\": [" << num(w.xmin) << ", " << num(w.xmax) << "], \"y\": [" << num(w.ymin) << ", "
      << num(w.ymax) << "]},\n";
  out << "    \"parameters\": {\"gamma\": " << num(m.params.gamma) << ", \"rho\": " << num(m.params.rho)
      << ", \"epsilon\": " << num(m.params.epsilon) << ", \"alpha\": " << num(m.params.alpha)
      << ", \"dt\": " << num(m.params.dt) << "},\n";
  out << "    \"agents\": [\n";
  for (std::size_t i = 0; i < m.agents.size(); ++i) {
    const auto& a = m.agents[i];
    out << "      {\"name\": " << str(a.name) << ", \"dynamics\": \""
        << (a.dynamics == mission::Dynamics::Unicycle ? "unicycle" : "single_integrator") << "\", \"start\": ["
        << num(a.start.x) << ", " << num(a.start.y) << "]";
    if (a.dynamics == mission::Dynamics::Unicycle)
      out << ", \"heading\": " << num(a.heading) << ", \"projection_distance\": " << num(a.projection_distance);
    if (a.max_speed) out << ", \"max_speed\": " << num(*a.max_speed);
    out << "}" << (i + 1 < m.agents.size() ? "," : "") << "\n";
  }
  out << "    ],\n    \"regions\": [\n";
  for (std::size_t i = 0; i < m.regions.size(); ++i) {
    out << "      ";
    region_json(out, m.regions[i]);
    out << (i + 1 < m.regions.size() ? "," : "") << "\n";
  }
  out << "    ],\n    \"constraints\": [\n";
  std::vector<std::string> vars;
  for (const auto& a : m.agents) {
    vars.push_back(a.name + ".x");
    vars.push_back(a.name + ".y");
  }
  for (std::size_t i = 0; i < m.constraints.size(); ++i) {
    const auto& c = m.constraints[i];
    out << "      {\"name\": " << str(c.name) << ", \"h\": " << str(c.h.to_string(vars)) << ", \"gradient\": {";
    bool first = true;
    for (std::size_t v = 0; v < vars.size(); ++v) {
      if (!c.h.depends_on(static_cast<int>(v))) continue;
      out << (first ? "" : ", ") << str(vars[v]) << ": " << str(c.h.derivative(static_cast<int>(v)).to_string(vars));
      first = false;
    }
    out << "}}" << (i + 1 < m.constraints.size() ? "," : "") << "\n";
  }
  out << "    ]\n  },\n";
  out << "  \"formula\": " << str(m.formula_text) << ",\n";
  out << "  \"propositions\": [";
  for (std::size_t i = 0; i < m.propositions.size(); ++i) out << (i ? ", " : "") << str(m.propositions[i].name);
  out << "],\n";
  out << "  \"automaton\": {\"states\": " << plan.automaton_states << ", \"edges\": " << plan.automaton_edges
      << ", \"pruned_edges\": " << plan.pruned_edges << "},\n";
  out << "  \"initial_letter\": " << letter(m, plan.initial_letter) << ",\n";
  out << "  \"lasso\": {\n    \"prefix\": [";
  for (std::size_t i = 0; i < plan.prefix.size(); ++i) out << (i ? ",\n               " : "") << letter(m, plan.prefix[i]);
  out << "],\n    \"cycle\": [";
  for (std::size_t i = 0; i < plan.cycle.size(); ++i) out << (i ? ",\n              " : "") << letter(m, plan.cycle[i]);
  out << "]\n  },\n";
  out << "  \"estimated_travel\": " << num(plan.cost) << ",\n";
  out << "  \"lassos_rejected\": " << plan.lassos_rejected << ",\n";
  out << "  \"problems\": {\n    \"prefix\": [";
  for (std::size_t i = 0; i < plan.prefix_problems.size(); ++i) {
    out << (i ? ",\n" : "\n");
    problem(out, m, plan.prefix_problems[i], "      ");
  }
  out << (plan.prefix_problems.empty() ? "" : "\n    ") << "],\n    \"cycle\": [";
  for (std::size_t i = 0; i < plan.cycle_problems.size(); ++i) {
    out << (i ? ",\n" : "\n");
    problem(out, m, plan.cycle_problems[i], "      ");
  }
  out << "\n    ]\n  }\n}\n";
}

}  // namespace ltl2cbf::emit
