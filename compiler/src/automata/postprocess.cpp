#include "ltl2cbf/automata/postprocess.hpp"

#include <algorithm>
#include <limits>

#include "ltl2cbf/automata/loop_transfer.hpp"

namespace ltl2cbf::automata {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

/// States that lie on no cycle: their acceptance mark never matters.
std::vector<bool> transient_states(const BuchiAutomaton& a) {
  std::uint32_t count = 0;
  const auto scc = strongly_connected_components(a, count);
  std::vector<bool> cyclic(count, false);
  for (std::size_t s = 0; s < a.num_states(); ++s)
    for (const BuchiEdge& e : a.edges[s])
      if (scc[e.target] == scc[s]) cyclic[scc[s]] = true;
  std::vector<bool> out(a.num_states());
  for (std::size_t s = 0; s < a.num_states(); ++s) out[s] = !cyclic[scc[s]];
  return out;
}

}  // namespace

bool has_transient_states(const BuchiAutomaton& a) {
  const auto transient = transient_states(a);
  return std::find(transient.begin(), transient.end(), true) != transient.end();
}

namespace {

/// The automaton with every state merged into its representative (edges and
/// acceptance carried over; equivalent states share their acceptance when
/// the simulation respects it).
BuchiAutomaton quotient(const BuchiAutomaton& a, const std::vector<std::uint32_t>& rep) {
  const std::size_t n = a.num_states();
  BuchiAutomaton b;
  b.propositions = a.propositions;
  b.initial = rep[a.initial];
  b.accepting = a.accepting;
  b.edges.resize(n);
  std::vector<std::size_t> edges(n, 0);
  for (std::uint32_t p = 0; p < n; ++p) edges[rep[p]] += a.edges[p].size();
  for (std::uint32_t p = 0; p < n; ++p) b.edges[p].reserve(edges[p]);
  for (std::uint32_t p = 0; p < n; ++p)
    for (const BuchiEdge& e : a.edges[p]) b.edges[rep[p]].push_back({rep[e.target], e.label});
  return b;
}

}  // namespace

BuchiAutomaton remove_useless_states(const BuchiAutomaton& a) { return remove_useless_states(BuchiAutomaton(a)); }

BuchiAutomaton remove_useless_states(BuchiAutomaton&& a) {
  const std::size_t n = a.num_states();
  std::uint32_t count = 0;
  const auto scc = strongly_connected_components(a, count);
  // Per SCC: whether it has an accepting state and an inner edge (then it
  // is useful itself), and whether it is useful (it or a successor is).
  // Buffers kept per thread: automata are pruned many times per translation.
  thread_local std::vector<char> has_acc, has_inner, useful;
  has_acc.assign(count, 0);
  has_inner.assign(count, 0);
  useful.assign(count, 0);
  for (std::uint32_t s = 0; s < n; ++s) {
    if (a.accepting[s]) has_acc[scc[s]] = 1;
    for (const BuchiEdge& e : a.edges[s])
      if (scc[e.target] == scc[s]) has_inner[scc[s]] = 1;
  }
  // SCC ids are reverse topological (successors have smaller ids): states
  // in increasing SCC order see their successors' SCCs decided.
  thread_local std::vector<std::uint32_t> by_scc, start, new_id, order;
  by_scc.resize(n);
  {
    start.assign(count + 1, 0);
    for (std::uint32_t s = 0; s < n; ++s) ++start[scc[s] + 1];
    for (std::uint32_t c = 0; c < count; ++c) start[c + 1] += start[c];
    for (std::uint32_t s = 0; s < n; ++s) by_scc[start[scc[s]]++] = s;
  }
  for (std::uint32_t s : by_scc) {
    const std::uint32_t c = scc[s];
    if (has_acc[c] && has_inner[c]) useful[c] = 1;
    for (const BuchiEdge& e : a.edges[s])
      if (scc[e.target] != c && useful[scc[e.target]]) useful[c] = 1;
  }
  if (!useful[scc[a.initial]]) return empty_automaton(std::move(a.propositions));
  // Breadth-first renumbering of the useful states reachable from the initial one.
  new_id.assign(n, kNone);
  order.assign(1, a.initial);
  new_id[a.initial] = 0;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (const BuchiEdge& e : a.edges[order[i]])
      if (useful[scc[e.target]] && new_id[e.target] == kNone) {
        new_id[e.target] = static_cast<std::uint32_t>(order.size());
        order.push_back(e.target);
      }
  BuchiAutomaton b;
  b.propositions = std::move(a.propositions);
  b.initial = 0;
  b.accepting.resize(order.size());
  b.edges.resize(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    b.accepting[i] = a.accepting[order[i]];
    auto& out = b.edges[i] = std::move(a.edges[order[i]]);
    std::erase_if(out, [&](const BuchiEdge& e) { return new_id[e.target] == kNone; });
    for (BuchiEdge& e : out) e.target = new_id[e.target];
  }
  return b;
}

