#include "ltl2cbf/automata/loop_transfer.hpp"

#include <algorithm>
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

/// Whether u can take over t's loop, given the sources of edges into t.
bool takes_over(const BuchiAutomaton& a, std::uint32_t t, std::uint32_t u, std::span<const std::uint32_t> sources) {
  if (a.accepting[t] && !a.accepting[u]) return false;
  // First without labels: every source of t must have an edge into u.
  for (std::uint32_t q : sources)
    if (q != u && std::none_of(a.edges[q].begin(), a.edges[q].end(), [&](const BuchiEdge& e) { return e.target == u; }))
      return false;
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
  // than two such states besides the initial one, and cost no more.
  thread_local std::vector<char> looping;
  looping.assign(n, 0);
  std::uint32_t loops = 0;
  for (std::uint32_t s = 0; s < n; ++s) loops += looping[s] = has_loop(a, s);
  if (loops < 2) return std::nullopt;
  // Sources of the edges into each state (self-loops aside), as ranges of one
  // array; removing loops does not change them.
  thread_local std::vector<std::uint32_t> start, source, last, fill;
  start.assign(n + 1, 0);
  last.assign(n, UINT32_MAX);
  for (std::uint32_t q = 0; q < n; ++q)
    for (const BuchiEdge& e : a.edges[q])
      if (e.target != q && last[e.target] != q) last[e.target] = q, ++start[e.target + 1];
  for (std::uint32_t s = 0; s < n; ++s) start[s + 1] += start[s];
  source.resize(start[n]);
  fill.assign(start.begin(), start.end() - 1);
  std::fill(last.begin(), last.end(), UINT32_MAX);
  for (std::uint32_t q = 0; q < n; ++q)
    for (const BuchiEdge& e : a.edges[q])
      if (e.target != q && last[e.target] != q) last[e.target] = q, source[fill[e.target]++] = q;

  std::optional<BuchiAutomaton> out;
  for (std::uint32_t t = 0; t < n; ++t) {
    if (t == a.initial || !looping[t]) continue;
    const std::span<const std::uint32_t> sources(source.data() + start[t], start[t + 1] - start[t]);
    const BuchiAutomaton& now = out ? *out : a;
    for (std::uint32_t u : sources) {
      if (!looping[u] || !takes_over(now, t, u, sources)) continue;
      if (!out) out = a;
      std::erase_if(out->edges[t], [&](const BuchiEdge& e) { return e.target == t; });
      looping[t] = 0;  // it can take over no loop now
      break;
    }
  }
  return out;
}

}  // namespace ltl2cbf::automata
