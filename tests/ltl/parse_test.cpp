#include "ltl2cbf/ltl/parse.hpp"

#include <gtest/gtest.h>

#include <random>

#include "ltl2cbf/grammar/ltl_grammar.hpp"
#include "ltl2cbf/ltl/print.hpp"

namespace ltl2cbf::ltl {
namespace {

struct Parsed {
  Formula f = nullptr;
  std::string errors;
  std::vector<std::string> aps;
};

Parsed parse(FormulaFactory& m, const std::string& text) {
  SourceBuffer src("<formula>", text);
  Diagnostics d;
  auto r = parse_formula(m, src, d);
  return {r.formula, format_diagnostics(d), r.ap_names};
}

// `a` and `b` parse to the same formula.
void expect_same(const std::string& a, const std::string& b) {
  FormulaFactory m;
  Parsed x = parse(m, a), y = parse(m, b);
  ASSERT_TRUE(x.f) << a << "\n" << x.errors;
  ASSERT_TRUE(y.f) << b << "\n" << y.errors;
  EXPECT_EQ(x.f, y.f) << a << " parsed as " << to_string(x.f) << ", expected " << to_string(y.f);
}

TEST(Parse, SpotPrintedFormulas) {
  for (const char* text :
       {"GFp0", "G!p0", "F(p0 & !p1)", "p0 W p1", "p1 M p0", "\"quoted ap\"", "Fp0 -> (!p1 U p0)", "G(p0 -> G!p1)",
        "!p0 W (p0 W (!p0 W (p0 W G!p0)))", "GF(r1.A & r2.B & F(r1.C & r2.C)) & G(link & !r1.O & !r2.O)"}) {
    FormulaFactory m;
    Parsed p = parse(m, text);
    ASSERT_TRUE(p.f) << text << "\n" << p.errors;
    // Printing and parsing again gives the same formula.
    Parsed again = parse(m, to_string(p.f));
    EXPECT_EQ(again.f, p.f) << text << " printed as " << to_string(p.f);
  }
}

TEST(Parse, OperatorSpellings) {
  expect_same("a && b", "a & b");
  expect_same("a /\\ b", "a & b");
  expect_same("a || b", "a | b");
  expect_same("a \\/ b", "a | b");
  expect_same("a => b", "a -> b");
  expect_same("a --> b", "a -> b");
  expect_same("a <=> b", "a <-> b");
  expect_same("a <--> b", "a <-> b");
  expect_same("a ^ b", "a xor b");
  expect_same("<> a", "F a");
  expect_same("[] a", "G a");
  expect_same("~a", "!a");
  expect_same("a V b", "a R b");
  expect_same("true", "1");
  expect_same("false", "0");
}

TEST(Parse, SpotPrecedence) {
  expect_same("a -> b -> c", "a -> (b -> c)");
  expect_same("a <-> b -> c", "a <-> (b -> c)");
  expect_same("a | b -> c", "(a | b) -> c");
  expect_same("a xor b | c", "(a xor b) | c");  // Spot: | is looser than xor
  expect_same("a | b xor c", "a | (b xor c)");
  expect_same("a & b xor c", "(a & b) xor c");
  expect_same("a U b & c", "(a U b) & c");
  expect_same("a U b U c", "a U (b U c)");
  expect_same("a W b R c", "a W (b R c)");
  expect_same("F a U b", "(F a) U b");
  expect_same("!a U b", "(!a) U b");
  expect_same("G a & b", "(G a) & b");
  expect_same("!F a", "!(F a)");
}

TEST(Parse, WordsStartingWithFOrG) {
  expect_same("GFa", "G(F(a))");
  expect_same("FGa", "F(G(a))");
  expect_same("Foo", "F(oo)");
  expect_same("GF1", "G(F1)");
  FormulaFactory m;
  Parsed p = parse(m, "F1");
  ASSERT_TRUE(p.f);
  EXPECT_EQ(p.f, m.ap("F1"));
  Parsed q = parse(m, "G0p");
  ASSERT_TRUE(q.f);
  EXPECT_EQ(q.f, m.ap("G0p"));
}

TEST(Parse, PropositionsKeepDotsAndOrder) {
  FormulaFactory m;
  Parsed p = parse(m, "G(r2.B -> F r1.A) & link");
  ASSERT_TRUE(p.f);
  EXPECT_EQ(p.aps, (std::vector<std::string>{"r2.B", "r1.A", "link"}));
  Parsed q = parse(m, "\"a b\" U \"F\"");
  ASSERT_TRUE(q.f);
  EXPECT_EQ(q.aps, (std::vector<std::string>{"a b", "F"}));
  EXPECT_EQ(to_string(q.f), "\"a b\" U \"F\"");
}

TEST(Parse, OccurrencesCarryTheirSourceRanges) {
  FormulaFactory m;
  SourceBuffer src("t", "G(\"a b\" -> F r1.A) & !r1.A");
  Diagnostics d;
  auto r = parse_formula(m, src, d);
  ASSERT_TRUE(r);
  ASSERT_EQ(r.occurrences.size(), 3u);
  EXPECT_EQ(src.text().substr(r.occurrences[0].range.begin, r.occurrences[0].range.end - r.occurrences[0].range.begin),
            "\"a b\"");
  EXPECT_EQ(src.text().substr(r.occurrences[1].range.begin, r.occurrences[1].range.end - r.occurrences[1].range.begin),
            "r1.A");
  EXPECT_EQ(r.occurrences[2].range.begin, 22u);
}

TEST(Parse, UntilInsideAWordIsAProposition) {
  FormulaFactory m;
  Parsed p = parse(m, "aUb");
  ASSERT_TRUE(p.f);
  EXPECT_EQ(p.f, m.ap("aUb"));
}

// Golden diagnostics: the exact text a user sees.
void expect_error(const std::string& text, const std::string& expected) {
  FormulaFactory m;
  Parsed p = parse(m, text);
  EXPECT_EQ(p.f, nullptr) << text;
  EXPECT_EQ(p.errors, expected) << text;
}

TEST(ParseErrors, NextIsRejectedWithTheReason) {
  expect_error("G(a -> X b)",
               "<formula>:1:8: error: the next operator 'X' is not supported: ltl2cbf takes next-free "
               "LTL, because the traces of continuous-time systems are stutter-invariant (Srinivasan et "
               "al. 2018, Section II-B)\nG(a -> X b)\n       ^\n");
  expect_error("Xa",
               "<formula>:1:1: error: the next operator 'X' is not supported: ltl2cbf takes next-free "
               "LTL, because the traces of continuous-time systems are stutter-invariant (Srinivasan et "
               "al. 2018, Section II-B)\nXa\n^\n");
}

TEST(ParseErrors, Truncated) {
  expect_error("G(a & ", "<formula>:1:7: error: expected formula, found end of formula\nG(a & \n      ^\n");
  expect_error("(a U b", "<formula>:1:7: error: expected ')', found end of formula\n(a U b\n      ^\n");
  expect_error("", "<formula>:1:1: error: expected formula, found end of formula\n\n^\n");
  expect_error("\"open", "<formula>:1:6: error: expected closing '\"', found end of formula\n\"open\n     ^\n");
}

TEST(ParseErrors, UnknownOperatorsAndGarbage) {
  expect_error("a % b",
               "<formula>:1:3: error: unexpected '%' after a complete formula; expected an "
               "operator\na % b\n  ^\n");
  expect_error("a b",
               "<formula>:1:3: error: unexpected 'b' after a complete formula; expected an "
               "operator\na b\n  ^\n");
  expect_error("a U U b", "<formula>:1:5: error: expected formula, found 'U'\na U U b\n    ^\n");
  expect_error("a & xor", "<formula>:1:5: error: expected formula, found 'xor'\na & xor\n    ^~~\n");
  expect_error("a <= b",
               "<formula>:1:3: error: unexpected '<' after a complete formula; expected an "
               "operator\na <= b\n  ^\n");
}

TEST(ParseErrors, BinaryBytesAndUtf8) {
  expect_error(std::string("a & \x01", 5), "<formula>:1:5: error: expected formula, found byte 0x01\na & ?\n    ^\n");
  expect_error("a & \xff", "<formula>:1:5: error: expected formula, found byte 0xff\na & ?\n    ^\n");
  // Columns count characters: 'é' is one column.
  expect_error("\"é\" & )", "<formula>:1:7: error: expected formula, found ')'\n\"é\" & )\n      ^\n");
  expect_error(std::string("a\0b", 3),
               "<formula>:1:2: error: unexpected byte 0x00 after a complete formula; expected an "
               "operator\na?b\n ^\n");
}

TEST(ParseErrors, DeepNestingIsAnErrorNotACrash) {
  const std::string deep = std::string(100000, '(') + "a" + std::string(100000, ')');
  FormulaFactory m;
  Parsed p = parse(m, deep);
  EXPECT_EQ(p.f, nullptr);
  EXPECT_NE(p.errors.find("nested too deeply"), std::string::npos);
  // Unary chains and right-associative chains too.
  Parsed q = parse(m, std::string(100000, '!') + "a");
  EXPECT_EQ(q.f, nullptr);
  EXPECT_NE(q.errors.find("nested too deeply"), std::string::npos);
  std::string chain = "a";
  for (int i = 0; i < 50000; ++i) chain += " U a";
  Parsed r = parse(m, chain);
  EXPECT_EQ(r.f, nullptr);
  EXPECT_NE(r.errors.find("nested too deeply"), std::string::npos);
  std::string xors = "a";
  for (int i = 0; i < 50000; ++i) xors += " xor b";
  Parsed s = parse(m, xors);
  EXPECT_EQ(s.f, nullptr);
  EXPECT_NE(s.errors.find("nested too deeply"), std::string::npos);
  // Reasonable nesting is fine.
  const std::string ok = std::string(200, '(') + "a" + std::string(200, ')');
  EXPECT_TRUE(parse(m, ok).f);
}

TEST(Parse, OneMegabyteFormula) {
  std::string big;
  int i = 0;
  while (big.size() < 1000000) {
    if (i) big += " & ";
    big += "G(p" + std::to_string(i % 7) + " | q)";
    ++i;
  }
  FormulaFactory m;
  Parsed p = parse(m, big);
  ASSERT_TRUE(p.f) << p.errors.substr(0, 300);
  EXPECT_EQ(p.aps.size(), 8u);
  EXPECT_EQ(p.f->size(), 7u);  // duplicates shared by hash-consing
}

TEST(Parse, OffsetsOfASubrangeAreReportedInTheBuffer) {
  SourceBuffer src("specs/m.ltl", "formula:\n  G(a -> )\n");
  FormulaFactory m;
  Diagnostics d;
  auto r = parse_formula(m, src, {11, 19}, d);
  EXPECT_FALSE(r);
  EXPECT_EQ(format_diagnostics(d), "specs/m.ltl:2:10: error: expected formula, found ')'\n  G(a -> )\n         ^\n");
}

}  // namespace
}  // namespace ltl2cbf::ltl

