#include "ltl2cbf/ltl/parse.hpp"

#include "ltl2cbf/support/large_stack.hpp"

#include <unordered_set>

#include "ltl2cbf/grammar/ltl_grammar.hpp"

namespace ltl2cbf::ltl {
namespace {

using grammar::LtlNode;
using grammar::LtlOp;

struct Builder {
  FormulaFactory& factory;
  std::size_t offset;
  ParsedFormula& result;
  std::unordered_set<std::string> seen;

  Formula build(const LtlNode& n) {
    auto kid = [&](std::size_t i) { return build(n.children[i]); };
    switch (n.op) {
      case LtlOp::False: return factory.ff();
      case LtlOp::True: return factory.tt();
      case LtlOp::Ap:
        if (seen.insert(n.name).second) result.ap_names.push_back(n.name);
        result.occurrences.push_back({n.name, {offset + n.begin, offset + n.end}});
        return factory.ap(n.name);
      case LtlOp::Not: return factory.not_(kid(0));
      case LtlOp::And:
      case LtlOp::Or: {
        std::vector<Formula> operands;
        operands.reserve(n.children.size());
        for (const LtlNode& c : n.children) operands.push_back(build(c));
        return n.op == LtlOp::And ? factory.and_(std::move(operands)) : factory.or_(std::move(operands));
      }
      case LtlOp::Xor: {
        Formula a = kid(0);
        return factory.xor_(a, kid(1));
      }
      case LtlOp::Implies: {
        Formula a = kid(0);
        return factory.implies(a, kid(1));
      }
      case LtlOp::Equiv: {
        Formula a = kid(0);
        return factory.equiv(a, kid(1));
      }
      case LtlOp::U: {
        Formula a = kid(0);
        return factory.U(a, kid(1));
      }
      case LtlOp::R: {
        Formula a = kid(0);
        return factory.R(a, kid(1));
      }
      case LtlOp::W: {
        Formula a = kid(0);
        return factory.W(a, kid(1));
      }
      case LtlOp::M: {
        Formula a = kid(0);
        return factory.M(a, kid(1));
      }
      case LtlOp::F: return factory.F(kid(0));
      case LtlOp::G: return factory.G(kid(0));
    }
    return nullptr;
  }
};

}  // namespace

namespace {

ParsedFormula parse_formula_here(FormulaFactory& factory, const SourceBuffer& source, SourceRange range,
                                 Diagnostics& diagnostics) {
  ParsedFormula result;
  const std::string& text = source.text();
  range.end = std::min(range.end, text.size());
  range.begin = std::min(range.begin, range.end);
  const std::string_view view = std::string_view(text).substr(range.begin, range.end - range.begin);
  LtlNode ast;
  grammar::LtlSyntaxError error;
  if (!grammar::parse_ltl(view, ast, error)) {
    diagnostics.error(&source, {range.begin + error.begin, range.begin + error.end}, error.message);
    return result;
  }
  Builder builder{factory, range.begin, result, {}};
  result.formula = builder.build(ast);
  return result;
}

}  // namespace

ParsedFormula parse_formula(FormulaFactory& factory, const SourceBuffer& source, SourceRange range,
                            Diagnostics& diagnostics) {
  ParsedFormula result;
  const std::size_t size = std::min(range.end, source.text().size()) - std::min(range.begin, range.end);
  run_for_input(size, [&] { result = parse_formula_here(factory, source, range, diagnostics); });
  return result;
}

ParsedFormula parse_formula(FormulaFactory& factory, const SourceBuffer& source, Diagnostics& diagnostics) {
  return parse_formula(factory, source, {0, source.text().size()}, diagnostics);
}

}  // namespace ltl2cbf::ltl