namespace {

/// Removes from `sim` (row p column q at p·n + q) every pair (p, q) that
/// `covered(p, i, q)` refutes for some edge i of p, until none is removed:
/// the greatest fixpoint below the pairs allowed at the start.
template <class Covered>
void refine_to_fixpoint(const BuchiAutomaton& a, std::vector<char>& sim, Covered&& covered) {
  const std::size_t n = a.num_states();
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t p = 0; p < n; ++p)
      for (std::size_t q = 0; q < n; ++q) {
        if (p == q || !sim[p * n + q]) continue;
        for (std::size_t i = 0; i < a.edges[p].size(); ++i)
          if (!covered(p, i, q)) {
            sim[p * n + q] = 0;
            changed = true;
            break;
          }
      }
  }
}

/// Whether `work` still has room for a covering check against q's edges
/// (and takes it); an exhausted budget fails every later check.
bool spend(std::uint64_t& work, std::size_t edges) {
  if (work < edges + 1) {
    work = 0;
    return false;
  }
  work -= edges + 1;
  return true;
}

/// The greatest simulation within `sim`: q simulates p while every edge of p
/// is covered by q's edges into states that simulate its target. Shared by
/// the direct and the reverse relation. Over at most six propositions the
/// labels are truth tables and a covering check is one word operation per
/// edge of q; else cubes, with the cheap cases first.
void refine_simulation(const BuchiAutomaton& a, std::vector<char>& sim, std::uint64_t& work) {
  const std::size_t n = a.num_states();
  std::vector<std::size_t> first_edge(n + 1, 0);  // edges flattened: state p's at first_edge[p] ...
  for (std::size_t p = 0; p < n; ++p) first_edge[p + 1] = first_edge[p] + a.edges[p].size();
  bool tables = true;
  for (std::size_t p = 0; p < n && tables; ++p)
    for (const BuchiEdge& e : a.edges[p]) tables = tables && has_table(e.label);
  if (tables) {
    std::vector<std::uint64_t> table(first_edge[n]), enabled(n, 0);
    for (std::size_t p = 0; p < n; ++p)
      for (std::size_t i = 0; i < a.edges[p].size(); ++i) {
        table[first_edge[p] + i] = truth_table(a.edges[p][i].label);
        enabled[p] |= table[first_edge[p] + i];
      }
    // q reads every letter p reads, or it cannot simulate p: the cheap test
    // first, for every pair.
    for (std::size_t p = 0; p < n; ++p)
      for (std::size_t q = 0; q < n; ++q)
        if (p != q && (enabled[p] & ~enabled[q])) sim[p * n + q] = 0;
    refine_to_fixpoint(a, sim, [&](std::size_t p, std::size_t i, std::size_t q) {
      if (!spend(work, a.edges[q].size())) return false;
      const char* simulating = &sim[a.edges[p][i].target * n];
      std::uint64_t read = 0;
      for (std::size_t j = 0; j < a.edges[q].size(); ++j)
        if (simulating[a.edges[q][j].target]) read |= table[first_edge[q] + j];
      return (table[first_edge[p] + i] & ~read) == 0;
    });
    return;
  }
  // Each edge's largest letter (every proposition its label does not forbid):
  // with its smallest, a probe that no cube of the cover may miss.
  const Bits every = Bits::first(a.propositions.size());
  std::vector<Letter> largest(first_edge[n]);
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t i = 0; i < a.edges[p].size(); ++i) largest[first_edge[p] + i] = every - a.edges[p][i].label.neg;
  std::vector<Cube> cover;
  refine_to_fixpoint(a, sim, [&](std::size_t p, std::size_t i, std::size_t q) {
    if (!spend(work, a.edges[q].size())) return false;
    const BuchiEdge& e = a.edges[p][i];
    const char* simulating = &sim[e.target * n];
    cover.clear();
    bool smallest_read = false, largest_read = false;
    for (const BuchiEdge& f : a.edges[q])
      if (simulating[f.target]) {
        if (e.label.implies(f.label)) return true;
        smallest_read = smallest_read || f.label.contains(e.label.pos);
        largest_read = largest_read || f.label.contains(largest[first_edge[p] + i]);
        cover.push_back(f.label);
      }
    if (!smallest_read || !largest_read) return false;
    return implies_within(e.label, cover, work).value_or(false);
  });
}

std::vector<std::vector<bool>> as_rows(const std::vector<char>& sim, std::size_t n) {
  std::vector<std::vector<bool>> rows(n, std::vector<bool>(n));
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t q = 0; q < n; ++q) rows[p][q] = sim[p * n + q] != 0;
  return rows;
}

}  // namespace

