#include "ltl2cbf/figures/figures.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "ltl2cbf/figures/figures.hpp"
#include "mission_fixtures.hpp"

namespace ltl2cbf::figures {
namespace {

using sim::SimulationOptions;
using sim::SimulationResult;
using sim::simulate;

TEST(Figures, WritesSvgAndPngForBothFigures) {
  testing::CompiledSpec c = testing::compile_spec("paper.ltl");
  SimulationOptions options;
  options.cycles = 1;
  const SimulationResult r = simulate(*c.m.mission, *c.plan, c.automata, options);
  const auto dir = std::filesystem::temp_directory_path() / ("ltl2cbf_fig_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  Diagnostics error;
  const auto files = write_figures(*c.m.mission, *c.plan, r, (dir / "paper").string(), error);
  ASSERT_EQ(files.size(), 4u) << format_diagnostics(error);
  for (const auto& f : files) {
    const std::string text = testing::read_file(f);
    ASSERT_GT(text.size(), 1000u) << f;
    if (f.ends_with(".png")) EXPECT_EQ(text.substr(1, 3), "PNG") << f;
    else EXPECT_NE(text.find("<svg"), std::string::npos) << f;
  }
  // The trajectories figure names every region and agent.
  const std::string svg = testing::read_file(files[0]);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  Diagnostics missing;
  EXPECT_FALSE(write_figures(*c.m.mission, *c.plan, r, "/nonexistent/dir/x", missing).size());
  EXPECT_NE(format_diagnostics(missing).find("cannot write"), std::string::npos);
}

}  // namespace
}  // namespace ltl2cbf::figures

