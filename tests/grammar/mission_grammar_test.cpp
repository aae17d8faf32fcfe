#include "ltl2cbf/grammar/mission_grammar.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace ltl2cbf::grammar {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string text_of(const std::string& text, Span s) { return text.substr(s.begin, s.end - s.begin); }

TEST(MissionGrammar, PaperSpec) {
  const std::string text = slurp(std::string(LTL2CBF_SPECS) + "/paper.ltl");
  MissionAst ast;
  LtlSyntaxError error;
  ASSERT_TRUE(parse_mission(text, ast, error)) << error.message << " at " << error.begin;
  ASSERT_EQ(ast.statements.size(), 16u);
  const Statement& ws = ast.statements[0];
  EXPECT_EQ(ws.kind, Statement::Kind::Workspace);
  ASSERT_EQ(ws.clauses.size(), 1u);
  EXPECT_EQ(ws.clauses[0].key, "box");
  ASSERT_EQ(ws.clauses[0].values.size(), 2u);
  EXPECT_EQ(ws.clauses[0].values[1].numbers, (std::vector<double>{-1.0, 1.0}));
  const Statement& r1 = ast.statements[8];
  EXPECT_EQ(r1.kind, Statement::Kind::Agent);
  EXPECT_EQ(r1.name, "r1");
  EXPECT_EQ(r1.type, "single_integrator");
  ASSERT_EQ(r1.clauses.size(), 1u);
  EXPECT_EQ(r1.clauses[0].key, "at");
  ASSERT_EQ(r1.clauses[0].values.size(), 1u);
  EXPECT_EQ(r1.clauses[0].values[0].kind, Value::Kind::Point);
  EXPECT_EQ(r1.clauses[0].values[0].numbers, (std::vector<double>{-1.3, -0.5}));
  const Statement& a = ast.statements[10];
  EXPECT_EQ(a.type, "ellipse");
  EXPECT_EQ(text_of(text, a.clauses[1].span), "axes (0.3, 0.15)");
  const Statement& link = ast.statements[14];
  EXPECT_EQ(link.kind, Statement::Kind::Constraint);
  EXPECT_EQ(link.expression.kind, Expr::Kind::Subtract);  // lhs - 0
  const Statement& spec = ast.statements.back();
  EXPECT_EQ(spec.kind, Statement::Kind::Spec);
  EXPECT_EQ(text_of(text, spec.formula), "G(F((r1.A & r2.B) & F(r1.C & r2.C)))\n      & G(link & !r1.O & !r2.O)");
}

TEST(MissionGrammar, ExpressionPrecedence) {
  MissionAst ast;
  LtlSyntaxError error;
  ASSERT_TRUE(parse_mission("constraint c: -a.x^2 * 3 + sqrt(b) / 2 >= 1", ast, error)) << error.message;
  const Expr& e = ast.statements[0].expression;  // (lhs) - 1
  ASSERT_EQ(e.kind, Expr::Kind::Subtract);
  const Expr& sum = e.children[0];
  ASSERT_EQ(sum.kind, Expr::Kind::Add);
  const Expr& product = sum.children[0];
  ASSERT_EQ(product.kind, Expr::Kind::Multiply);
  EXPECT_EQ(product.children[0].kind, Expr::Kind::Negate);  // -(a.x^2)
  EXPECT_EQ(product.children[0].children[0].kind, Expr::Kind::Power);
  EXPECT_EQ(product.children[0].children[0].children[0].kind, Expr::Kind::Coordinate);
  EXPECT_EQ(product.children[0].children[0].children[0].name, "a");
  EXPECT_EQ(sum.children[1].kind, Expr::Kind::Divide);
  EXPECT_EQ(sum.children[1].children[0].kind, Expr::Kind::Sqrt);
}

TEST(MissionGrammar, SyntaxErrorsPointAtTheToken) {
  MissionAst ast;
  LtlSyntaxError error;
  EXPECT_FALSE(parse_mission("agent r1 single_integrator at (1, )\n", ast, error));
  EXPECT_EQ(error.message, "expected number, found ')'");
  EXPECT_EQ(error.begin, 34u);
  EXPECT_FALSE(parse_mission("regoin A circle\n", ast, error));
  EXPECT_EQ(error.begin, 0u);
  EXPECT_NE(error.message.find("expected a statement"), std::string::npos);
  EXPECT_FALSE(parse_mission("constraint c: (a.x + >= 0", ast, error));
  EXPECT_NE(error.message.find("expected expression"), std::string::npos);
  EXPECT_FALSE(parse_mission(std::string(100000, '('), ast, error));
}

}  // namespace
}  // namespace ltl2cbf::grammar

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every word the resolver accepts — each clause of its clause tables
// ({"name", Value::Kind::...}), each agent kind and shape (st.type == "..."),
// each parameter (name == "...") — is a terminal of the reference grammar, so
// that grammar/mission.ebnf cannot fall behind the language.
TEST(MissionGrammar, TheReferenceGrammarHasEveryWordTheResolverAccepts) {
  const std::string root = std::string(LTL2CBF_SPECS) + "/..";
  const std::string resolver = read_text(root + "/compiler/src/resolve/resolve.cpp");
  const std::string ebnf = read_text(root + "/grammar/mission.ebnf");
  ASSERT_FALSE(resolver.empty());
  ASSERT_FALSE(ebnf.empty());
  std::size_t words = 0;
  for (const char* pattern : {"{\"", "st.type == \"", "name == \""}) {
    for (std::size_t at = resolver.find(pattern); at != std::string::npos; at = resolver.find(pattern, at + 1)) {
      const std::size_t begin = at + std::string(pattern).size(), end = resolver.find('"', begin);
      const std::string word = resolver.substr(begin, end - begin);
      if (pattern[0] == '{' && resolver.compare(end, 16, "\", Value::Kind::") != 0) continue;  // not a clause table
      ++words;
      EXPECT_NE(ebnf.find("\"" + word + "\""), std::string::npos)
          << "the resolver accepts '" << word << "', which grammar/mission.ebnf does not name";
    }
  }
  EXPECT_GE(words, 30u);  // clauses, kinds and parameters found at all
}

}  // namespace