namespace {

/// Direct simulation as a flat relation (row p column q at p·n + q).
std::vector<char> direct_relation(const BuchiAutomaton& a, std::uint64_t& work) {
  const std::size_t n = a.num_states();
  std::vector<char> sim(n * n);
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t q = 0; q < n; ++q) sim[p * n + q] = !a.accepting[p] || a.accepting[q];
  refine_simulation(a, sim, work);
  return sim;
}

/// Each state's class: its smallest equivalent state under a flat relation.
std::vector<std::uint32_t> representatives(const std::vector<char>& sim, std::size_t n) {
  std::vector<std::uint32_t> rep(n);
  for (std::uint32_t p = 0; p < n; ++p) {
    rep[p] = p;
    for (std::uint32_t q = 0; q < p; ++q)
      if (sim[p * n + q] && sim[q * n + p]) {
        rep[p] = rep[q];
        break;
      }
  }
  return rep;
}

}  // namespace

std::vector<std::vector<bool>> direct_simulation(const BuchiAutomaton& a, std::uint64_t& work) {
  return as_rows(direct_relation(a, work), a.num_states());
}

namespace {

/// Reverse simulation as a flat relation, like direct_relation().
std::vector<char> reverse_relation(const BuchiAutomaton& a, std::uint64_t& work) {
  const std::size_t n = a.num_states();
  BuchiAutomaton reversed;
  reversed.propositions = a.propositions;
  reversed.accepting = a.accepting;
  reversed.edges.resize(n);
  for (std::uint32_t p = 0; p < n; ++p)
    for (const BuchiEdge& e : a.edges[p]) reversed.edges[e.target].push_back({p, e.label});
  std::vector<char> sim(n * n);
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t q = 0; q < n; ++q)
      sim[p * n + q] = (!a.accepting[p] || a.accepting[q]) && (p != a.initial || q == a.initial);
  refine_simulation(reversed, sim, work);
  return sim;
}

/// The quotient by reverse simulation's equivalence, pruned.
BuchiAutomaton quotient_by_reverse_simulation(const BuchiAutomaton& a, std::uint64_t& work) {
  return remove_useless_states(quotient(a, representatives(reverse_relation(a, work), a.num_states())));
}

}  // namespace

std::vector<std::vector<bool>> reverse_simulation(const BuchiAutomaton& a, std::uint64_t& work) {
  return as_rows(reverse_relation(a, work), a.num_states());
}

BuchiAutomaton reverse_quotient(const BuchiAutomaton& a, std::uint64_t max_work) {
  std::uint64_t work = max_work;
  return quotient_by_reverse_simulation(a, work);
}

