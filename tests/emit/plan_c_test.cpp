#include "ltl2cbf/emit/plan_c.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "mission_fixtures.hpp"

namespace ltl2cbf::emit {
namespace {

TEST(CInterface, NamesFollowTheMissionAsACIdentifier) {
  // A file stem that is no C identifier: the same mangling as the C++ namespace.
  const auto c =
      testing::compile_mission_text("2-robots.ltl", testing::read_file(std::string(LTL2CBF_SPECS) + "/paper.ltl"));
  ASSERT_TRUE(c.m.mission);
  const auto files = emit_c_interface(*c.m.mission, "specs/2-robots.ltl");
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].name, "ltl2cbf_m_2_robots.h");
  EXPECT_EQ(files[1].name, "ltl2cbf_m_2_robots.cpp");
  const std::string& h = files[0].text;
  const std::string& cpp = files[1].text;
  EXPECT_NE(h.find("#ifndef LTL2CBF_M_2_ROBOTS_H"), std::string::npos);
  EXPECT_NE(h.find("#define LTL2CBF_M_2_ROBOTS_STATE_DIM 4"), std::string::npos);
  EXPECT_NE(h.find("#define LTL2CBF_M_2_ROBOTS_NUM_PROPOSITIONS 7"), std::string::npos);
  EXPECT_NE(cpp.find("using Plan = ltl2cbf::generated::m_2_robots::Plan;"), std::string::npos);
  EXPECT_NE(cpp.find("{\"r1.A\", \"r2.B\", \"r1.C\", \"r2.C\", \"link\", \"r1.O\", \"r2.O\"}"), std::string::npos);
  // Every function the implementation defines is declared by the header, and no other.
  // (Neither file calls these functions: each name followed by "(" is a declaration or a definition.)
  const std::regex defined(R"((ltl2cbf_m_2_robots_[a-z_]+)\()");
  std::set<std::string> in_cpp, in_h;
  for (std::sregex_iterator it(cpp.begin(), cpp.end(), defined), end; it != end; ++it) in_cpp.insert((*it)[1]);
  for (std::sregex_iterator it(h.begin(), h.end(), defined), end; it != end; ++it) in_h.insert((*it)[1]);
  EXPECT_EQ(in_cpp.size(), 11u);
  EXPECT_EQ(in_cpp, in_h);
  // C only in the header: no C++ outside the extern "C" guard, no C++ headers.
  EXPECT_EQ(h.find("#include <c"), std::string::npos);
  EXPECT_EQ(h.find("namespace"), std::string::npos);
}

TEST(CInterface, NamesWithQuotesAreEscaped) {
  mission::Mission m;
  m.name = "q";
  m.propositions.push_back({"a\"b\\c", 0, 0, -1});
  const auto files = emit_c_interface(m, "q.ltl");
  EXPECT_NE(files[1].text.find(R"("a\"b\\c")"), std::string::npos);
}

}  // namespace
}  // namespace ltl2cbf::emit
