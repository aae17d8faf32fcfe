#include "ltl2cbf/ltl/classes.hpp"

#include <gtest/gtest.h>

#include "ltl2cbf/ltl/parse.hpp"

namespace ltl2cbf {
namespace {

ltl::SyntacticClasses of(ltl::FormulaFactory& m, const char* text) {
  SourceBuffer src("t", text);
  Diagnostics d;
  auto parsed = ltl::parse_formula(m, src, d);
  EXPECT_TRUE(parsed) << format_diagnostics(d);
  return ltl::syntactic_classes(parsed.formula);
}

TEST(SyntacticClasses, HierarchyOfTheUsualForms) {
  struct Case {
    const char* formula;
    bool safety, guarantee, obligation;
  };
  const Case cases[] = {
      {"a & !b", true, true, true},
      {"G a", true, false, true},
      {"a W b", true, false, true},
      {"a R b", true, false, true},
      {"F a", false, true, true},
      {"a U b", false, true, true},
      {"a M b", false, true, true},
      {"F a | G b", false, false, true},
      {"F a -> (!b U a)", false, false, true},  // !F a is G !a
      {"!(G a)", false, true, true},
      {"G a <-> F b", false, false, true},
      {"G F a", false, false, false},
      {"F G a", false, false, false},
      {"G(a -> F b)", false, false, false},
      {"(G a) U b", false, false, false},  // an obligation, not by these rules
  };
  for (const Case& c : cases) {
    ltl::FormulaFactory m;
    const auto k = of(m, c.formula);
    EXPECT_EQ(k.safety, c.safety) << c.formula;
    EXPECT_EQ(k.guarantee, c.guarantee) << c.formula;
    EXPECT_EQ(k.obligation, c.obligation) << c.formula;
  }
}

}  // namespace
}  // namespace ltl2cbf
