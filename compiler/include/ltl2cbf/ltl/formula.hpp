// Immutable, hash-consed next-free LTL formulas.
//
// Every formula is built through a FormulaFactory, which keeps one node per
// distinct formula: equality is a pointer compare, and a formula's children
// are shared. The factory is per compilation (not global), so it is reentrant;
// formulas live as long as their factory.
//
// The factory's constructors apply only the trivial identities that keep
// the representation canonical (flattened, sorted, duplicate-free n-ary ∧/∨,
// constants absorbed, ¬¬a = a, F F a = F a, G G a = G a, ...); rewriting for
// smaller automata lives in simplify.hpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace ltl2cbf::ltl {

enum class Op : std::uint8_t {
  False,    ///< constant false
  True,     ///< constant true
  Ap,       ///< atomic proposition
  Not,      ///< negation
  And,      ///< n-ary conjunction (flattened, sorted, ≥ 2 operands)
  Or,       ///< n-ary disjunction (flattened, sorted, ≥ 2 operands)
  Xor,      ///< exclusive or
  Implies,  ///< implication
  Equiv,    ///< equivalence
  U,        ///< strong until
  R,        ///< release (dual of until)
  W,        ///< weak until
  M,        ///< strong release (dual of weak until)
  F,        ///< eventually
  G,        ///< always
};

class FormulaNode;
/// A formula is a pointer to its unique node. Compare with ==.
using Formula = const FormulaNode*;

class FormulaNode {
 public:
  Op op() const { return op_; }
  /// Creation index: unique per factory, used to sort operands canonically.
  std::uint32_t id() const { return id_; }
  const std::vector<Formula>& children() const { return children_; }
  Formula child(std::size_t i) const { return children_[i]; }
  std::size_t size() const { return children_.size(); }
  /// The name of an atomic proposition (empty otherwise).
  const std::string& name() const { return name_; }

  bool is_constant() const { return op_ == Op::True || op_ == Op::False; }
  /// True when the formula has no temporal operator.
  bool is_boolean() const { return boolean_; }
  /// A literal: an atomic proposition or its negation.
  bool is_literal() const { return op_ == Op::Ap || (op_ == Op::Not && children_[0]->op_ == Op::Ap); }
  /// Purely eventual (Etessami & Holzmann 2000): w ⊨ f implies u·w ⊨ f for every finite u.
  bool is_eventual() const { return eventual_; }
  /// Purely universal: w ⊨ f implies every suffix of w satisfies f.
  bool is_universal() const { return universal_; }
  /// Number of nodes of the formula as a tree (saturates at SIZE_MAX).
  std::size_t tree_size() const { return tree_size_; }
  /// Nesting depth (an atomic proposition has depth 1).
  std::size_t depth() const { return depth_; }

 private:
  friend class FormulaFactory;
  friend struct FormulaNodeHash;
  friend struct FormulaNodeEqual;
  FormulaNode(Op op, std::vector<Formula> children, std::string name);

  Op op_;
  std::uint32_t id_ = 0;
  bool boolean_ = true;
  bool eventual_ = false;
  bool universal_ = false;
  std::vector<Formula> children_;
  std::string name_;
  std::size_t hash_ = 0;
  std::size_t tree_size_ = 1;
  std::size_t depth_ = 1;
};

/// A node's identity without the node: the factory looks nodes up by it, so
/// that finding an existing node allocates nothing.
struct FormulaKey {
  FormulaKey(Op op, std::span<const Formula> children, std::string_view name);
  Op op;
  std::span<const Formula> children;
  std::string_view name;
  std::size_t hash;
};

struct FormulaNodeHash {
  using is_transparent = void;
  std::size_t operator()(const FormulaNode* f) const { return f->hash_; }
  std::size_t operator()(const FormulaKey& k) const { return k.hash; }
};
struct FormulaNodeEqual {
  using is_transparent = void;
  bool operator()(const FormulaNode* a, const FormulaNode* b) const;
  bool operator()(const FormulaKey& k, const FormulaNode* b) const;
  bool operator()(const FormulaNode* a, const FormulaKey& k) const { return (*this)(k, a); }
};

class FormulaFactory {
 public:
  FormulaFactory();
  FormulaFactory(const FormulaFactory&) = delete;
  FormulaFactory& operator=(const FormulaFactory&) = delete;

  Formula tt() const { return true_; }
  Formula ff() const { return false_; }
  Formula constant(bool value) const { return value ? true_ : false_; }
  Formula ap(std::string_view name);
  Formula not_(Formula f);
  Formula and_(std::vector<Formula> operands);
  Formula or_(std::vector<Formula> operands);
  Formula and_(Formula a, Formula b) { return and_(std::vector<Formula>{a, b}); }
  Formula or_(Formula a, Formula b) { return or_(std::vector<Formula>{a, b}); }
  Formula xor_(Formula a, Formula b);
  Formula implies(Formula a, Formula b);
  Formula equiv(Formula a, Formula b);
  Formula U(Formula a, Formula b);
  Formula R(Formula a, Formula b);
  Formula W(Formula a, Formula b);
  Formula M(Formula a, Formula b);
  Formula F(Formula a);
  Formula G(Formula a);
  /// Builds `op` over `children` through the constructor of that operator.
  Formula make(Op op, const std::vector<Formula>& children);
  /// Rebuilds `f` with every child replaced by `fn(child)`.
  template <class Fn>
  Formula map(Formula f, Fn&& fn) {
    if (f->size() == 0) return f;
    std::vector<Formula> kids;
    kids.reserve(f->size());
    bool same = true;
    for (Formula c : f->children()) {
      kids.push_back(fn(c));
      same &= kids.back() == c;
    }
    return same ? f : make(f->op(), kids);  // a node's own children rebuild the node
  }

  /// Number of distinct nodes created so far.
  std::size_t node_count() const { return nodes_.size(); }

 private:
  Formula unique(Op op, std::span<const Formula> children, std::string_view name = {});
  Formula unique(Op op, std::initializer_list<Formula> children) {
    return unique(op, std::span<const Formula>(children.begin(), children.size()));
  }
  Formula nary(Op op, std::vector<Formula> operands);

  std::deque<FormulaNode> nodes_;
  std::unordered_set<const FormulaNode*, FormulaNodeHash, FormulaNodeEqual> table_;
  Formula true_ = nullptr;
  Formula false_ = nullptr;
};

/// Atomic propositions of `f` in order of first occurrence (left to right).
std::vector<Formula> atomic_propositions(Formula f);

}  // namespace ltl2cbf::ltl
