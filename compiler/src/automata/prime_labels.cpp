#include "ltl2cbf/automata/prime_labels.hpp"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <utility>
#include <vector>

namespace ltl2cbf::automata {
namespace {

// A label is written as its primes (its Blake canonical form) when no cube
// has the letters of another and the consensus of every two cubes that clash
// in one proposition has the letters of some cube (Quine 1955). The check
// looks for a pair that shows otherwise; it runs on every state, so cubes
// over the first 64 propositions are compared as words.

/// A cube over the first 64 propositions, as two words.
struct SmallCube {
  std::uint64_t pos, neg;
  bool implies(const SmallCube& o) const { return (o.pos & ~pos) == 0 && (o.neg & ~neg) == 0; }
};
SmallCube small(const Cube& c) { return {c.pos.word(0), c.neg.word(0)}; }
std::size_t ones(std::uint64_t w) { return static_cast<std::size_t>(std::popcount(w)); }
std::size_t ones(const Bits& b) { return b.count(); }
std::uint64_t without(std::uint64_t a, std::uint64_t b) { return a & ~b; }
Bits without(const Bits& a, const Bits& b) { return a - b; }

/// Whether the label of `target` (cube i of edge i, through `as`: Cube or
/// SmallCube) is not written as its primes.
template <class As>
bool not_prime(const std::vector<BuchiEdge>& edges, std::uint32_t target, As as) {
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (edges[i].target != target) continue;
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      if (edges[j].target != target) continue;
      const auto a = as(edges[i].label), b = as(edges[j].label);
      if (a.implies(b) || b.implies(a)) return true;
      const auto clash = (a.pos & b.neg) | (a.neg & b.pos);
      if (ones(clash) != 1) continue;
      const decltype(a) c{without(a.pos | b.pos, clash), without(a.neg | b.neg, clash)};
      if (std::none_of(edges.begin(), edges.end(),
                       [&](const BuchiEdge& e) { return e.target == target && c.implies(as(e.label)); }))
        return true;
    }
  }
  return false;
}

bool group_not_prime(const std::vector<BuchiEdge>& edges, std::uint32_t target) {
  const bool words = std::all_of(edges.begin(), edges.end(), [](const BuchiEdge& e) {
    return e.label.pos.words() == 1 && e.label.neg.words() == 1;
  });
  return words ? not_prime(edges, target, small) : not_prime(edges, target, [](const Cube& c) { return c; });
}

/// Whether some pair's label is not written as its primes. No allocation.
bool needs_rewrite(const std::vector<BuchiEdge>& edges) {
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (std::size_t j = i + 1; j < edges.size(); ++j)
      if (edges[i].target == edges[j].target) {
        if (group_not_prime(edges, edges[i].target)) return true;
        break;  // edge i's pair is decided
      }
  return false;
}

/// The edges of one state, each pair's label that is not written as its
/// primes replaced by them at the place of its first edge.
void rewrite_state(std::vector<BuchiEdge>& edges) {
  std::vector<BuchiEdge> out;
  std::vector<std::uint32_t> seen;
  for (const BuchiEdge& e : edges) {
    const bool first = std::find(seen.begin(), seen.end(), e.target) == seen.end();
    if (first) seen.push_back(e.target);
    if (!group_not_prime(edges, e.target)) {
      out.push_back(e);
      continue;
    }
    if (!first) continue;  // the pair's primes are out already
    std::vector<Cube> cubes;
    for (const BuchiEdge& f : edges)
      if (f.target == e.target) cubes.push_back(f.label);
    const std::size_t given = cubes.size();
    std::optional<std::vector<Cube>> primes = prime_implicants(cubes, 4 * given + 8);
    if (!primes) primes = std::move(cubes);  // too many primes to list: as it was
    for (const Cube& c : *primes) out.push_back({e.target, c});
  }
  edges = std::move(out);
}

}  // namespace

BuchiAutomaton with_prime_labels(BuchiAutomaton a) {
  for (std::vector<BuchiEdge>& edges : a.edges)
    if (needs_rewrite(edges)) rewrite_state(edges);
  return a;
}

}  // namespace ltl2cbf::automata
