#include "ltl2cbf/ltl/implication.hpp"

#include <algorithm>
#include <array>
#include <bitset>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "ltl2cbf/support/bits.hpp"

namespace ltl2cbf::ltl {
namespace {

constexpr std::size_t kMaxTablePropositions = 8;
using TruthTable = std::bitset<std::size_t{1} << kMaxTablePropositions>;

/// The propositions `f` mentions, added to `out`; false once there are more
/// than kMaxTablePropositions. Walks the formula as a DAG: a hash-consed
/// xor chain is linear as a DAG and exponential as a tree.
bool collect_propositions(Formula f, std::vector<Formula>& out, std::unordered_set<Formula>& seen) {
  if (!seen.insert(f).second) return true;
  if (f->op() == Op::Ap) {
    if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
    return out.size() <= kMaxTablePropositions;
  }
  for (Formula c : f->children())
    if (!collect_propositions(c, out, seen)) return false;
  return true;
}

/// Propositions of a small formula, walked as a tree into a fixed buffer (no
/// allocation: most implications asked are between small Boolean sides).
/// At most six, so that a truth table is one 64-bit word.
struct SmallSupport {
  static constexpr std::size_t kMax = 6;
  std::array<Formula, kMax> props{};
  std::size_t count = 0;
  std::size_t index(Formula p) const {
    return static_cast<std::size_t>(std::find(props.begin(), props.begin() + count, p) - props.begin());
  }
  bool add(Formula f) {
    if (f->op() == Op::Ap) {
      if (index(f) < count) return true;
      if (count == kMax) return false;
      props[count++] = f;
      return true;
    }
    for (Formula c : f->children())
      if (!add(c)) return false;
    return true;
  }
};

/// One node's truth table from its children's (`kid(i)`), a proposition's
/// column (`column(p)`) and the table of every row (`all`): shared by the
/// one-word tables and the wide ones.
template <class Table, class Column, class Kid>
Table node_table(Formula f, const Table& all, const Column& column, const Kid& kid) {
  Table t{};
  switch (f->op()) {
    case Op::True: return all;
    case Op::False: return t;
    case Op::Ap: return column(f);
    case Op::Not: return all & ~kid(0);
    case Op::And:
      t = all;
      for (std::size_t i = 0; i < f->size(); ++i) t &= kid(i);
      return t;
    case Op::Or:
      for (std::size_t i = 0; i < f->size(); ++i) t |= kid(i);
      return t;
    case Op::Xor: return kid(0) ^ kid(1);
    case Op::Equiv: return all & ~(kid(0) ^ kid(1));
    case Op::Implies: return all & (~kid(0) | kid(1));
    default: return t;  // not Boolean: excluded by the caller
  }
}

/// A Boolean formula's truth table over `propositions` (bit v: its value when
/// proposition i is bit i of v), node by node over the DAG.
TruthTable truth_table(Formula f, const std::vector<Formula>& propositions,
                       std::unordered_map<Formula, TruthTable>& memo) {
  if (const auto it = memo.find(f); it != memo.end()) return it->second;
  const std::size_t rows = std::size_t{1} << propositions.size();
  TruthTable all;
  for (std::size_t v = 0; v < rows; ++v) all.set(v);
  const auto column = [&](Formula p) {
    const auto i =
        static_cast<std::size_t>(std::find(propositions.begin(), propositions.end(), p) - propositions.begin());
    TruthTable t;
    for (std::size_t v = 0; v < rows; ++v) t[v] = (v >> i) & 1u;
    return t;
  };
  const TruthTable t =
      node_table(f, all, column, [&](std::size_t i) { return truth_table(f->child(i), propositions, memo); });
  memo.emplace(f, t);
  return t;
}

/// The same table for a small formula over at most six propositions, walked
/// as a tree without memo: bit v of the word is the value at valuation v
/// (rows beyond 2^count repeat the first ones and are never read apart).
std::uint64_t small_truth_table(Formula f, const SmallSupport& support) {
  return node_table(
      f, ~std::uint64_t{0}, [&](Formula p) { return kTruthTableColumns[support.index(p)]; },
      [&](std::size_t i) { return small_truth_table(f->child(i), support); });
}

/// Formulas of at most this many tree nodes (all sides together) take the
/// allocation-free path; larger ones are walked as DAGs.
constexpr std::size_t kSmallTreeSize = 64;

/// One-word truth tables of a few small Boolean formulas over their common
/// propositions, or nothing when they are not all small and Boolean. Rows
/// beyond 2^count are copies of the first ones (the columns are periodic),
/// so whole words can be compared.
class SmallTables {
 public:
  static constexpr std::size_t kMax = 2;
  static std::optional<SmallTables> of(Formula a, Formula b) {
    if (!a->is_boolean() || !b->is_boolean() || a->tree_size() + b->tree_size() > kSmallTreeSize) return std::nullopt;
    SmallSupport support;
    if (!support.add(a) || !support.add(b)) return std::nullopt;
    return SmallTables{{small_truth_table(a, support), small_truth_table(b, support)}};
  }
  bool implies(std::size_t i, std::size_t j) const { return (t[i] & ~t[j]) == 0; }
  bool disjoint(std::size_t i, std::size_t j) const { return (t[i] & t[j]) == 0; }
  bool cover(std::size_t i, std::size_t j) const { return (t[i] | t[j]) == ~std::uint64_t{0}; }
  std::array<std::uint64_t, kMax> t;
};

}  // namespace

std::size_t SyntacticImplication::PairHash::operator()(const std::pair<Formula, Formula>& p) const {
  const auto first = reinterpret_cast<std::uintptr_t>(p.first), second = reinterpret_cast<std::uintptr_t>(p.second);
  return first ^ (second >> 4) ^ (second << 29);
}

bool SyntacticImplication::operator()(Formula a, Formula b) {
  if (a == b || a->op() == Op::False || b->op() == Op::True) return true;
  // Small Boolean sides cost less to decide than to look up.
  if (const auto pair = SmallTables::of(a, b)) return pair->implies(0, 1);
  const auto key = std::make_pair(a, b);
  if (const bool* known = memo_.find(key)) return *known;
  const bool result = compute(a, b);
  memo_.insert(key, result);
  return result;
}

bool SyntacticImplication::compute(Formula a, Formula b) {
  auto& implies = *this;
  if (a->is_boolean() && b->is_boolean()) {
    std::vector<Formula> propositions;
    std::unordered_set<Formula> seen;
    if (!collect_propositions(a, propositions, seen) || !collect_propositions(b, propositions, seen)) return false;
    std::unordered_map<Formula, TruthTable> tables;
    return (truth_table(a, propositions, tables) & ~truth_table(b, propositions, tables)).none();
  }
  // Structural rules recurse over pairs of subformulas: bounded, so that a
  // huge formula costs at most this many steps per simplification.
  if (++steps_ > kMaxSteps) return false;
  const auto& as = a->children();
  const auto& bs = b->children();
  // Operands of ∧ and ∨ first: a ⇒ b₁ ∨ b₂ when a ⇒ one of them, and so on.
  if (b->op() == Op::And) return std::all_of(bs.begin(), bs.end(), [&](Formula c) { return implies(a, c); });
  if (a->op() == Op::Or) return std::all_of(as.begin(), as.end(), [&](Formula c) { return implies(c, b); });
  if (b->op() == Op::Or && std::any_of(bs.begin(), bs.end(), [&](Formula c) { return implies(a, c); })) return true;
  if (a->op() == Op::And && std::any_of(as.begin(), as.end(), [&](Formula c) { return implies(c, b); })) return true;
  // a's own temporal operator: what it guarantees now (G a₁ and a₁ R a₂
  // give a₁ or a₂ at once, a₁ M a₂ gives a₂), and for an eventual b, what it
  // guarantees some time (F a₁, a₁ U a₂, a₁ M a₂).
  switch (a->op()) {
    case Op::G:
      if (implies(as[0], b)) return true;
      break;
    case Op::R:
      if (implies(as[1], b)) return true;
      break;
    case Op::M:
      if (implies(as[1], b)) return true;
      break;
    case Op::U:
    case Op::W:
      if (implies(as[0], b) && implies(as[1], b)) return true;
      break;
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
          if (const auto t = SmallTables::of(kept[i], kept[j])) {  // no negation to build
            if (is_and ? t->implies(1, 0) : t->implies(0, 1)) {
              kept[i] = nullptr;
              break;
            }
            if (j > i && (is_and ? t->disjoint(0, 1) : t->cover(0, 1))) return m.constant(!is_and);
            continue;
          }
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
      if (const auto t = SmallTables::of(a, b)) {
        if (t->implies(0, 1)) return b;
        return t->cover(0, 1) ? f->op() == Op::U ? m.F(b) : m.tt() : f;
      }
      if (implies(a, b)) return b;
      if (implies(negation(b), a)) return f->op() == Op::U ? m.F(b) : m.tt();
      // a U b = F b when F b ⇒ a: before the b it awaits, F b holds (never,
      // for a Boolean a that is not valid).
      if (f->op() == Op::U && !a->is_boolean() && implies(m.F(b), a)) return m.F(b);
      return f;
    }
    case Op::R:
    case Op::M: {
      const Formula a = f->child(0), b = f->child(1);
      if (const auto t = SmallTables::of(a, b)) {
        if (t->implies(1, 0)) return b;
        return t->disjoint(0, 1) ? f->op() == Op::R ? m.G(b) : m.ff() : f;
      }
      if (implies(b, a)) return b;
      if (implies(b, negation(a))) return f->op() == Op::R ? m.G(b) : m.ff();
      // a R b = G b when a ⇒ G b (the dual of the rule for U; never, for a
      // Boolean a that is satisfiable).
      if (f->op() == Op::R && !a->is_boolean() && implies(a, m.G(b))) return m.G(b);
      return f;
    }
    default: return f;
  }
}

}  // namespace ltl2cbf::ltl
