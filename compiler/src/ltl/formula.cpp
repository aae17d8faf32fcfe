#include "ltl2cbf/ltl/formula.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <unordered_set>

namespace ltl2cbf::ltl {
namespace {

std::size_t mix(std::size_t h, std::size_t v) { return h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2)); }

std::size_t saturating_add(std::size_t a, std::size_t b) {
  return a > std::numeric_limits<std::size_t>::max() - b ? std::numeric_limits<std::size_t>::max() : a + b;
}

}  // namespace

FormulaKey::FormulaKey(Op op_, std::span<const Formula> children_, std::string_view name_)
    : op(op_), children(children_), name(name_) {
  std::size_t h = mix(static_cast<std::size_t>(op), name.empty() ? 0 : std::hash<std::string_view>{}(name));
  for (Formula c : children) h = mix(h, c->id());
  hash = h;
}

FormulaNode::FormulaNode(Op op, std::vector<Formula> children, std::string name)
    : op_(op), children_(std::move(children)), name_(std::move(name)) {
  hash_ = FormulaKey(op_, children_, name_).hash;
}

bool FormulaNodeEqual::operator()(const FormulaNode* a, const FormulaNode* b) const {
  return a->op_ == b->op_ && a->name_ == b->name_ && a->children_ == b->children_;
}

bool FormulaNodeEqual::operator()(const FormulaKey& k, const FormulaNode* b) const {
  return k.op == b->op_ && k.name == b->name_ &&
         std::equal(k.children.begin(), k.children.end(), b->children_.begin(), b->children_.end());
}

FormulaFactory::FormulaFactory() {
  false_ = unique(Op::False, {});
  true_ = unique(Op::True, {});
}

Formula FormulaFactory::unique(Op op, std::span<const Formula> children, std::string_view name) {
  const FormulaKey key(op, children, name);
  if (auto it = table_.find(key); it != table_.end()) return *it;
  FormulaNode& n =
      nodes_.emplace_back(FormulaNode(op, std::vector<Formula>(children.begin(), children.end()), std::string(name)));
  n.id_ = static_cast<std::uint32_t>(nodes_.size() - 1);
  // Derived properties (Etessami & Holzmann, "Optimizing Büchi automata",
  // CONCUR 2000, §4: purely eventual and purely universal formulas).
  bool all_eventual = true, all_universal = true, all_boolean = true;
  std::size_t size = 1, depth = 0;
  for (Formula c : n.children_) {
    all_eventual &= c->eventual_;
    all_universal &= c->universal_;
    all_boolean &= c->boolean_;
    size = saturating_add(size, c->tree_size_);
    depth = std::max(depth, c->depth_);
  }
  n.tree_size_ = size;
  n.depth_ = depth + 1;
  switch (op) {
    case Op::True:
    case Op::False: n.eventual_ = n.universal_ = true; break;
    case Op::Ap: break;
    case Op::Not:
    case Op::Xor:
    case Op::Implies:
    case Op::Equiv:
      n.boolean_ = all_boolean;
      n.eventual_ = n.universal_ = false;
      break;
    case Op::And:
    case Op::Or:
      n.boolean_ = all_boolean;
      n.eventual_ = all_eventual;
      n.universal_ = all_universal;
      break;
    case Op::F:
      n.boolean_ = false;
      n.eventual_ = true;
      n.universal_ = n.children_[0]->universal_;
      break;
    case Op::G:
      n.boolean_ = false;
      n.universal_ = true;
      n.eventual_ = n.children_[0]->eventual_;
      break;
    case Op::U:
    case Op::M:
      n.boolean_ = false;
      n.eventual_ = n.children_[1]->eventual_;  // a U b ≡ b when b is eventual
      n.universal_ = false;
      break;
    case Op::R:
    case Op::W:
      n.boolean_ = false;
      n.universal_ = n.children_[1]->universal_;  // a R b ≡ b when b is universal
      n.eventual_ = false;
      break;
  }
  table_.insert(&n);
  return &n;
}

Formula FormulaFactory::ap(std::string_view name) { return unique(Op::Ap, {}, name); }

Formula FormulaFactory::not_(Formula f) {
  if (f == true_) return false_;
  if (f == false_) return true_;
  if (f->op() == Op::Not) return f->child(0);
  return unique(Op::Not, {f});
}

Formula FormulaFactory::nary(Op op, std::vector<Formula> operands) {
  const Formula absorbing = op == Op::And ? false_ : true_;
  const Formula neutral = op == Op::And ? true_ : false_;
  std::vector<Formula> flat;
  flat.reserve(operands.size());
  for (Formula f : operands) {
    if (f == absorbing) return absorbing;
    if (f == neutral) continue;
    if (f->op() == op)
      flat.insert(flat.end(), f->children().begin(), f->children().end());
    else
      flat.push_back(f);
  }
  std::sort(flat.begin(), flat.end(), [](Formula a, Formula b) { return a->id() < b->id(); });
  flat.erase(std::unique(flat.begin(), flat.end()), flat.end());
  // a ∧ ¬a = false, a ∨ ¬a = true.
  for (Formula f : flat)
    if (f->op() == Op::Not && std::binary_search(flat.begin(), flat.end(), f->child(0),
                                                 [](Formula a, Formula b) { return a->id() < b->id(); }))
      return absorbing;
  if (flat.empty()) return neutral;
  if (flat.size() == 1) return flat[0];
  return unique(op, flat);
}

