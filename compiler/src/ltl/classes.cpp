#include "ltl2cbf/ltl/classes.hpp"

#include <unordered_map>

namespace ltl2cbf::ltl {
namespace {

SyntacticClasses classes(Formula f, std::unordered_map<Formula, SyntacticClasses>& memo) {
  if (f->is_boolean()) return {};
  if (const auto it = memo.find(f); it != memo.end()) return it->second;
  std::vector<SyntacticClasses> kids;
  for (Formula c : f->children()) kids.push_back(classes(c, memo));
  SyntacticClasses out;
  const auto all = [&](bool SyntacticClasses::*member) {
    for (const SyntacticClasses& k : kids)
      if (!(k.*member)) return false;
    return true;
  };
  switch (f->op()) {
    case Op::Not: out = {kids[0].guarantee, kids[0].safety, kids[0].obligation}; break;
    case Op::And:
    case Op::Or:
      out = {all(&SyntacticClasses::safety), all(&SyntacticClasses::guarantee), all(&SyntacticClasses::obligation)};
      break;
    case Op::Xor:
    case Op::Equiv: {  // each operand appears under both polarities
      const bool both = all(&SyntacticClasses::safety) && all(&SyntacticClasses::guarantee);
      out = {both, both, all(&SyntacticClasses::obligation)};
      break;
    }
    case Op::Implies:
      out = {kids[0].guarantee && kids[1].safety, kids[0].safety && kids[1].guarantee,
             kids[0].obligation && kids[1].obligation};
      break;
    case Op::G:
    case Op::R:
    case Op::W:
      out.safety = all(&SyntacticClasses::safety);
      out.guarantee = false;
      out.obligation = out.safety;
      break;
    case Op::F:
    case Op::U:
    case Op::M:
      out.guarantee = all(&SyntacticClasses::guarantee);
      out.safety = false;
      out.obligation = out.guarantee;
      break;
    default: break;
  }
  memo.emplace(f, out);
  return out;
}

}  // namespace

SyntacticClasses syntactic_classes(Formula f) {
  std::unordered_map<Formula, SyntacticClasses> memo;
  return classes(f, memo);
}

}  // namespace ltl2cbf::ltl
