#include "ltl2cbf/ltl/simplify.hpp"

#include <algorithm>
#include <functional>

#include "ltl2cbf/ltl/implication.hpp"
#include "ltl2cbf/support/flat_map.hpp"

namespace ltl2cbf::ltl {
namespace {

class Nnf {
 public:
  explicit Nnf(FormulaFactory& f) : ff_(f) {}

  Formula run(Formula f, bool negated) {
    auto& memo = negated ? neg_ : pos_;
    if (const Formula* known = memo.find(f)) return *known;
    Formula r = compute(f, negated);
    memo.insert(f, r);
    return r;
  }

 private:
  Formula compute(Formula f, bool n) {
    FormulaFactory& m = ff_;
    auto kid = [&](std::size_t i, bool neg) { return run(f->child(i), neg); };
    switch (f->op()) {
      case Op::False: return m.constant(n);
      case Op::True: return m.constant(!n);
      case Op::Ap: return n ? m.not_(f) : f;
      case Op::Not: return kid(0, !n);
      case Op::And:
      case Op::Or: {
        std::vector<Formula> ops;
        for (std::size_t i = 0; i < f->size(); ++i) ops.push_back(kid(i, n));
        const bool conj = (f->op() == Op::And) != n;
        return conj ? m.and_(std::move(ops)) : m.or_(std::move(ops));
      }
      case Op::Xor:
      case Op::Equiv: {
        // a <-> b = (a & b) | (!a & !b);  a xor b = !(a <-> b).
        const bool equiv = (f->op() == Op::Equiv) != n;
        Formula a = kid(0, false), na = kid(0, true);
        Formula b = kid(1, false), nb = kid(1, true);
        return equiv ? m.or_(m.and_(a, b), m.and_(na, nb)) : m.or_(m.and_(a, nb), m.and_(na, b));
      }
      case Op::Implies: return n ? m.and_(kid(0, false), kid(1, true)) : m.or_(kid(0, true), kid(1, false));
      case Op::U: {
        Formula a = kid(0, n);
        Formula b = kid(1, n);
        return n ? m.R(a, b) : m.U(a, b);
      }
      case Op::R: {
        Formula a = kid(0, n);
        Formula b = kid(1, n);
        return n ? m.U(a, b) : m.R(a, b);
      }
      case Op::W: {
        Formula a = kid(0, n);
        Formula b = kid(1, n);
        return n ? m.M(a, b) : m.W(a, b);
      }
      case Op::M: {
        Formula a = kid(0, n);
        Formula b = kid(1, n);
        return n ? m.W(a, b) : m.M(a, b);
      }
      case Op::F: return n ? m.G(kid(0, true)) : m.F(kid(0, false));
      case Op::G: return n ? m.F(kid(0, true)) : m.G(kid(0, false));
    }
    return f;
  }

  FormulaFactory& ff_;
  FlatMap<Formula, Formula, std::hash<Formula>> pos_, neg_;
};

class Simplifier {
 public:
  explicit Simplifier(FormulaFactory& f) : m_(f), nnf_(f) {}

  Formula run(Formula f) {
    if (const Formula* known = memo_.find(f)) return *known;
    Formula r = f;
    // Children first, then this node, until nothing changes.
    for (int round = 0; round < 8; ++round) {
      Formula next = rewrite(m_.map(r, [&](Formula c) { return run(c); }));
      if (next == r) break;
      r = next;
    }
    memo_.insert(f, r);
    memo_.insert(r, r);
    return r;
  }

 private:
  static bool suspendable(Formula f) { return f->is_eventual() && f->is_universal(); }

  Formula rewrite(Formula f) {
    const Formula g = rewrite_shape(f);
    // Boolean nodes become cubes in the construction, which drops implied
    // terms itself: implications between their operands change no automaton
    // (as in the containment stage).
    if (g != f || f->is_boolean()) return g;
    return rewrite_by_implication(
        m_, f, [&](Formula a, Formula b) { return implies_(a, b); }, [&](Formula a) { return nnf_.run(a, true); });
  }

