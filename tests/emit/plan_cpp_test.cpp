#include "ltl2cbf/emit/plan_cpp.hpp"

#include "ltl2cbf/emit/plan_c.hpp"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/plan/plan_file.hpp"
#include "mission_fixtures.hpp"

extern "C" double ltl2cbf_paper_value(unsigned i, const double* x);
extern "C" void ltl2cbf_paper_gradient(unsigned i, const double* x, double* g);
extern "C" unsigned ltl2cbf_paper_num_problems();
extern "C" unsigned ltl2cbf_paper_goal(unsigned j, unsigned k);
extern "C" unsigned ltl2cbf_paper_goal_count(unsigned j);

namespace ltl2cbf::emit {
namespace {

using Compiled = testing::CompiledSpec;
Compiled compile(const std::string& spec) { return testing::compile_spec(spec); }

// generated/paper/ is what `ltl2cbf compile specs/paper.ltl -o generated/paper/plan.json
// --emit-cpp generated/paper` writes today, byte for byte; generated/paper_float/ the same
// with `--scalar float` (the firmware's single-precision build).
TEST(Generated, PaperIsUpToDate) {
  Compiled c = compile("paper.ltl");
  for (const CScalar scalar : {CScalar::kDouble, CScalar::kFloat}) {
    const bool single = scalar == CScalar::kFloat;
    const std::string name = single ? "paper_float" : "paper";
    const std::string dir = std::string(LTL2CBF_SPECS) + "/../generated/" + name + "/";
    auto files = emit_cpp(*c.m.mission, *c.plan, "specs/paper.ltl");
    for (auto& file : emit_c_interface(*c.m.mission, "specs/paper.ltl", scalar)) files.push_back(std::move(file));
    ASSERT_EQ(files.size(), 4u);
    for (const auto& file : files)
      EXPECT_EQ(testing::read_file(dir + file.name), file.text)
          << file.name << " is out of date: run build/ltl2cbf compile specs/paper.ltl -o generated/" << name
          << "/plan.json --emit-cpp generated/" << name << (single ? " --scalar float" : "");
    EXPECT_EQ(testing::read_file(dir + "plan.json"), plan::write_plan_json(*c.m.mission, *c.plan))
        << "plan.json is out of date";
  }
}

TEST(Generated, PaperFunctionsMatchTheMission) {
  Compiled c = compile("paper.ltl");
  const auto& m = *c.m.mission;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(-1.6, 1.6), uy(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<double> x{ux(rng), uy(rng), ux(rng), uy(rng)};
    for (unsigned i = 0; i < m.propositions.size(); ++i) {
      EXPECT_NEAR(ltl2cbf_paper_value(i, x.data()), barrier::proposition_value(m, i, x), 1e-12);
      double g[4];
      ltl2cbf_paper_gradient(i, x.data(), g);
      for (int k = 0; k < 4; ++k) {
        std::vector<double> xp = x, xm = x;
        xp[static_cast<std::size_t>(k)] += 1e-6;
        xm[static_cast<std::size_t>(k)] -= 1e-6;
        EXPECT_NEAR(g[k], (barrier::proposition_value(m, i, xp) - barrier::proposition_value(m, i, xm)) / 2e-6, 1e-5)
            << "proposition " << i << " d/dx" << k;
      }
    }
  }
  // The tables agree with the plan.
  ASSERT_EQ(ltl2cbf_paper_num_problems(), c.plan->prefix_problems.size() + c.plan->cycle_problems.size());
  ASSERT_EQ(ltl2cbf_paper_goal_count(0), 2u);
  EXPECT_EQ(m.propositions[ltl2cbf_paper_goal(0, 0)].name, "r1.A");
  EXPECT_EQ(m.propositions[ltl2cbf_paper_goal(0, 1)].name, "r2.B");
}

TEST(Generated, EveryShapeEmits) {
  Compiled c = compile("shapes.ltl");
  const auto files = emit_cpp(*c.m.mission, *c.plan, "specs/shapes.ltl");
  ASSERT_EQ(files.size(), 2u);
  // Data, and the runtime's one implementation over it (ltl2cbf_rt/region_barrier.hpp).
  EXPECT_NE(files[1].text.find("inline constexpr ltl2cbf::rt::Vertex<T> kVerticesTri[] = {"), std::string::npos);
  EXPECT_NE(files[1].text.find("return ltl2cbf::rt::polygon_value(kRegionTri<T>, p);"), std::string::npos);
  EXPECT_NE(
      files[1].text.find("inline T h_East(const T* p) { return ltl2cbf::rt::half_plane_value(kRegionEast<T>, p); }"),
      std::string::npos);
  EXPECT_EQ(files[1].text.find("std::sqrt"), std::string::npos);  // no barrier maths written out as text
  EXPECT_EQ(files[1].text.find("- -"), std::string::npos);
}

}  // namespace
}  // namespace ltl2cbf::emit
