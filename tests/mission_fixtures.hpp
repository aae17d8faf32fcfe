// Test helper: parse a mission from text, failing the test on diagnostics.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/plan/build_plan.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf/resolve/resolve.hpp"

namespace ltl2cbf::testing {

struct LoadedMission {
  std::unique_ptr<ltl::FormulaFactory> factory = std::make_unique<ltl::FormulaFactory>();
  std::unique_ptr<SourceBuffer> source;
  std::optional<mission::Mission> mission;
  std::string errors;
};

inline LoadedMission load_mission_text(const std::string& name, const std::string& text) {
  LoadedMission m;
  m.source = std::make_unique<SourceBuffer>(name, text);
  Diagnostics d;
  m.mission = mission::parse_mission(*m.factory, *m.source, d);
  m.errors = format_diagnostics(d);
  return m;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline LoadedMission load_spec(const std::string& file) {
  return load_mission_text(file, read_file(std::string(LTL2CBF_SPECS) + "/" + file));
}

/// A spec of specs/, compiled through the driver API; the test fails when compilation fails.
struct CompiledSpec {
  LoadedMission m;
  std::optional<plan::Plan> plan;
  std::vector<automata::BuchiAutomaton> automata;  ///< the formula's (one per independent part)
  std::vector<plan::PlanSearch> searches;
};

/// A mission given as text, compiled through the driver; the test fails when that fails.
inline CompiledSpec compile_mission_text(const std::string& name, const std::string& text) {
  driver::Compilation c = driver::compile_mission_text(name, text);
  EXPECT_TRUE(c.ok()) << format_diagnostics(c.diagnostics);
  CompiledSpec out;
  out.m.errors = format_diagnostics(c.diagnostics);
  out.m.factory = std::move(c.factory);
  out.m.source = std::move(c.source);
  out.m.mission = std::move(c.mission);
  out.plan = std::move(c.plan);
  out.automata = std::move(c.automata);
  out.searches = std::move(c.searches);
  return out;
}

inline CompiledSpec compile_spec(const std::string& file) {
  return compile_mission_text(file, read_file(std::string(LTL2CBF_SPECS) + "/" + file));
}

/// The formula of a parsed mission and its negation, translated.
inline std::optional<automata::BuchiAutomaton> translate_mission(LoadedMission& m, bool negate = false) {
  std::vector<std::string> names;
  for (const auto& p : m.mission->propositions) names.push_back(p.name);
  Diagnostics d;
  auto f = negate ? m.factory->not_(m.mission->formula) : m.mission->formula;
  auto a = automata::translate(*m.factory, f, names, d);
  EXPECT_TRUE(a) << format_diagnostics(d);
  return a;
}

}  // namespace ltl2cbf::testing