  Formula rewrite_shape(Formula f) {
    switch (f->op()) {
      case Op::F: {
        Formula a = f->child(0);
        if (a->is_eventual()) return a;
        // F(x U y) = F y and F(x M y) = F(x & y): some later position has y
        // (and x) exactly when one starts such a run.
        if (a->op() == Op::U) return m_.F(a->child(1));
        if (a->op() == Op::M) return m_.F(m_.and_(a->child(0), a->child(1)));
        if (a->op() == Op::Or) {  // F(x | e) = F x | e for e purely eventual (F e = e)
          std::vector<Formula> keep, outside;
          for (Formula c : a->children()) (c->is_eventual() ? outside : keep).push_back(c);
          if (!outside.empty()) {
            outside.push_back(m_.F(m_.or_(keep)));
            return m_.or_(outside);
          }
        }
        if (a->op() == Op::And) {  // F(a & s) = F a & s
          std::vector<Formula> keep, outside;
          for (Formula c : a->children()) (suspendable(c) ? outside : keep).push_back(c);
          if (!outside.empty()) {
            outside.push_back(m_.F(m_.and_(keep)));
            return m_.and_(outside);
          }
        }
        return f;
      }
      case Op::G: {
        Formula a = f->child(0);
        if (a->is_universal()) return a;
        // The duals: G(x R y) = G y and G(x W y) = G(x | y).
        if (a->op() == Op::R) return m_.G(a->child(1));
        if (a->op() == Op::W) return m_.G(m_.or_(a->child(0), a->child(1)));
        if (a->op() == Op::And) {  // G(x & u) = G x & u for u purely universal (G u = u)
          std::vector<Formula> keep, outside;
          for (Formula c : a->children()) (c->is_universal() ? outside : keep).push_back(c);
          if (!outside.empty()) {
            outside.push_back(m_.G(m_.and_(keep)));
            return m_.and_(outside);
          }
        }
        if (a->op() == Op::Or) {  // G(a | s) = G a | s
          std::vector<Formula> keep, outside;
          for (Formula c : a->children()) (suspendable(c) ? outside : keep).push_back(c);
          if (!outside.empty()) {
            outside.push_back(m_.G(m_.or_(keep)));
            return m_.or_(outside);
          }
        }
        return f;
      }
      case Op::U:
        if (f->child(1)->is_eventual()) return f->child(1);
        // ξ U b = b | (ξ & F b) for suspendable ξ (its truth is the same at every position).
        if (suspendable(f->child(0))) return m_.or_(f->child(1), m_.and_(f->child(0), m_.F(f->child(1))));
        return f;
      case Op::W:
        if (suspendable(f->child(0))) return m_.or_(f->child(0), f->child(1));          // ξ W b = ξ | b
        if (f->child(1)->is_eventual()) return m_.or_(f->child(1), m_.G(f->child(0)));  // a W e = e | G a
        return f;
      case Op::R:
        if (f->child(1)->is_universal()) return f->child(1);
        // ξ R b = G b | (ξ & b) for suspendable ξ.
        if (suspendable(f->child(0))) return m_.or_(m_.G(f->child(1)), m_.and_(f->child(0), f->child(1)));
        return f;
      case Op::M:
        if (suspendable(f->child(0))) return m_.and_(f->child(0), f->child(1));           // ξ M b = ξ & b
        if (f->child(1)->is_universal()) return m_.and_(f->child(1), m_.F(f->child(0)));  // a M u = u & F a
        return f;
      case Op::And:
      case Op::Or: return rewrite_nary(f);
      default: return f;
    }
  }

