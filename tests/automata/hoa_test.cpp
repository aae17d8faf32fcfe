#include "ltl2cbf/automata/hoa.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "ltl2cbf/automata/translate.hpp"
#include "ltl2cbf/ltl/parse.hpp"

namespace ltl2cbf::automata {
namespace {

std::string hoa_of(const std::string& text, bool dot = false) {
  ltl::FormulaFactory m;
  SourceBuffer src("t", text);
  Diagnostics d;
  auto p = ltl::parse_formula(m, src, d);
  auto r = translate(m, p.formula, p.ap_names);
  std::ostringstream out;
  const PrintOptions options{ltl::to_string(p.formula), true};
  if (dot) print_dot(out, *r.automaton, options);
  else print_hoa(out, *r.automaton, options);
  return out.str();
}

TEST(Hoa, GoldenGFa) {
  EXPECT_EQ(hoa_of("GFa"),
            "HOA: v1\n"
            "name: \"GFa\"\n"
            "States: 2\n"
            "Start: 0\n"
            "AP: 1 \"a\"\n"
            "acc-name: Buchi\n"
            "Acceptance: 1 Inf(0)\n"
            "properties: trans-labels explicit-labels state-acc deterministic complete stutter-invariant\n"
            "--BODY--\n"
            "State: 0\n"
            "[!0] 0\n"
            "[0] 1\n"
            "State: 1 {0}\n"
            "[!0] 0\n"
            "[0] 1\n"
            "--END--\n");
}

TEST(Hoa, NamesAreEscapedAndApsKeptAsWritten) {
  const std::string g = hoa_of("\"a b\" U r1.A");
  EXPECT_NE(g.find("AP: 2 \"a b\" \"r1.A\"\n"), std::string::npos);
  EXPECT_NE(g.find("name: \"\\\"a b\\\" U r1.A\"\n"), std::string::npos);
}

TEST(Hoa, QuotedEscapesBackslashAndQuote) { EXPECT_EQ(quoted("a\"b\\c"), "\"a\\\"b\\\\c\""); }

TEST(Hoa, EmptyLanguage) {
  const std::string h = hoa_of("a & !a");
  EXPECT_NE(h.find("States: 1\n"), std::string::npos);
  EXPECT_NE(h.find("--BODY--\nState: 0\n--END--\n"), std::string::npos);
}

TEST(Dot, MarksAcceptingStatesAndTheInitialArrow) {
  const std::string d = hoa_of("GFa", true);
  EXPECT_NE(d.find("digraph"), std::string::npos);
  EXPECT_NE(d.find("I -> 0"), std::string::npos);
  EXPECT_NE(d.find("1 [label=\"1\", peripheries=2]"), std::string::npos);
  EXPECT_NE(d.find("0 -> 1 [label=\"a\"]"), std::string::npos);
}

}  // namespace
}  // namespace ltl2cbf::automata
