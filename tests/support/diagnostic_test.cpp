#include "ltl2cbf/support/diagnostic.hpp"

#include <gtest/gtest.h>

namespace ltl2cbf {
namespace {

TEST(Diagnostic, LineColumnAndCaretRange) {
  SourceBuffer src("specs/patrol.ltl", "agents: r1\nG (at_base -> F at_dock)\n");
  Diagnostics d;
  d.error(&src, {27, 34}, "unknown atomic proposition 'at_dock'");
  d.note(&src, {0, 6}, "propositions are declared here");
  EXPECT_TRUE(d.has_errors());
  EXPECT_EQ(format_diagnostics(d),
            "specs/patrol.ltl:2:17: error: unknown atomic proposition 'at_dock'\n"
            "G (at_base -> F at_dock)\n"
            "                ^~~~~~~\n"
            "specs/patrol.ltl:1:1: note: propositions are declared here\n"
            "agents: r1\n"
            "^~~~~~\n");
}

TEST(Diagnostic, TabsExpandAndUtf8CountsCharacters) {
  SourceBuffer src("-", "\tλ & )");
  EXPECT_EQ(src.position(4).column, 11u);  // tab to column 9, 'λ' (2 bytes) one column, ' '
  Diagnostics d;
  d.error(&src, {6, 7}, "expected formula");
  EXPECT_EQ(format_diagnostics(d), "<stdin>:1:13: error: expected formula\n        λ & )\n            ^\n");
}

TEST(Diagnostic, ErrorsSortBeforeWarnings) {
  SourceBuffer src("f", "ab\n");
  Diagnostics d;
  d.warning(&src, {0, 1}, "w");
  d.error(&src, {1, 2}, "e");
  const std::string text = format_diagnostics(d);
  EXPECT_LT(text.find("error: e"), text.find("warning: w"));
  EXPECT_EQ(d.error_count(), 1u);
}

}  // namespace
}  // namespace ltl2cbf
