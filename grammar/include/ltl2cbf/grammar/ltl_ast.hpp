// Syntax tree of an LTL formula as written, with source positions. Produced by
// parse_ltl (ltl_grammar.hpp); turned into hash-consed formulas by ltl/parse.hpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ltl2cbf::grammar {

enum class LtlOp : std::uint8_t {
  False,
  True,
  Ap,
  Not,
  And,
  Or,
  Xor,
  Implies,
  Equiv,
  U,
  R,
  W,
  M,
  F,
  G,
};

/// One node. And/Or are n-ary (a chain `a & b & c` is one node, so long
/// chains stay shallow); every other operator has its written arity.
struct LtlNode {
  LtlOp op = LtlOp::True;
  std::string name;  ///< the proposition's name, without quotes (Ap only)
  std::vector<LtlNode> children;
  std::size_t begin = 0;  ///< byte offset of the node's first character
  std::size_t end = 0;    ///< byte offset one past its last character
  std::size_t depth = 1;  ///< nesting depth of the subtree
};

}  // namespace ltl2cbf::grammar