namespace ltl2cbf::ltl {
namespace {

// Robustness: random token soup and random bytes never crash the parser; each
// input either parses (and then prints back to the same formula) or gives
// exactly one diagnostic with a position inside the input.
TEST(ParseFuzz, RandomInputsParseOrFailCleanly) {
  static const char* tokens[] = {"a",       "b",  "r1.A", "F",        "G",    "X",  "U",   "W",   "R", "M",
                                 "V",       "!",  "~",    "&",        "|",    "->", "<->", "xor", "(", ")",
                                 "\"q r\"", "1",  "0",    "true",     " ",    "[]", "<>",  "&&",  "^", "GF",
                                 "F1",      "\"", "\x01", "\xc3\xa9", "\xff", "<",  "-",   "/\\"};
  std::mt19937_64 rng(4242);
  int parsed = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string text;
    const int n = static_cast<int>(rng() % 12);
    for (int k = 0; k < n; ++k) {
      if (rng() % 10 == 0)
        text += static_cast<char>(rng() % 256);
      else
        text += tokens[rng() % (sizeof tokens / sizeof *tokens)];
    }
    FormulaFactory m;
    SourceBuffer src("<fuzz>", text);
    Diagnostics d;
    auto r = parse_formula(m, src, d);
    if (r) {
      ++parsed;
      ASSERT_TRUE(d.empty());
      SourceBuffer again("<again>", to_string(r.formula));
      Diagnostics d2;
      auto r2 = parse_formula(m, again, d2);
      ASSERT_TRUE(r2) << text << " printed as " << to_string(r.formula);
      EXPECT_EQ(r2.formula, r.formula) << text;
    } else {
      ASSERT_EQ(d.all().size(), 1u) << text;
      EXPECT_LE(d.all()[0].range.begin, text.size()) << text;
      EXPECT_FALSE(format_diagnostics(d).empty());
    }
  }
  EXPECT_GT(parsed, 500);  // the soup is not all garbage
}

}  // namespace
}  // namespace ltl2cbf::ltl
