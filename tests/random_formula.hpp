// Test helper: random formulas and words from a fixed seed, so every run
// draws the same cases.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "ltl2cbf/ltl/evaluate.hpp"
#include "ltl2cbf/ltl/formula.hpp"

namespace ltl2cbf::testing {

/// A random formula of exactly `size` nodes (as a tree; the factory's
/// identities may shrink it) over p0..p{props-1}, using every operator.
inline ltl::Formula random_formula(ltl::FormulaFactory& m, std::mt19937_64& rng, int size, int props) {
  using ltl::Op;
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  if (size <= 1) {
    const int k = pick(props + 1);
    if (k == props) return pick(2) ? m.tt() : m.ff();
    return m.ap("p" + std::to_string(k));
  }
  if (size == 2) {
    static const Op unary[] = {Op::Not, Op::F, Op::G};
    return m.make(unary[pick(3)], {random_formula(m, rng, 1, props)});
  }
  static const Op ops[] = {Op::Not, Op::F, Op::G, Op::And, Op::Or, Op::Xor, Op::Implies, Op::Equiv,
                           Op::U,   Op::R, Op::W, Op::M,   Op::U,  Op::R,   Op::And,     Op::Or};
  const Op op = ops[pick(16)];
  if (op == Op::Not || op == Op::F || op == Op::G) return m.make(op, {random_formula(m, rng, size - 1, props)});
  const int left = 1 + pick(size - 2);
  ltl::Formula a = random_formula(m, rng, left, props);
  ltl::Formula b = random_formula(m, rng, size - 1 - left, props);
  return m.make(op, {a, b});
}

inline ltl::LassoWord random_word(std::mt19937_64& rng, int props, int max_prefix = 4, int max_cycle = 4) {
  ltl::LassoWord w;
  auto letter = [&] {
    Bits l;
    for (int k = 0; k < props; k += 64) {
      const std::uint64_t bits = rng();
      for (int b = 0; b < 64 && k + b < props; ++b)
        if (bits >> b & 1) l.set(static_cast<std::size_t>(k + b));
    }
    return l;
  };
  const int p = static_cast<int>(rng() % static_cast<unsigned>(max_prefix + 1));
  const int c = 1 + static_cast<int>(rng() % static_cast<unsigned>(max_cycle));
  for (int i = 0; i < p; ++i) w.prefix.push_back(letter());
  for (int i = 0; i < c; ++i) w.cycle.push_back(letter());
  return w;
}

inline std::vector<std::string> prop_names(int props) {
  std::vector<std::string> names;
  for (int i = 0; i < props; ++i) names.push_back("p" + std::to_string(i));
  return names;
}

}  // namespace ltl2cbf::testing
