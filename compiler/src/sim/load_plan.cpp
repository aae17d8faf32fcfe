#include "ltl2cbf/sim/load_plan.hpp"

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <sstream>

#include "ltl2cbf/mission/resolve.hpp"

namespace ltl2cbf::sim {
namespace {

using boost::property_tree::ptree;

std::string pair_text(const ptree& list) {
  std::string out = "(";
  for (const auto& [k, v] : list) out += (out.size() > 1 ? ", " : "") + v.data();
  return out + ")";
}

std::vector<std::string> values(const ptree& list) {
  std::vector<std::string> out;
  for (const auto& [k, v] : list) out.push_back(v.data());
  return out;
}

std::string mission_text(const ptree& m, const std::string& formula) {
  std::ostringstream s;
  s << "# Rebuilt by ltl2cbf from a plan.json\n";
  const auto wx = values(m.get_child("workspace.x")), wy = values(m.get_child("workspace.y"));
  s << "workspace [" << wx.at(0) << ", " << wx.at(1) << "] x [" << wy.at(0) << ", " << wy.at(1) << "]\n";
  for (const char* p : {"gamma", "rho", "epsilon", "alpha", "dt"})
    s << "param " << p << " = " << m.get<std::string>(std::string("parameters.") + p) << "\n";
  for (const auto& [k, a] : m.get_child("agents")) {
    const std::string dyn = a.get<std::string>("dynamics");
    s << "agent " << a.get<std::string>("name") << " " << dyn << " at " << pair_text(a.get_child("start"));
    if (dyn == "unicycle")
      s << " heading " << a.get<std::string>("heading") << " projection " << a.get<std::string>("projection_distance");
    if (auto v = a.get_optional<std::string>("max_speed")) s << " speed " << *v;
    s << "\n";
  }
  for (const auto& [k, r] : m.get_child("regions")) {
    const std::string shape = r.get<std::string>("shape"), name = r.get<std::string>("name");
    // A box's four vertices read back as a polygon: the same region.
    s << "region " << name << " " << (shape == "box" ? "polygon" : shape);
    if (shape == "circle") {
      s << " center " << pair_text(r.get_child("center")) << " radius " << r.get<std::string>("radius");
    } else if (shape == "ellipse") {
      std::vector<std::string> rows;
      for (const auto& [kk, row] : r.get_child("P")) rows.push_back("[" + values(row).at(0) + ", " + values(row).at(1) + "]");
      s << " center " << pair_text(r.get_child("center")) << " matrix [" << rows.at(0) << ", " << rows.at(1) << "]";
    } else if (shape == "box" || shape == "polygon") {
      s << " vertices";
      for (const auto& [kk, v] : r.get_child("vertices")) s << " " << pair_text(v);
    } else if (shape == "halfplane") {
      s << " normal " << pair_text(r.get_child("normal")) << " offset " << r.get<std::string>("offset");
    }
    s << "\n";
  }
  for (const auto& [k, c] : m.get_child("constraints"))
    s << "constraint " << c.get<std::string>("name") << ": " << c.get<std::string>("h") << " >= 0\n";
  s << "spec: " << formula << "\n";
  return s.str();
}

plan::Cube letter(const ptree& l, const std::vector<std::string>& props) {
  plan::Cube c;
  auto bit = [&](const std::string& name) -> std::uint64_t {
    for (std::size_t i = 0; i < props.size(); ++i)
      if (props[i] == name) return std::uint64_t{1} << i;
    throw std::runtime_error("unknown proposition '" + name + "'");
  };
  for (const auto& [k, v] : l.get_child("true")) c.pos |= bit(v.data());
  for (const auto& [k, v] : l.get_child("false")) c.neg |= bit(v.data());
  return c;
}

plan::Cube functions(const ptree& list, const std::vector<std::string>& props) {
  ptree as_letter;
  ptree t, f;
  for (const auto& [k, fn] : list) {
    ptree name;
    name.put("", fn.get<std::string>("proposition"));
    (fn.get<std::string>("sense") == "true" ? t : f).push_back({"", name});
  }
  as_letter.add_child("true", t);
  as_letter.add_child("false", f);
  return letter(as_letter, props);
}

}  // namespace

std::optional<LoadedPlan> load_plan_json(ltl::FormulaFactory& factory, const std::string& name,
                                         const std::string& json_text, Diagnostics& d) {
  ptree root;
  try {
    std::istringstream in(json_text);
    boost::property_tree::read_json(in, root);
  } catch (const std::exception& e) {
    d.error(nullptr, {}, "cannot read '" + name + "' as JSON: " + e.what());
    return std::nullopt;
  }
  try {
    if (root.get<std::string>("schema", "") != "ltl2cbf-plan" || root.get<std::string>("version", "") != "1") {
      d.error(nullptr, {}, "'" + name + "' is not an ltl2cbf plan of schema version 1");
      return std::nullopt;
    }
    LoadedPlan out;
    out.mission_text = std::make_unique<SourceBuffer>(name + " (mission)", mission_text(root.get_child("mission"),
                                                                                    root.get<std::string>("formula")));
    auto m = mission::parse_mission(factory, *out.mission_text, d);
    if (!m) return std::nullopt;
    m->name = root.get<std::string>("mission.name");
    const auto props = values(root.get_child("propositions"));
    std::vector<std::string> resolved;
    for (const auto& p : m->propositions) resolved.push_back(p.name);
    if (props != resolved) {
      d.error(nullptr, {}, "'" + name + "': its propositions do not match its formula's");
      return std::nullopt;
    }
    plan::Plan& p = out.plan;
    p.automaton_states = root.get<std::size_t>("automaton.states");
    p.automaton_edges = root.get<std::size_t>("automaton.edges");
    p.pruned_edges = root.get<std::size_t>("automaton.pruned_edges");
    p.initial_letter = letter(root.get_child("initial_letter"), props);
    for (const auto& [k, l] : root.get_child("lasso.prefix")) p.prefix.push_back(letter(l, props));
    for (const auto& [k, l] : root.get_child("lasso.cycle")) p.cycle.push_back(letter(l, props));
    for (const char* part : {"prefix", "cycle"})
      for (const auto& [k, pr] : root.get_child(std::string("problems.") + part)) {
        plan::ReachProblem r;
        r.from = letter(pr.get_child("from"), props);
        r.to = letter(pr.get_child("to"), props);
        r.goal = functions(pr.get_child("goal"), props);
        r.safe = functions(pr.get_child("safe"), props);
        (std::string(part) == "prefix" ? p.prefix_problems : p.cycle_problems).push_back(r);
      }
    if (p.cycle_problems.empty()) {
      d.error(nullptr, {}, "'" + name + "' has no cycle problems");
      return std::nullopt;
    }
    p.cost = root.get<double>("estimated_travel", 0);
    p.lassos_rejected = root.get<int>("lassos_rejected", 0);
    out.mission = std::move(*m);
    return out;
  } catch (const std::exception& e) {
    d.error(nullptr, {}, "'" + name + "' is not a valid plan: " + e.what());
    return std::nullopt;
  }
}

}  // namespace ltl2cbf::sim
