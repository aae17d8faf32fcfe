#include "ltl2cbf/ltl/implication.hpp"

#include <algorithm>
#include <vector>


namespace ltl2cbf::ltl {
namespace {

constexpr std::size_t kMaxTablePropositions = 8;

void collect_propositions(Formula f, std::vector<Formula>& out) {
  if (f->op() == Op::Ap) {
    if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
    return;
  }
  for (Formula c : f->children()) collect_propositions(c, out);
}

/// A Boolean formula's value under `values` (bit i: propositions[i]).
bool evaluate_boolean(Formula f, const std::vector<Formula>& propositions, unsigned values) {
  auto kid = [&](std::size_t i) { return evaluate_boolean(f->child(i), propositions, values); };
  switch (f->op()) {
    case Op::True: return true;
    case Op::False: return false;
    case Op::Ap: {
      const auto i = std::find(propositions.begin(), propositions.end(), f) - propositions.begin();
      return (values >> i) & 1u;
    }
    case Op::Not: return !kid(0);
    case Op::And:
      for (std::size_t i = 0; i < f->size(); ++i)
        if (!kid(i)) return false;
      return true;
    case Op::Or:
      for (std::size_t i = 0; i < f->size(); ++i)
        if (kid(i)) return true;
      return false;
    case Op::Xor: return kid(0) != kid(1);
    case Op::Equiv: return kid(0) == kid(1);
    case Op::Implies: return !kid(0) || kid(1);
    default: return false;  // not Boolean: excluded by the caller
  }
}

}  // namespace

bool SyntacticImplication::operator()(Formula a, Formula b) {
  if (a == b || a->op() == Op::False || b->op() == Op::True) return true;
  const auto key = std::make_pair(a, b);
  if (const auto it = memo_.find(key); it != memo_.end()) return it->second;
  const bool result = compute(a, b);
  memo_.emplace(key, result);
  return result;
}

bool SyntacticImplication::compute(Formula a, Formula b) {
  auto& implies = *this;
  if (a->is_boolean() && b->is_boolean()) {
    std::vector<Formula> propositions;
    collect_propositions(a, propositions);
    collect_propositions(b, propositions);
    if (propositions.size() > kMaxTablePropositions) return false;
    for (unsigned v = 0; v < (1u << propositions.size()); ++v)
      if (evaluate_boolean(a, propositions, v) && !evaluate_boolean(b, propositions, v)) return false;
    return true;
  }
  const auto& as = a->children();
  const auto& bs = b->children();
  // Operands of ∧ and ∨ first: a ⇒ b₁ ∨ b₂ when a ⇒ one of them, and so on.
  if (b->op() == Op::And)
    return std::all_of(bs.begin(), bs.end(), [&](Formula c) { return implies(a, c); });
  if (a->op() == Op::Or)
    return std::all_of(as.begin(), as.end(), [&](Formula c) { return implies(c, b); });
  if (b->op() == Op::Or && std::any_of(bs.begin(), bs.end(), [&](Formula c) { return implies(a, c); })) return true;
  if (a->op() == Op::And && std::any_of(as.begin(), as.end(), [&](Formula c) { return implies(c, b); })) return true;
  // a's own temporal operator: what it guarantees now (G a₁ and a₁ R a₂
  // give a₁ or a₂ at once, a₁ M a₂ gives a₂), and for an eventual b, what it
  // guarantees some time (F a₁, a₁ U a₂, a₁ M a₂).
  switch (a->op()) {
    case Op::G: if (implies(as[0], b)) return true; break;
    case Op::R: if (implies(as[1], b)) return true; break;
    case Op::M: if (implies(as[1], b)) return true; break;
    case Op::U: case Op::W: if (implies(as[0], b) && implies(as[1], b)) return true; break;
    default: break;
  }
  if (b->is_eventual()) {
    if (a->op() == Op::F && implies(as[0], b)) return true;
    if ((a->op() == Op::U || a->op() == Op::M) && implies(as[1], b)) return true;
    if (a->op() == Op::M && implies(as[0], b)) return true;  // a₁ holds some time too
  }
  // b's temporal operator.
  const bool universal = a->is_universal();
  switch (b->op()) {
    case Op::F: return implies(a, bs[0]);
    case Op::G: return (universal && implies(a, bs[0])) || (a->op() == Op::G && implies(as[0], bs[0]));
    case Op::U:
    case Op::W:
      if (implies(a, bs[1])) return true;
      if (b->op() == Op::W && universal && implies(a, bs[0])) return true;  // G b₁ ⇒ b₁ W b₂
      return a->op() == b->op() && implies(as[0], bs[0]) && implies(as[1], bs[1]);
    case Op::R:
    case Op::M:
      if (implies(a, bs[0]) && implies(a, bs[1])) return true;
      if (b->op() == Op::R && universal && implies(a, bs[1])) return true;  // G b₂ ⇒ b₁ R b₂
      return a->op() == b->op() && implies(as[0], bs[0]) && implies(as[1], bs[1]);
    default: return false;
  }
}

Formula rewrite_by_implication(FormulaFactory& m, Formula f, const std::function<bool(Formula, Formula)>& implies,
                               const std::function<Formula(Formula)>& negation) {
  switch (f->op()) {
    case Op::And:
    case Op::Or: {
      const bool is_and = f->op() == Op::And;
      std::vector<Formula> kept(f->children());
      for (std::size_t i = 0; i < kept.size(); ++i) {
        for (std::size_t j = 0; j < kept.size(); ++j) {
          if (i == j || !kept[i] || !kept[j]) continue;
          // Or: drop i when i ⇒ j; And: drop i when j ⇒ i.
          if (is_and ? implies(kept[j], kept[i]) : implies(kept[i], kept[j])) {
            kept[i] = nullptr;
            break;
          }
          // Or: valid when ¬i ⇒ j; And: unsatisfiable when i ⇒ ¬j.
          if (j > i && (is_and ? implies(kept[i], negation(kept[j])) : implies(negation(kept[i]), kept[j])))
            return m.constant(!is_and);
        }
      }
      std::vector<Formula> rest;
      for (Formula k : kept)
        if (k) rest.push_back(k);
      return rest.size() == f->size() ? f : is_and ? m.and_(rest) : m.or_(rest);
    }
    case Op::U:
    case Op::W: {
      const Formula a = f->child(0), b = f->child(1);
      if (implies(a, b)) return b;
      if (implies(negation(b), a)) return f->op() == Op::U ? m.F(b) : m.tt();
      // a U b = F b when F b ⇒ a: before the b it awaits, F b holds.
      if (f->op() == Op::U && implies(m.F(b), a)) return m.F(b);
      return f;
    }
    case Op::R:
    case Op::M: {
      const Formula a = f->child(0), b = f->child(1);
      if (implies(b, a)) return b;
      if (implies(b, negation(a))) return f->op() == Op::R ? m.G(b) : m.ff();
      // a R b = G b when a ⇒ G b (the dual of the rule for U).
      if (f->op() == Op::R && implies(a, m.G(b))) return m.G(b);
      return f;
    }
    default:
      return f;
  }
}

}  // namespace ltl2cbf::ltl
