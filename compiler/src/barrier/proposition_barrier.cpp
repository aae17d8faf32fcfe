#include "ltl2cbf/barrier/proposition_barrier.hpp"

#include <boost/numeric/interval.hpp>
#include <cmath>
#include <limits>
#include <ostream>
#include <set>

#include "ltl2cbf/barrier/state_layout.hpp"

namespace ltl2cbf::barrier {

std::vector<double> start_state(const mission::Mission& m) {
  std::vector<double> x(state_dim(m.agents.size()));
  for (std::size_t a = 0; a < m.agents.size(); ++a) {
    x[coordinate_index(a, 0)] = m.agents[a].start.x;
    x[coordinate_index(a, 1)] = m.agents[a].start.y;
  }
  return x;
}

double proposition_value(const mission::Mission& m, std::size_t i, std::span<const double> x) {
  const mission::Proposition& p = m.propositions[i];
  if (p.is_region()) {
    const std::size_t o = agent_offset(static_cast<std::size_t>(p.agent));
    return value(m.regions[static_cast<std::size_t>(p.region)], {x[o], x[o + 1]});
  }
  return m.constraints[static_cast<std::size_t>(p.constraint)].h.evaluate(x);
}

void proposition_gradient(const mission::Mission& m, std::size_t i, std::span<const double> x, std::span<double> g) {
  for (double& v : g) v = 0;
  const mission::Proposition& p = m.propositions[i];
  if (p.is_region()) {
    const std::size_t o = agent_offset(static_cast<std::size_t>(p.agent));
    const Vec2 d = gradient(m.regions[static_cast<std::size_t>(p.region)], {x[o], x[o + 1]});
    g[o] = d.x;
    g[o + 1] = d.y;
    return;
  }
  const auto& h = m.constraints[static_cast<std::size_t>(p.constraint)].h;
  for (std::size_t k = 0; k < g.size(); ++k)
    if (h.depends_on(static_cast<int>(k))) g[k] = h.derivative(static_cast<int>(k)).evaluate(x);
}

double visit_level(const mission::Mission& m, const mission::Region& region) {
  return level_at_depth(region, m.params.visit_margin);
}

double avoid_level(const mission::Mission& m, const mission::Agent& agent, const mission::Region& region) {
  return level_at_depth(region, -agent.clearance_radius()) - m.params.epsilon;
}

double planning_visit_level(const mission::Mission& m, const mission::Agent& agent, const mission::Region& region) {
  return level_at_depth(region, m.params.visit_margin + agent.uncertainty_margin);
}

double planning_avoid_level(const mission::Mission& m, const mission::Agent& agent, const mission::Region& region) {
  return level_at_depth(region, -agent.planning_radius()) - m.params.epsilon;
}

double largest_uncertainty_margin(const mission::Mission& m) {
  double most = 0;
  for (const auto& a : m.agents) most = std::max(most, a.uncertainty_margin);
  return most;
}

double visit_level(const mission::Mission& m, std::size_t i) {
  const mission::Proposition& p = m.propositions[i];
  if (!p.is_region()) return kConstraintVisitLevel;
  return visit_level(m, m.regions[static_cast<std::size_t>(p.region)]);
}

double avoid_level(const mission::Mission& m, std::size_t i) {
  const mission::Proposition& p = m.propositions[i];
  if (!p.is_region()) return -m.params.epsilon;
  return avoid_level(m, m.agents[static_cast<std::size_t>(p.agent)], m.regions[static_cast<std::size_t>(p.region)]);
}

namespace {

namespace bi = boost::numeric::interval_lib;
using Interval =
    boost::numeric::interval<double,
                             bi::policies<bi::save_state<bi::rounded_transc_std<double>>, bi::checking_base<double>>>;

/// An enclosure of e over the box `box` (one interval per variable).
Interval enclose(const mission::Expression& e, const std::vector<Interval>& box) {
  using Op = mission::Expression::Op;
  const double inf = std::numeric_limits<double>::infinity();
  const Interval whole(-inf, inf);
  switch (e.op) {
    case Op::Constant: return Interval(e.value);
    case Op::Variable: return box[static_cast<std::size_t>(e.variable)];
    case Op::Negate: return -enclose(e.args[0], box);
    case Op::Add: return enclose(e.args[0], box) + enclose(e.args[1], box);
    case Op::Subtract: return enclose(e.args[0], box) - enclose(e.args[1], box);
    case Op::Multiply: return enclose(e.args[0], box) * enclose(e.args[1], box);
    case Op::Divide: {
      const Interval b = enclose(e.args[1], box);
      if (boost::numeric::zero_in(b)) return whole;
      return enclose(e.args[0], box) / b;
    }
    case Op::Power: {
      const Interval a = enclose(e.args[0], box);
      const double c = e.args[1].value;
      if (c == std::floor(c) && std::abs(c) <= 64) {
        if (c < 0 && boost::numeric::zero_in(a)) return whole;
        return boost::numeric::pow(a, static_cast<int>(c));
      }
      if (!(a.lower() > 0)) return whole;  // a^c for non-integer c needs a > 0
      return boost::numeric::exp(Interval(c) * boost::numeric::log(a));
    }
    case Op::Sqrt: {
      const Interval a = enclose(e.args[0], box);
      if (!(a.upper() >= 0)) return whole;
      return boost::numeric::sqrt(Interval(std::max(0.0, a.lower()), a.upper()));
    }
  }
  return whole;
}

}  // namespace

Range constraint_range(const mission::Constraint& c,
                       const std::vector<std::pair<mission::Vec2, mission::Vec2>>& boxes) {
  std::vector<Interval> box;
  for (const auto& [lo, hi] : boxes) {
    box.emplace_back(lo.x, hi.x);
    box.emplace_back(lo.y, hi.y);
  }
  const Interval r = enclose(c.h, box);
  return {r.lower(), r.upper()};
}

Curvature constraint_curvature(const mission::Mission& m, const mission::Constraint& c) {
  const std::size_t dim = state_dim(m.agents.size());
  std::vector<Interval> box(dim);
  std::set<std::size_t> agents;
  std::vector<int> used;
  for (std::size_t v = 0; v < dim; ++v) {
    const bool x_axis = v % 2 == 0;
    box[v] = x_axis ? Interval(m.workspace.xmin, m.workspace.xmax) : Interval(m.workspace.ymin, m.workspace.ymax);
    if (c.h.depends_on(static_cast<int>(v))) {
      used.push_back(static_cast<int>(v));
      agents.insert(v / 2);
    }
  }
  Curvature out;
  out.agents = agents.size();
  double sum = 0;
  for (int v : used) {
    const mission::Expression dv = c.h.derivative(v);
    for (int w : used) {
      const Interval hvw = enclose(dv.derivative(w), box);
      const double bound = std::max(std::abs(hvw.lower()), std::abs(hvw.upper()));
      if (!std::isfinite(bound)) {
        out.hessian = std::numeric_limits<double>::infinity();
        return out;
      }
      sum += bound * bound;
    }
  }
  out.hessian = std::sqrt(sum);
  return out;
}

double sampled_margin(const mission::Mission& m, std::size_t i, bool inside, std::span<const double> x, double reach) {
  const mission::Proposition& p = m.propositions[i];
  if (!p.is_region())
    return constraint_curvature(m, m.constraints[static_cast<std::size_t>(p.constraint)]).margin(reach);
  const std::size_t o = agent_offset(static_cast<std::size_t>(p.agent));
  return barrier::sampled_margin(m.regions[static_cast<std::size_t>(p.region)], inside, {x[o], x[o + 1]}, reach);
}

void emit_constraint_cpp(std::ostream& out, const mission::Constraint& c, std::size_t dim, const std::string& n) {
  out << "/// Constraint " << c.name << ", over the stacked state x.\n";
  out << "template <class T>\ninline T h_" << n << "(const T* x) { return " << c.h.to_cpp() << "; }\n";
  out << "template <class T>\ninline void grad_h_" << n << "(const T* x, T* g) {\n  (void)x;\n";
  for (std::size_t v = 0; v < dim; ++v)
    out << "  g[" << v << "] = " << c.h.derivative(static_cast<int>(v)).to_cpp() << ";\n";
  out << "}\n\n";
}

}  // namespace ltl2cbf::barrier
