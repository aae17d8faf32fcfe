#include "ltl2cbf/automata/prime_labels.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <utility>
#include <vector>

namespace ltl2cbf::automata {
namespace {

// A label is written as its primes (its Blake canonical form) when no cube
// has the letters of another and the consensus of every two cubes that clash
// in one proposition has the letters of some cube (Quine 1955). The checks
// below look for a pair that shows otherwise.

/// Whether the label of `target` is not written as its primes.
bool group_not_prime(const std::vector<BuchiEdge>& edges, std::uint32_t target) {
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      if (edges[i].target != target || edges[j].target != target) continue;
      const Cube& a = edges[i].label;
      const Cube& b = edges[j].label;
      if (a.implies(b) || b.implies(a)) return true;
      const Bits clash = (a.pos & b.neg) | (a.neg & b.pos);
      if (clash.count() != 1) continue;
      const Cube c{(a.pos | b.pos) - clash, (a.neg | b.neg) - clash};
      if (std::none_of(edges.begin(), edges.end(),
                       [&](const BuchiEdge& e) { return e.target == target && c.implies(e.label); }))
        return true;
    }
  return false;
}

/// A cube over the first 64 propositions, as two words.
struct SmallCube {
  std::uint64_t pos = 0, neg = 0;
  SmallCube() = default;
  explicit SmallCube(const Cube& c) : pos(c.pos.word(0)), neg(c.neg.word(0)) {}
  SmallCube(std::uint64_t p, std::uint64_t n) : pos(p), neg(n) {}
  bool implies(const SmallCube& o) const { return (o.pos & ~pos) == 0 && (o.neg & ~neg) == 0; }
  /// Cube's order (Bits of one word compare as integers).
  bool operator<(const SmallCube& o) const { return pos != o.pos ? pos < o.pos : neg < o.neg; }
  bool operator==(const SmallCube&) const = default;
};

/// At most this many edges in a state, and cubes in a label on the way to
/// its primes, for the rewrite on words; beyond, the general one.
constexpr std::size_t kSmall = 32;

/// A label of small cubes, in a fixed buffer.
struct SmallLabel {
  std::array<SmallCube, kSmall> cube;
  std::size_t size = 0;

  /// Adds c unless a cube has its letters, dropping the cubes that have c's;
  /// whether it was added. `full` is set when there was no room.
  bool absorb(const SmallCube& c, bool& full) {
    for (std::size_t k = 0; k < size; ++k)
      if (c.implies(cube[k])) return false;
    std::size_t n = 0;
    for (std::size_t k = 0; k < size; ++k)
      if (!cube[k].implies(c)) cube[n++] = cube[k];
    size = n;
    if (size == kSmall) {
      full = true;
      return false;
    }
    cube[size++] = c;
    return true;
  }

  /// prime_implicants() on words; false when the buffer is too small.
  bool to_primes() {
    bool full = false;
    SmallLabel given = *this;
    size = 0;
    for (std::size_t k = 0; k < given.size; ++k) absorb(given.cube[k], full);
    for (bool grew = true; grew && !full;) {
      grew = false;
      for (std::size_t i = 0; i < size && !grew; ++i)
        for (std::size_t j = i + 1; j < size && !grew; ++j) {
          const std::uint64_t clash = (cube[i].pos & cube[j].neg) | (cube[i].neg & cube[j].pos);
          if (std::popcount(clash) != 1) continue;
          const SmallCube c((cube[i].pos | cube[j].pos) & ~clash, (cube[i].neg | cube[j].neg) & ~clash);
          grew = absorb(c, full);
        }
    }
    std::sort(cube.begin(), cube.begin() + static_cast<std::ptrdiff_t>(size));
    return !full;
  }
};

/// group_not_prime for some target, on words, for states whose cubes all
/// mention only the first 64 propositions.
bool small_state_not_prime(const std::vector<BuchiEdge>& edges) {
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      const std::uint32_t target = edges[i].target;
      if (edges[j].target != target) continue;
      const SmallCube a(edges[i].label), b(edges[j].label);
      if (a.implies(b) || b.implies(a)) return true;
      const std::uint64_t clash = (a.pos & b.neg) | (a.neg & b.pos);
      if (std::popcount(clash) != 1) continue;
      const SmallCube c((a.pos | b.pos) & ~clash, (a.neg | b.neg) & ~clash);
      if (std::none_of(edges.begin(), edges.end(),
                       [&](const BuchiEdge& e) { return e.target == target && c.implies(SmallCube(e.label)); }))
        return true;
    }
  return false;
}

/// rewrite_state() for states of at most kSmall edges whose cubes mention only
/// the first 64 propositions: on words, without allocating beyond `edges`.
/// False (and nothing changed) when a label has too many primes for it.
bool rewrite_small_state(std::vector<BuchiEdge>& edges) {
  thread_local std::vector<BuchiEdge> out;
  out.clear();
  std::array<std::pair<std::uint32_t, bool>, kSmall> rewritten;  // per target seen: whether its label was
  std::size_t targets = 0;
  for (const BuchiEdge& e : edges) {
    std::size_t t = 0;
    while (t < targets && rewritten[t].first != e.target) ++t;
    if (t < targets) {
      if (!rewritten[t].second) out.push_back(e);
      continue;
    }
    SmallLabel label;
    for (const BuchiEdge& f : edges)
      if (f.target == e.target) label.cube[label.size++] = SmallCube(f.label);
    SmallLabel given = label;
    std::sort(given.cube.begin(), given.cube.begin() + static_cast<std::ptrdiff_t>(given.size));
    if (!label.to_primes()) return false;
    const bool same = label.size == given.size &&
                      std::equal(label.cube.begin(), label.cube.begin() + static_cast<std::ptrdiff_t>(label.size),
                                 given.cube.begin());
    rewritten[targets++] = {e.target, !same};
    if (same) {
      out.push_back(e);
      continue;
    }
    for (std::size_t k = 0; k < label.size; ++k) out.push_back({e.target, Cube{label.cube[k].pos, label.cube[k].neg}});
  }
  edges.assign(out.begin(), out.end());
  return true;
}

/// Whether some pair's label is not written as its primes. No allocation.
bool needs_rewrite(const std::vector<BuchiEdge>& edges) {
  const auto small = [](const BuchiEdge& e) { return e.label.pos.words() == 1 && e.label.neg.words() == 1; };
  if (std::all_of(edges.begin(), edges.end(), small)) return small_state_not_prime(edges);
  for (std::size_t i = 0; i < edges.size(); ++i)
    if (group_not_prime(edges, edges[i].target)) return true;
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
  for (std::vector<BuchiEdge>& edges : a.edges) {
    if (!needs_rewrite(edges)) continue;
    const bool small = edges.size() <= kSmall && std::all_of(edges.begin(), edges.end(), [](const BuchiEdge& e) {
                         return e.label.pos.words() == 1 && e.label.neg.words() == 1;
                       });
    if (!small || !rewrite_small_state(edges)) rewrite_state(edges);
  }
  return a;
}

}  // namespace ltl2cbf::automata
