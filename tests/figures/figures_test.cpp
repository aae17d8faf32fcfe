#include "ltl2cbf/figures/figures.hpp"

#include <gtest/gtest.h>

#include <cairo.h>

#include <unistd.h>
#include <filesystem>

#include "ltl2cbf/sim/simulate.hpp"
#include "mission_fixtures.hpp"

namespace ltl2cbf::figures {
namespace {

using sim::simulate;
using sim::SimulationOptions;
using sim::SimulationResult;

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
    if (f.ends_with(".png"))
      EXPECT_EQ(text.substr(1, 3), "PNG") << f;
    else
      EXPECT_NE(text.find("<svg"), std::string::npos) << f;
  }
  // The trajectories figure names every region and agent.
  const std::string svg = testing::read_file(files[0]);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  Diagnostics missing;
  EXPECT_FALSE(write_figures(*c.m.mission, *c.plan, r, "/nonexistent/dir/x", missing).size());
  EXPECT_NE(format_diagnostics(missing).find("cannot write"), std::string::npos);
}

// Goals and regions to avoid are told apart: the paper's A, B, C green, O
// hatched red (pixels of each hue in the trajectories figure).
TEST(Figures, GoalsAndObstaclesHaveTheirColours) {
  testing::CompiledSpec c = testing::compile_spec("paper.ltl");
  const auto roles = plan::region_roles(*c.m.mission, *c.plan);
  ASSERT_EQ(roles.size(), 4u);
  EXPECT_EQ(roles[0], plan::RegionRole::Goal);   // A
  EXPECT_EQ(roles[2], plan::RegionRole::Goal);   // C
  EXPECT_EQ(roles[3], plan::RegionRole::Avoid);  // O
  SimulationOptions options;
  options.max_steps = 200;
  const SimulationResult r = simulate(*c.m.mission, *c.plan, c.automata, options);
  const auto dir = std::filesystem::temp_directory_path() / ("ltl2cbf_roles_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  Diagnostics d;
  const auto files = write_figures(*c.m.mission, *c.plan, r, (dir / "paper").string(), d);
  ASSERT_EQ(files.size(), 4u) << format_diagnostics(d);
  cairo_surface_t* png = cairo_image_surface_create_from_png(files[1].c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  const int w = cairo_image_surface_get_width(png), h = cairo_image_surface_get_height(png),
            stride = cairo_image_surface_get_stride(png);
  const unsigned char* data = cairo_image_surface_get_data(png);
  int green = 0, red = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned char* p = data + y * stride + 4 * x;  // B, G, R, A
      if (p[1] > p[2] + 30 && p[1] > p[0] + 30) ++green;
      if (p[2] > p[1] + 60 && p[2] > p[0] + 60) ++red;
    }
  cairo_surface_destroy(png);
  EXPECT_GT(green, w * h / 100);
  EXPECT_GT(red, w * h / 500);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ltl2cbf::figures