Formula FormulaFactory::and_(std::vector<Formula> operands) { return nary(Op::And, std::move(operands)); }
Formula FormulaFactory::or_(std::vector<Formula> operands) { return nary(Op::Or, std::move(operands)); }

Formula FormulaFactory::xor_(Formula a, Formula b) {
  if (a == b) return false_;
  if (a == false_) return b;
  if (b == false_) return a;
  if (a == true_) return not_(b);
  if (b == true_) return not_(a);
  if (b->id() < a->id()) std::swap(a, b);
  return unique(Op::Xor, {a, b});
}

Formula FormulaFactory::implies(Formula a, Formula b) {
  if (a == true_) return b;
  if (a == false_ || b == true_ || a == b) return true_;
  if (b == false_) return not_(a);
  return unique(Op::Implies, {a, b});
}

Formula FormulaFactory::equiv(Formula a, Formula b) {
  if (a == b) return true_;
  if (a == true_) return b;
  if (b == true_) return a;
  if (a == false_) return not_(b);
  if (b == false_) return not_(a);
  if (b->id() < a->id()) std::swap(a, b);
  return unique(Op::Equiv, {a, b});
}

Formula FormulaFactory::U(Formula a, Formula b) {
  if (b == true_ || b == false_ || a == false_ || a == b) return b;
  if (a == true_) return F(b);
  return unique(Op::U, {a, b});
}

Formula FormulaFactory::R(Formula a, Formula b) {
  if (b == true_ || b == false_ || a == true_ || a == b) return b;
  if (a == false_) return G(b);
  return unique(Op::R, {a, b});
}

Formula FormulaFactory::W(Formula a, Formula b) {
  if (b == true_ || a == true_) return true_;
  if (a == false_ || a == b) return b;
  if (b == false_) return G(a);
  return unique(Op::W, {a, b});
}

Formula FormulaFactory::M(Formula a, Formula b) {
  if (b == false_ || a == false_) return false_;
  if (a == true_ || a == b) return b;
  if (b == true_) return F(a);
  return unique(Op::M, {a, b});
}

Formula FormulaFactory::F(Formula a) {
  if (a->is_constant() || a->op() == Op::F) return a;
  return unique(Op::F, {a});
}

Formula FormulaFactory::G(Formula a) {
  if (a->is_constant() || a->op() == Op::G) return a;
  return unique(Op::G, {a});
}

Formula FormulaFactory::make(Op op, const std::vector<Formula>& c) {
  switch (op) {
    case Op::False: return false_;
    case Op::True: return true_;
    case Op::Ap: return nullptr;  // an AP has no children: use ap()
    case Op::Not: return not_(c[0]);
    case Op::And: return and_(c);
    case Op::Or: return or_(c);
    case Op::Xor: return xor_(c[0], c[1]);
    case Op::Implies: return implies(c[0], c[1]);
    case Op::Equiv: return equiv(c[0], c[1]);
    case Op::U: return U(c[0], c[1]);
    case Op::R: return R(c[0], c[1]);
    case Op::W: return W(c[0], c[1]);
    case Op::M: return M(c[0], c[1]);
    case Op::F: return F(c[0]);
    case Op::G: return G(c[0]);
  }
  return nullptr;
}

std::vector<Formula> atomic_propositions(Formula f) {
  std::vector<Formula> out;
  std::unordered_set<Formula> seen;
  std::vector<Formula> stack{f};
  std::unordered_set<Formula> visited;
  // Iterative pre-order, children left to right.
  while (!stack.empty()) {
    Formula g = stack.back();
    stack.pop_back();
    if (!visited.insert(g).second) continue;
    if (g->op() == Op::Ap) {
      if (seen.insert(g).second) out.push_back(g);
      continue;
    }
    for (auto it = g->children().rbegin(); it != g->children().rend(); ++it) stack.push_back(*it);
  }
  return out;
}

std::string_view op_name(Op op) {
  switch (op) {
    case Op::False: return "0";
    case Op::True: return "1";
    case Op::Ap: return "ap";
    case Op::Not: return "!";
    case Op::And: return "&";
    case Op::Or: return "|";
    case Op::Xor: return "xor";
    case Op::Implies: return "->";
    case Op::Equiv: return "<->";
    case Op::U: return "U";
    case Op::R: return "R";
    case Op::W: return "W";
    case Op::M: return "M";
    case Op::F: return "F";
    case Op::G: return "G";
  }
  return "?";
}

}  // namespace ltl2cbf::ltl
