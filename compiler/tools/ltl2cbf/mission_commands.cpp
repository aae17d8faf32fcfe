// ltl2cbf check / compile / inspect: thin drivers over mission::parse_mission,
// plan::build_plan and emit::write_plan_json.
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "ltl2cbf/automata/hoa.hpp"
#include "ltl2cbf/emit/plan_cpp.hpp"
#include "ltl2cbf/emit/plan_json.hpp"
#include "ltl2cbf/mission/resolve.hpp"
#include "ltl2cbf/plan/plan.hpp"

namespace ltl2cbf::cli {
namespace {

int fail(const std::string& message) {
  std::cerr << "ltl2cbf: error: " << message << "\n";
  return 1;
}

std::optional<std::string> read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

struct Compiled {
  std::unique_ptr<SourceBuffer> source;
  std::optional<mission::Mission> mission;
  std::optional<plan::Plan> plan;
};

/// Parse, resolve and plan; diagnostics go to stderr.
bool compile_file(const std::string& path, ltl::FormulaFactory& factory, Compiled& out) {
  auto text = read(path);
  if (!text) {
    fail("cannot read '" + path + "'");
    return false;
  }
  out.source = std::make_unique<SourceBuffer>(path, std::move(*text));
  Diagnostics diagnostics;
  out.mission = mission::parse_mission(factory, *out.source, diagnostics);
  if (out.mission) out.plan = plan::build_plan(factory, *out.mission, *out.source, diagnostics);
  format_diagnostics(std::cerr, diagnostics);
  return out.plan.has_value() && !diagnostics.has_errors();
}

}  // namespace

int check_command(const std::vector<std::string>& args) {
  if (args.size() != 1) return fail("usage: ltl2cbf check MISSION.ltl");
  ltl::FormulaFactory factory;
  Compiled c;
  if (!compile_file(args[0], factory, c)) return 1;
  std::cout << args[0] << ": ok: " << c.plan->automaton_states << "-state automaton, a plan of "
            << c.plan->prefix_problems.size() << " + " << c.plan->cycle_problems.size() << " problems (cycle)\n";
  return 0;
}

int compile_command(const std::vector<std::string>& args) {
  std::string input, output, dot, cpp_dir;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if ((args[i] == "-o" || args[i] == "--dot" || args[i] == "--emit-cpp") && i + 1 < args.size()) {
      std::string& target = args[i] == "-o" ? output : args[i] == "--dot" ? dot : cpp_dir;
      target = args[++i];
    }
    else if (!args[i].empty() && args[i][0] == '-') return fail("unknown option '" + args[i] + "'");
    else if (input.empty()) input = args[i];
    else return fail("more than one mission file");
  }
  if (input.empty())
    return fail("usage: ltl2cbf compile MISSION.ltl [-o plan.json] [--emit-cpp DIR] [--dot automaton.dot]");
  ltl::FormulaFactory factory;
  Compiled c;
  if (!compile_file(input, factory, c)) return 1;
  std::ostringstream json;
  emit::write_plan_json(json, *c.mission, *c.plan);
  if (output.empty()) {
    std::cout << json.str();
  } else {
    std::ofstream f(output, std::ios::binary);
    if (!(f << json.str())) return fail("cannot write '" + output + "'");
  }
  if (!cpp_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(cpp_dir, ec);
    for (const auto& file : emit::emit_cpp(*c.mission, *c.plan, input)) {
      std::ofstream f(std::filesystem::path(cpp_dir) / file.name, std::ios::binary);
      if (!(f << file.text)) return fail("cannot write '" + cpp_dir + "/" + file.name + "'");
    }
  }
  if (!dot.empty()) {
    std::ofstream f(dot, std::ios::binary);
    automata::PrintOptions options;
    options.name = c.mission->formula_text;
    options.highlight = c.plan->lasso_edges;
    automata::print_dot(f, c.plan->automaton, options);
    if (!f) return fail("cannot write '" + dot + "'");
  }
  return 0;
}

namespace {

std::string letter_text(const boost::property_tree::ptree& letter) {
  std::string s;
  for (const auto& [k, v] : letter.get_child("true")) s += (s.empty() ? "" : " & ") + v.data();
  for (const auto& [k, v] : letter.get_child("false")) s += (s.empty() ? "!" : " & !") + v.data();
  return s.empty() ? "true" : s;
}

std::string functions_text(const boost::property_tree::ptree& list) {
  std::string s;
  for (const auto& [k, f] : list) {
    const bool positive = f.get<std::string>("sense") == "true";
    s += (s.empty() ? "" : ", ") + std::string(positive ? "" : "!") + f.get<std::string>("proposition");
  }
  return s.empty() ? "(none)" : s;
}

void problems_text(std::ostream& out, const boost::property_tree::ptree& list, const char* label, int& n) {
  for (const auto& [k, p] : list) {
    out << "  R" << ++n << " (" << label << ")\n";
    out << "    goal  Γ: " << functions_text(p.get_child("goal")) << "\n";
    out << "    safe  Σ: " << functions_text(p.get_child("safe")) << "\n";
    out << "    QP rows: 1 composite reach row over " << p.get_child("goal").size()
        << " goal function(s) (Theorem 1), " << p.get_child("safe").size() << " invariance row(s) (19)\n";
    char bound[32];
    std::snprintf(bound, sizeof bound, "%.4g", p.get<double>("time_bound.composite"));
    out << "    time bound (Theorem 1, worst start in the workspace): " << bound << " s\n";
  }
}

}  // namespace

int inspect_command(const std::vector<std::string>& args) {
  if (args.size() != 1) return fail("usage: ltl2cbf inspect plan.json");
  boost::property_tree::ptree plan;
  try {
    boost::property_tree::read_json(args[0], plan);
    if (plan.get<std::string>("schema") != "ltl2cbf-plan") return fail("'" + args[0] + "' is not an ltl2cbf plan");
    std::ostringstream out;  // printed only once the whole plan has been read
    out << "mission " << plan.get<std::string>("mission.name") << ": " << plan.get_child("mission.agents").size()
        << " agents, " << plan.get_child("mission.regions").size() << " regions, "
        << plan.get_child("mission.constraints").size() << " constraints\n";
    out << "formula  " << plan.get<std::string>("formula") << "\n";
    out << "automaton  " << plan.get<std::string>("automaton.states") << " states, "
        << plan.get<std::string>("automaton.edges") << " edges (" << plan.get<std::string>("automaton.pruned_edges")
        << " pruned as geometrically unrealizable)\n";
    out << "lasso  prefix:";
    for (const auto& [k, l] : plan.get_child("lasso.prefix")) out << "  {" << letter_text(l) << "}";
    out << "\n       cycle: ";
    for (const auto& [k, l] : plan.get_child("lasso.cycle")) out << "  {" << letter_text(l) << "}";
    out << "\nproblems (the cycle repeats forever):\n";
    int n = 0;
    problems_text(out, plan.get_child("problems.prefix"), "prefix", n);
    problems_text(out, plan.get_child("problems.cycle"), "cycle", n);
    std::cout << out.str();
  } catch (const std::exception& e) {
    return fail("cannot read plan '" + args[0] + "': " + e.what());
  }
  return 0;
}

}  // namespace ltl2cbf::cli
