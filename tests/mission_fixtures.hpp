// Test helper: parse a mission from text, failing the test on diagnostics.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>

#include "ltl2cbf/mission/resolve.hpp"
#include "ltl2cbf/plan/plan.hpp"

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

/// A spec of specs/, parsed and planned; the test fails when either fails.
struct CompiledSpec {
  LoadedMission m;
  std::optional<plan::Plan> plan;
};

/// A mission given as text, parsed and planned; the test fails when either fails.
inline CompiledSpec compile_mission_text(const std::string& name, const std::string& text) {
  CompiledSpec c{load_mission_text(name, text), std::nullopt};
  EXPECT_TRUE(c.m.mission) << c.m.errors;
  if (!c.m.mission) return c;
  Diagnostics d;
  c.plan = plan::build_plan(*c.m.factory, *c.m.mission, *c.m.source, d);
  EXPECT_TRUE(c.plan) << format_diagnostics(d);
  return c;
}

inline CompiledSpec compile_spec(const std::string& file) {
  return compile_mission_text(file, read_file(std::string(LTL2CBF_SPECS) + "/" + file));
}

}  // namespace ltl2cbf::testing
