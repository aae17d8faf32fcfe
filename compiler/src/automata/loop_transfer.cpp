#include "ltl2cbf/automata/loop_transfer.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <span>
#include <vector>

namespace ltl2cbf::automata {
namespace {

/// Larger automata are left as they are: the check is quadratic in the
/// sources of a state, and the residues it closes are small. So are the
/// smallest, as merging leaves them (translate.cpp): most automata are, and
/// with them left out no automaton of the patterns or random500.csv changes.
constexpr std::size_t kMostStates = 16;
constexpr std::size_t kFewestStates = 4;

/// The cubes of the edges from `from` to `to`.
void label_between(const BuchiAutomaton& a, std::uint32_t from, std::uint32_t to, std::vector<Cube>& out) {
  out.clear();
  for (const BuchiEdge& e : a.edges[from])
    if (e.target == to) out.push_back(e.label);
}

/// The letters of the edges from `from` to `to` as one truth table
/// (cube.hpp); nothing when a cube mentions a proposition past the table's.
std::optional<std::uint64_t> table_between(const BuchiAutomaton& a, std::uint32_t from, std::uint32_t to) {
  std::uint64_t table = 0;
  for (const BuchiEdge& e : a.edges[from]) {
    if (e.target != to) continue;
    if (!has_table(e.label)) return std::nullopt;
    table |= truth_table(e.label);
  }
  return table;
}

/// takes_over() on truth tables; nothing when some label has none.
std::optional<bool> takes_over_by_tables(const BuchiAutomaton& a, std::uint32_t t, std::uint32_t u,
                                         std::span<const std::uint32_t> sources) {
  const auto loop = table_between(a, t, t), stay = table_between(a, u, u), step = table_between(a, u, t);
  if (!loop || !stay || !step) return std::nullopt;
  if ((*loop & ~*stay) != 0 || (*loop & ~*step) != 0) return false;
  for (std::uint32_t q : sources) {
    const auto enter_t = table_between(a, q, t), enter_u = table_between(a, q, u);
    if (!enter_t || !enter_u) return std::nullopt;
    if ((*enter_t & ~*enter_u) != 0) return false;
  }
  return true;
}

/// Whether u can take over t's loop, given the sources of edges into t, each
/// of which has an edge into u.
bool takes_over(const BuchiAutomaton& a, std::uint32_t t, std::uint32_t u, std::span<const std::uint32_t> sources) {
  if (a.accepting[t] && !a.accepting[u]) return false;
  if (const auto quick = takes_over_by_tables(a, t, u, sources)) return *quick;
  std::vector<Cube> loop, label;
  label_between(a, t, t, loop);
  label_between(a, u, u, label);
  for (const Cube& c : loop)
    if (!implies(c, label)) return false;
  label_between(a, u, t, label);
  for (const Cube& c : loop)
    if (!implies(c, label)) return false;
  for (std::uint32_t q : sources) {
    label_between(a, q, u, label);
    for (const BuchiEdge& e : a.edges[q])
      if (e.target == t && !implies(e.label, label)) return false;
  }
  return true;
}

bool has_loop(const BuchiAutomaton& a, std::uint32_t s) {
  return std::any_of(a.edges[s].begin(), a.edges[s].end(), [&](const BuchiEdge& e) { return e.target == s; });
}

}  // namespace

std::optional<BuchiAutomaton> without_transferable_loops(const BuchiAutomaton& a) {
  const std::uint32_t n = static_cast<std::uint32_t>(a.num_states());
  if (n > kMostStates || n < kFewestStates) return std::nullopt;
  // Only a state with a loop can take over a loop: most automata have fewer
  // than two such states, and cost no more.
  std::uint32_t looping = 0;  // bit s: state s has a self-loop
  for (std::uint32_t s = 0; s < n; ++s) looping |= std::uint32_t{has_loop(a, s)} << s;
  if (std::popcount(looping) < 2) return std::nullopt;
  // The sources of the edges into each state, self-loops aside (removing
  // loops does not change them).
  std::array<std::uint32_t, kMostStates> into{};
  std::array<std::uint32_t, kMostStates> sources_of{};
  for (std::uint32_t q = 0; q < n; ++q)
    for (const BuchiEdge& e : a.edges[q])
      if (e.target != q) into[e.target] |= std::uint32_t{1} << q;

  std::optional<BuchiAutomaton> out;
  for (std::uint32_t t = 0; t < n; ++t) {
    if (t == a.initial || !(looping >> t & 1)) continue;
    std::size_t k = 0;
    for (std::uint32_t m = into[t]; m; m &= m - 1) sources_of[k++] = static_cast<std::uint32_t>(std::countr_zero(m));
    const std::span<const std::uint32_t> sources(sources_of.data(), k);
    const BuchiAutomaton& now = out ? *out : a;
    for (std::uint32_t u : sources) {
      // First without labels: u loops, and every other source of t enters u.
      const std::uint32_t others = into[t] & ~(std::uint32_t{1} << u);
      if (!(looping >> u & 1) || (others & ~into[u]) != 0 || !takes_over(now, t, u, sources)) continue;
      if (!out) out = a;
      std::erase_if(out->edges[t], [&](const BuchiEdge& e) { return e.target == t; });
      looping &= ~(std::uint32_t{1} << t);  // it can take over no loop now
      break;
    }
  }
  return out;
}

}  // namespace ltl2cbf::automata