  // Merges operands of an n-ary ∧ (∨) that share a shape, and absorbs.
  Formula rewrite_nary(Formula f) {
    const bool conj = f->op() == Op::And;
    std::vector<Formula> ops(f->children().begin(), f->children().end());
    bool changed = false;
    // Absorption: a & (a | b) = a.
    const Op dual = conj ? Op::Or : Op::And;
    for (std::size_t i = 0; i < ops.size(); ++i) {
      if (ops[i]->op() != dual) continue;
      for (std::size_t j = 0; j < ops.size(); ++j) {
        if (i == j) continue;
        const auto& kids = ops[i]->children();
        if (std::find(kids.begin(), kids.end(), ops[j]) != kids.end()) {
          ops.erase(ops.begin() + static_cast<std::ptrdiff_t>(i));
          --i;
          changed = true;
          break;
        }
      }
    }
    // Context: A & ((A & B) | C) = A & (B | C), and dually
    // A | (B & (A | C)) = A | (B & C): inside a dual operand, operands already
    // asserted at this level are redundant.
    for (std::size_t i = 0; i < ops.size(); ++i) {
      if (ops[i]->op() != dual) continue;
      std::vector<Formula> parts;
      bool part_changed = false;
      for (Formula part : ops[i]->children()) {
        if (part->op() == f->op()) {
          std::vector<Formula> rest;
          for (Formula c : part->children())
            if (std::find(ops.begin(), ops.end(), c) == ops.end()) rest.push_back(c);
          if (rest.size() != part->size()) {
            part_changed = true;
            part = conj ? m_.and_(rest) : m_.or_(rest);
          }
        }
        parts.push_back(part);
      }
      if (part_changed) {
        ops[i] = conj ? m_.or_(parts) : m_.and_(parts);
        changed = true;
      }
    }
    // Pairwise merges.
    for (std::size_t i = 0; i < ops.size(); ++i) {
      for (std::size_t j = i + 1; j < ops.size(); ++j) {
        Formula merged = merge(conj, ops[i], ops[j]);
        if (merged) {
          ops[i] = merged;
          ops.erase(ops.begin() + static_cast<std::ptrdiff_t>(j));
          changed = true;
          j = i;  // restart the inner scan against the merged operand
        }
      }
    }
    if (!changed) return f;
    return conj ? m_.and_(std::move(ops)) : m_.or_(std::move(ops));
  }

  Formula merge(bool conj, Formula a, Formula b) {
    // (a U b) | G a = a W b;  (a R b) & F a = a M b  (Spot's simplifier, tl/simplify.cc).
    for (int swap = 0; swap < 2; ++swap) {
      if (!conj && a->op() == Op::U && b->op() == Op::G && b->child(0) == a->child(0))
        return m_.W(a->child(0), a->child(1));
      if (conj && a->op() == Op::R && b->op() == Op::F && b->child(0) == a->child(0))
        return m_.M(a->child(0), a->child(1));
      std::swap(a, b);
    }
    const Op x = a->op();
    if (x != b->op()) return nullptr;
    if (conj) {
      if (x == Op::G) return m_.G(m_.and_(a->child(0), b->child(0)));
      if (x == Op::U && a->child(1) == b->child(1)) return m_.U(m_.and_(a->child(0), b->child(0)), a->child(1));
      if (x == Op::R && a->child(0) == b->child(0)) return m_.R(a->child(0), m_.and_(a->child(1), b->child(1)));
      if (x == Op::F && a->child(0)->op() == Op::G && b->child(0)->op() == Op::G)
        return m_.F(m_.G(m_.and_(a->child(0)->child(0), b->child(0)->child(0))));
    } else {
      if (x == Op::F) return m_.F(m_.or_(a->child(0), b->child(0)));
      if (x == Op::U && a->child(0) == b->child(0)) return m_.U(a->child(0), m_.or_(a->child(1), b->child(1)));
      if (x == Op::R && a->child(1) == b->child(1)) return m_.R(m_.or_(a->child(0), b->child(0)), a->child(1));
      if (x == Op::G && a->child(0)->op() == Op::F && b->child(0)->op() == Op::F)
        return m_.G(m_.F(m_.or_(a->child(0)->child(0), b->child(0)->child(0))));
    }
    return nullptr;
  }

  FormulaFactory& m_;
  FlatMap<Formula, Formula, std::hash<Formula>> memo_;
  SyntacticImplication implies_;
  Nnf nnf_;  // negations for the implication rules, memoised
};

}  // namespace

Formula to_nnf(FormulaFactory& factory, Formula f) { return Nnf(factory).run(f, false); }

Formula simplify(FormulaFactory& factory, Formula f) {
  Formula nnf = to_nnf(factory, f);
  return Simplifier(factory).run(nnf);
}

}  // namespace ltl2cbf::ltl
