#include "ltl2cbf/barrier/proposition_barrier.hpp"

#include <ostream>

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

void emit_constraint_cpp(std::ostream& out, const mission::Constraint& c, std::size_t dim, const std::string& n) {
  out << "/// Constraint " << c.name << ", over the stacked state x.\n";
  out << "inline double h_" << n << "(const double* x) { return " << c.h.to_cpp() << "; }\n";
  out << "inline void grad_h_" << n << "(const double* x, double* g) {\n  (void)x;\n";
  for (std::size_t v = 0; v < dim; ++v) out << "  g[" << v << "] = " << c.h.derivative(static_cast<int>(v)).to_cpp() << ";\n";
  out << "}\n\n";
}

}  // namespace ltl2cbf::barrier