BuchiAutomaton reduce(BuchiAutomaton input, std::size_t max_states, std::uint64_t max_work, bool reverse,
                      bool transient_accepting) {
  BuchiAutomaton a = remove_useless_states(std::move(input));
  std::uint64_t work = max_work;
  for (int round = 0; round < 16; ++round) {
    const std::size_t n = a.num_states();
    if (n > max_states) break;
    // Acceptance of states on no cycle is free: marked accepting they are
    // simulated by more states, non-accepting they can merge with a
    // non-accepting twin (see transient_accepting in the header).
    const auto transient = transient_states(a);
    for (std::size_t s = 0; s < n; ++s)
      if (transient[s]) a.accepting[s] = transient_accepting;
    const std::vector<char> flat = direct_relation(a, work);
    const auto rep = representatives(flat, n);
    const auto sim = [&](std::uint32_t p) { return &flat[p * n]; };
    BuchiAutomaton b = quotient(a, rep);
    // Prune edges covered by edges into strictly simulating targets, or by
    // edges into the same target with a weaker label.
    std::vector<Cube> cover;
    bool letters_moved = false;  // some letter now leads to fewer targets
    for (std::uint32_t s = 0; s < n; ++s) {
      if (rep[s] != s) {
        b.edges[s].clear();
        continue;
      }
      auto& out = b.edges[s];
      std::sort(out.begin(), out.end(), [](const BuchiEdge& x, const BuchiEdge& y) {
        return x.target != y.target ? x.target < y.target : x.label < y.label;
      });
      out.erase(std::unique(
                    out.begin(), out.end(),
                    [](const BuchiEdge& x, const BuchiEdge& y) { return x.target == y.target && x.label == y.label; }),
                out.end());
      // Letters of an edge that a sibling edge into a strictly simulating
      // target also reads are removed from its label; an edge whose label a
      // sibling into the same target implies goes entirely.
      // Over at most six propositions the cover's letters are one truth
      // table: no overlap keeps the edge as it is, a full cover drops it.
      const bool tables = std::all_of(out.begin(), out.end(), [](const BuchiEdge& e) { return has_table(e.label); });
      std::vector<BuchiEdge> kept;
      for (std::size_t i = 0; i < out.size(); ++i) {
        bool same_target_cover = false;
        cover.clear();
        std::uint64_t cover_table = 0;
        for (std::size_t j = 0; j < out.size(); ++j) {
          if (i == j) continue;
          const std::uint32_t t1 = out[i].target, t2 = out[j].target;
          if (t1 == t2) {
            if (out[i].label.implies(out[j].label)) same_target_cover = true;
          } else if (sim(t1)[t2] && !sim(t2)[t1]) {
            if (tables)
              cover_table |= truth_table(out[j].label);
            else
              cover.push_back(out[j].label);
          }
        }
        if (same_target_cover) continue;
        if (tables) {
          const std::uint64_t label_table = truth_table(out[i].label);
          if ((label_table & cover_table) == 0) {
            kept.push_back(out[i]);
            continue;
          }
          if ((label_table & ~cover_table) == 0) {
            letters_moved = true;
            continue;
          }
          for (std::size_t j = 0; j < out.size(); ++j)  // a partial cover: its cubes, for the subtraction
            if (j != i && out[j].target != out[i].target && sim(out[i].target)[out[j].target] &&
                !sim(out[j].target)[out[i].target])
              cover.push_back(out[j].label);
        }
        std::vector<Cube> rest = subtract(out[i].label, cover);
        letters_moved = letters_moved || rest.size() != 1 || !(rest[0] == out[i].label);
        for (Cube& piece : rest) kept.push_back({out[i].target, piece});
      }
      out = std::move(kept);
    }
    std::size_t classes = 0;
    for (std::uint32_t s = 0; s < n; ++s) classes += rep[s] == s;
    b = remove_useless_states(std::move(b));
    // The quotient by the simulation's equivalence has no equivalent states
    // left; only moved letters or removed states can make new ones.
    const bool settled = !letters_moved && b.num_states() == classes && !reverse;
    if (reverse && b.num_states() > 1) b = quotient_by_reverse_simulation(b, work);
    const bool same = b.num_states() == a.num_states() && b.num_edges() == a.num_edges();
    std::size_t edges_a = 0, edges_b = 0;
    for (const auto& o : a.edges) edges_a += o.size();
    for (const auto& o : b.edges) edges_b += o.size();
    a = std::move(b);
    if ((same && edges_a == edges_b) || settled) {
      // Settled: loops another state takes over go (loop_transfer.hpp), and
      // the states they leave equivalent are merged by one more round.
      if (auto fewer = without_transferable_loops(a)) {
        a = std::move(*fewer);
        continue;
      }
      break;
    }
  }
  // Cosmetics: acceptance marks only where a cycle can use them.
  const auto transient = transient_states(a);
  for (std::size_t s = 0; s < a.num_states(); ++s)
    if (transient[s]) a.accepting[s] = false;
  return a;
}

std::optional<bool> languages_disjoint(const BuchiAutomaton& a, const BuchiAutomaton& b, std::uint64_t& work) {
  const std::size_t nb = b.num_states();
  if (a.num_states() * nb > (std::size_t{1} << 20)) return std::nullopt;
  // The reachable product, states numbered as found; labels are not kept
  // (only the graph and the acceptance of each side matter).
  std::vector<std::uint32_t> id(a.num_states() * nb, kNone);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  BuchiAutomaton product;
  const auto state = [&](std::uint32_t x, std::uint32_t y) {
    std::uint32_t& k = id[x * nb + y];
    if (k == kNone) {
      k = static_cast<std::uint32_t>(pairs.size());
      pairs.emplace_back(x, y);
      product.edges.emplace_back();
      product.accepting.push_back(false);
    }
    return k;
  };
  state(a.initial, b.initial);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [x, y] = pairs[k];
    for (const BuchiEdge& e : a.edges[x])
      for (const BuchiEdge& f : b.edges[y]) {
        if (work == 0) return std::nullopt;
        --work;
        if (e.label.overlaps(f.label)) {
          const std::uint32_t t = state(e.target, f.target);
          product.edges[k].push_back({t, Cube{}});
        }
      }
  }
  std::uint32_t count = 0;
  const auto scc = strongly_connected_components(product, count);
  std::vector<char> cyclic(count, 0), accepting_a(count, 0), accepting_b(count, 0);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    for (const BuchiEdge& e : product.edges[k])
      if (scc[e.target] == scc[k]) cyclic[scc[k]] = 1;
    if (a.accepting[pairs[k].first]) accepting_a[scc[k]] = 1;
    if (b.accepting[pairs[k].second]) accepting_b[scc[k]] = 1;
  }
  for (std::uint32_t c = 0; c < count; ++c)
    if (cyclic[c] && accepting_a[c] && accepting_b[c]) return false;
  return true;
}

}  // namespace ltl2cbf::automata
