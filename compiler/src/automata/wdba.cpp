#include "ltl2cbf/automata/wdba.hpp"

#include <algorithm>
#include <bit>
#include <map>
#include <unordered_map>

#include "ltl2cbf/support/flat_map.hpp"

namespace ltl2cbf::automata {
namespace {

Bits label_variables(const BuchiAutomaton& a) {
  Bits v;
  for (const auto& out : a.edges)
    for (const BuchiEdge& e : out) v |= e.label.variables();
  return v;
}

/// Every letter over `vars` (the other propositions false), in binary order.
std::vector<Letter> letters_over(const std::vector<std::size_t>& vars) {
  std::vector<Letter> out(std::size_t{1} << vars.size());
  for (std::size_t k = 0; k < out.size(); ++k)
    for (std::size_t i = 0; i < vars.size(); ++i)
      if ((k >> i) & 1U) out[k].set(vars[i]);
  return out;
}

/// Cubes for the letters [begin, end) of letters_over(vars) (a range fixed
/// on the variables from `depth` up, `prefix` their cube), grouped by their
/// target: the largest ranges with one target become one cube each (the
/// leaves of a decision tree on the highest variable first), linear in the
/// letters where a DNF of their minterms would be quadratic to simplify.
void shannon_cover(const std::vector<std::uint32_t>& targets, const std::vector<std::size_t>& vars, std::size_t begin,
                   std::size_t end, std::size_t depth, const Cube& prefix,
                   std::map<std::uint32_t, std::vector<Cube>>& out) {
  if (std::all_of(targets.begin() + static_cast<std::ptrdiff_t>(begin),
                  targets.begin() + static_cast<std::ptrdiff_t>(end),
                  [&](std::uint32_t t) { return t == targets[begin]; })) {
    out[targets[begin]].push_back(prefix);
    return;
  }
  const std::size_t mid = begin + (end - begin) / 2;  // variable depth-1 false below mid, true above
  shannon_cover(targets, vars, begin, mid, depth - 1, prefix & Cube::literal(vars[depth - 1], false), out);
  shannon_cover(targets, vars, mid, end, depth - 1, prefix & Cube::literal(vars[depth - 1], true), out);
}

/// Whether some run of `a` from the initial state visits an accepting state
/// infinitely often (every state reachable, as the products below build them).
bool has_accepting_cycle(const BuchiAutomaton& a) {
  std::uint32_t count = 0;
  const auto scc = strongly_connected_components(a, count);
  std::vector<bool> inner(count, false), acc(count, false);
  for (std::uint32_t s = 0; s < a.num_states(); ++s) {
    if (a.accepting[s]) acc[scc[s]] = true;
    for (const BuchiEdge& e : a.edges[s])
      if (scc[e.target] == scc[s]) inner[scc[s]] = true;
  }
  for (std::uint32_t c = 0; c < count; ++c)
    if (inner[c] && acc[c]) return true;
  return false;
}

/// States of a product built breadth-first from its initial pair; ids in a
/// dense table (the factors are small: minimize_wdba's limits bound them).
class PairNumbering {
 public:
  PairNumbering(std::size_t left, std::size_t right) : right_(right), ids_(left * right, kUnset) {}
  /// The id of (p, q), creating it (and its state in `out`) if new.
  std::uint32_t id(std::uint32_t p, std::uint32_t q, BuchiAutomaton& out) {
    std::uint32_t& slot = ids_[p * right_ + q];
    if (slot == kUnset) {
      slot = static_cast<std::uint32_t>(pairs_.size());
      pairs_.emplace_back(p, q);
      out.accepting.push_back(false);
      out.edges.emplace_back();
    }
    return slot;
  }
  std::pair<std::uint32_t, std::uint32_t> pair(std::size_t id) const { return pairs_[id]; }
  std::size_t size() const { return pairs_.size(); }

 private:
  static constexpr std::uint32_t kUnset = ~std::uint32_t{0};
  std::size_t right_;
  std::vector<std::uint32_t> ids_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs_;
};

/// The members of a set of states, in increasing order.
std::vector<std::uint32_t> states_of(const Bits& set) {
  std::vector<std::uint32_t> out;
  set.for_each([&](std::size_t q) { out.push_back(static_cast<std::uint32_t>(q)); });
  return out;
}

/// The target of deterministic, complete `w` from `s` on `letter`.
std::uint32_t successor(const BuchiAutomaton& w, std::uint32_t s, const Letter& letter) {
  for (const BuchiEdge& e : w.edges[s])
    if (e.label.contains(letter)) return e.target;
  return s;  // unreachable for a complete automaton
}

/// Whether `b` × `w` has an accepting cycle where b's states are accepting
/// and w's have acceptance `w_accepting`. `w` is weak, so a cycle of the
/// product stays in one SCC of w, whose states share their acceptance.
std::optional<bool> product_nonempty(const BuchiAutomaton& b, const BuchiAutomaton& w, bool w_accepting,
                                     const std::vector<Letter>& letters, std::uint64_t work) {
  BuchiAutomaton p;
  PairNumbering ids(b.num_states(), w.num_states());
  ids.id(b.initial, w.initial, p);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const auto [q, s] = ids.pair(k);
    p.accepting[k] = b.accepting[q] && w.accepting[s] == w_accepting;
    const std::uint64_t cost = letters.size() * (b.edges[q].size() + w.edges[s].size());
    if (cost > work) return std::nullopt;
    work -= cost;
    for (const Letter& l : letters) {
      const std::uint32_t s2 = successor(w, s, l);
      for (const BuchiEdge& e : b.edges[q])
        if (e.label.contains(l)) {
          const std::uint32_t t = ids.id(e.target, s2, p);
          p.edges[k].push_back({t, Cube{}});
        }
    }
  }
  return has_accepting_cycle(p);
}

/// Scratch space of accepts_loop_from, reused across its calls.
struct LoopScratch {
  std::vector<std::uint32_t> reached_in;  ///< per (state, position): the search that reached it
  std::vector<std::uint32_t> stack;
  std::uint32_t search = 0;
};

/// Whether `a` accepts cycle^ω from some state of `from`: an accepting pair
/// (q, i) of the product with the cycle, reachable from some (p, 0), that
/// reaches itself. Dense marks, no allocation once the scratch has grown.
bool accepts_loop_from(const BuchiAutomaton& a, const std::vector<std::uint32_t>& from,
                       const std::vector<Letter>& cycle, LoopScratch& scratch) {
  const std::uint32_t k = static_cast<std::uint32_t>(cycle.size());
  const std::size_t pairs = a.num_states() * k;
  if (scratch.reached_in.size() < pairs) scratch.reached_in.assign(pairs, 0);
  auto& mark = scratch.reached_in;
  auto& stack = scratch.stack;
  // Reaches every pair from the pairs on the stack, marking them with a new
  // search number; stops early (true) when `goal` is marked.
  const auto search = [&](std::size_t goal) {
    const std::uint32_t id = ++scratch.search;
    for (std::uint32_t x : stack) mark[x] = id;
    while (!stack.empty()) {
      const std::uint32_t x = stack.back();
      stack.pop_back();
      const std::uint32_t q = x / k, i = x % k;
      for (const BuchiEdge& e : a.edges[q]) {
        if (!e.label.contains(cycle[i])) continue;
        const std::uint32_t y = e.target * k + (i + 1) % k;
        if (y == goal) {
          stack.clear();
          return true;
        }
        if (mark[y] != id) mark[y] = id, stack.push_back(y);
      }
    }
    return false;
  };
  stack.clear();
  for (std::uint32_t p : from) stack.push_back(p * k);
  search(pairs);  // no goal: marks the reachable pairs
  std::vector<std::uint32_t> reachable_accepting;
  const std::uint32_t reach_id = scratch.search;
  for (std::size_t x = 0; x < pairs; ++x)
    if (mark[x] == reach_id && a.accepting[x / k]) reachable_accepting.push_back(static_cast<std::uint32_t>(x));
  for (std::uint32_t x : reachable_accepting) {
    stack.assign(1, x);
    // x itself is marked by the search, so only an edge back to it finds it.
    if (search(x)) return true;
  }
  return false;
}

/// The subsets of a powerset construction in the order found (breadth
/// first from the initial state's, letters in binary order), and the target
/// of each subset s on letter l at next[s · letters + l].
struct Powerset {
  std::vector<Bits> sets;
  std::vector<std::uint32_t> next;
};

/// The work of expanding one subset: its members' edges, once per letter.
std::uint64_t expansion_cost(const BuchiAutomaton& a, const Bits& set, std::size_t letters) {
  std::uint64_t cost = 0;
  set.for_each([&](std::size_t q) { cost += a.edges[q].size() + 1; });
  return cost * letters;
}

/// The powerset construction over subsets as Bits, for any number of states;
/// false past a limit.
bool powerset_in_bits(const BuchiAutomaton& a, const std::vector<Letter>& letters, const WdbaLimits& limits,
                      Powerset& out) {
  const std::size_t nl = letters.size();
  std::vector<Bits>& sets = out.sets;
  sets.assign(1, Bits::single(a.initial));
  std::unordered_map<Bits, std::uint32_t, BitsHash> index{{sets[0], 0}};
  std::uint64_t work = limits.max_work;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const std::uint64_t cost = expansion_cost(a, sets[s], nl);
    if (cost > work) return false;
    work -= cost;
    for (std::size_t l = 0; l < nl; ++l) {
      Bits succ;
      sets[s].for_each([&](std::size_t q) {
        for (const BuchiEdge& e : a.edges[q])
          if (e.label.contains(letters[l])) succ.set(e.target);
      });
      const auto it = index.find(succ);
      if (it != index.end()) {
        out.next.push_back(it->second);
        continue;
      }
      if (sets.size() >= limits.max_subsets) return false;
      out.next.push_back(static_cast<std::uint32_t>(sets.size()));
      index.emplace(succ, static_cast<std::uint32_t>(sets.size()));
      sets.push_back(std::move(succ));
    }
  }
  return true;
}

/// The same for fewer than 64 states, subsets as words: each state's
/// successors on each letter found once, from its labels' truth tables over
/// `vars` (at most six), and a step is an or of words. The same subsets in
/// the same order, and the same work counted.
bool powerset_in_words(const BuchiAutomaton& a, const std::vector<std::size_t>& vars, const WdbaLimits& limits,
                       Powerset& out) {
  const std::size_t n = a.num_states(), nl = std::size_t{1} << vars.size();
  const std::uint64_t rows = nl == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << nl) - 1;
  std::vector<std::uint64_t> post(n * nl, 0);  // post[q · nl + l]: q's successors on letter l
  for (std::size_t q = 0; q < n; ++q)
    for (const BuchiEdge& e : a.edges[q]) {
      std::uint64_t letters = rows;  // bit l: letter l satisfies the label
      for (std::size_t i = 0; i < vars.size(); ++i) {
        if (e.label.pos.test(vars[i])) letters &= kTruthTableColumns[i];
        if (e.label.neg.test(vars[i])) letters &= ~kTruthTableColumns[i];
      }
      for (; letters; letters &= letters - 1) post[q * nl + std::countr_zero(letters)] |= std::uint64_t{1} << e.target;
    }
  struct WordHash {
    std::size_t operator()(std::uint64_t w) const { return static_cast<std::size_t>(w); }
  };
  std::vector<std::uint64_t> words{std::uint64_t{1} << a.initial};
  FlatMap<std::uint64_t, std::uint32_t, WordHash> index;  // keyed by word + 1 (0 marks an empty slot)
  index.insert(words[0] + 1, 0);
  std::uint64_t work = limits.max_work;
  for (std::size_t s = 0; s < words.size(); ++s) {
    const std::uint64_t cost = expansion_cost(a, Bits(words[s]), nl);
    if (cost > work) return false;
    work -= cost;
    for (std::size_t l = 0; l < nl; ++l) {
      std::uint64_t succ = 0;
      for (std::uint64_t m = words[s]; m; m &= m - 1) succ |= post[std::countr_zero(m) * nl + l];
      if (const std::uint32_t* k = index.find(succ + 1)) {
        out.next.push_back(*k);
        continue;
      }
      if (words.size() >= limits.max_subsets) return false;
      out.next.push_back(static_cast<std::uint32_t>(words.size()));
      index.insert(succ + 1, static_cast<std::uint32_t>(words.size()));
      words.push_back(succ);
    }
  }
  out.sets.assign(words.begin(), words.end());
  return true;
}

/// The blocks of the minimal automaton that accept some word: all but the
/// rejecting sink, if there is one (a rejecting block whose every letter
/// leads back to it; the minimisation joins every state of empty language
/// into it). `step(s, l)` is state s's successor on letter l.
template <class Step, class Accepting>
std::size_t useful_blocks(const std::vector<std::uint32_t>& block, std::size_t blocks, std::size_t letters,
                          const Step& step, const Accepting& accepting) {
  std::vector<char> sink(blocks, 1);
  for (std::size_t s = 0; s < block.size(); ++s) {
    if (accepting(s)) sink[block[s]] = 0;
    for (std::size_t l = 0; l < letters && sink[block[s]]; ++l)
      if (block[step(s, l)] != block[s]) sink[block[s]] = 0;
  }
  return blocks - static_cast<std::size_t>(std::count(sink.begin(), sink.end(), 1));
}

}  // namespace

std::optional<BuchiAutomaton> minimize_wdba(const BuchiAutomaton& a, const WdbaLimits& limits) {
  const std::vector<std::size_t> vars = label_variables(a).members();
  if (vars.size() > limits.max_variables) return std::nullopt;
  const std::vector<Letter> letters = letters_over(vars);
  const std::size_t nl = letters.size();

  // Powerset construction; the empty set is the rejecting sink.
  Powerset powerset;
  if (!(a.num_states() < 64 ? powerset_in_words(a, vars, limits, powerset)
                            : powerset_in_bits(a, letters, limits, powerset)))
    return std::nullopt;
  const std::vector<Bits>& sets = powerset.sets;
  const std::vector<std::uint32_t>& next = powerset.next;
  const std::size_t n = sets.size();
  const auto step = [&](std::size_t s, std::size_t l) { return next[s * nl + l]; };

  BuchiAutomaton graph;  // the powerset automaton's shape, for its SCCs
  graph.accepting.assign(n, false);
  graph.edges.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    graph.edges[s].reserve(nl);
    for (std::size_t l = 0; l < nl; ++l) graph.edges[s].push_back({step(s, l), Cube{}});
  }
  std::uint32_t count = 0;
  const auto scc = strongly_connected_components(graph, count);

  // Löding's colouring, sinks first (SCC ids are reverse topological): a
  // transient SCC takes its successors' smallest colour, a cyclic one the
  // largest colour not above that with its own parity (even: accepting).
  const std::uint32_t top = 2 * count + 2;
  std::vector<std::uint32_t> colour(count, top), below(count, top);
  std::vector<bool> cyclic(count, false);
  std::vector<std::vector<std::uint32_t>> members(count);
  LoopScratch scratch;
  std::vector<Letter> self_loop(1);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> parent;  // (state, letter) on the way back to an SCC's root
  std::vector<std::uint32_t> queue;
  std::vector<Letter> cycle;
  for (std::uint32_t s = 0; s < n; ++s) members[scc[s]].push_back(s);
  for (std::uint32_t c = 0; c < count; ++c) {
    for (std::uint32_t s : members[c])
      for (std::size_t l = 0; l < nl; ++l) {
        const std::uint32_t d = scc[step(s, l)];
        if (d == c)
          cyclic[c] = true;
        else
          below[c] = std::min(below[c], colour[d]);
      }
    if (!cyclic[c]) {
      colour[c] = below[c];
      continue;
    }
    // A cycle of the SCC through its first state: breadth-first back to it.
    const std::uint32_t root = members[c][0];
    parent.assign(n, {~0U, 0});
    queue.assign(1, root);
    cycle.clear();
    for (std::size_t i = 0; i < queue.size() && cycle.empty(); ++i)
      for (std::size_t l = 0; l < nl; ++l) {
        const std::uint32_t t = step(queue[i], l);
        if (scc[t] != c) continue;
        if (t == root) {
          cycle.push_back(letters[l]);
          for (std::uint32_t x = queue[i]; x != root; x = parent[x].first) cycle.push_back(letters[parent[x].second]);
          std::reverse(cycle.begin(), cycle.end());
          break;
        }
        if (parent[t].first == ~0U && t != root) {
          parent[t] = {queue[i], static_cast<std::uint32_t>(l)};
          queue.push_back(t);
        }
      }
    const bool accepting = accepts_loop_from(a, states_of(sets[root]), cycle, scratch);
    // If the result is exact, every cycle of the SCC gets the same verdict
    // from a (a word reaching subset P accepts u^ω iff some state of P does).
    // The self-loops are cheap to try, and they refute most non-obligations
    // (G F a: a rejected !a loop beside an accepted a loop).
    for (std::uint32_t s : members[c])
      for (std::size_t l = 0; l < nl; ++l)
        if (step(s, l) == s) {
          self_loop[0] = letters[l];
          if (accepts_loop_from(a, states_of(sets[s]), self_loop, scratch) != accepting) return std::nullopt;
          break;
        }
    const std::uint32_t m = below[c];
    colour[c] = (m % 2 == 0) == accepting ? m : m - 1;
  }

  // Moore's partition refinement, starting from the colours' parities: the
  // states sorted by (block, successors' blocks), equal keys one block.
  std::vector<std::uint32_t> block(n);
  for (std::size_t s = 0; s < n; ++s) block[s] = colour[scc[s]] % 2 == 0 ? 1 : 0;
  std::size_t blocks = 0;
  const std::size_t width = nl + 1;
  std::vector<std::uint32_t> key(n * width), order(n);
  for (;;) {
    for (std::size_t s = 0; s < n; ++s) {
      key[s * width] = block[s];
      for (std::size_t l = 0; l < nl; ++l) key[s * width + l + 1] = block[step(s, l)];
    }
    const auto less = [&](std::uint32_t x, std::uint32_t y) {
      return std::lexicographical_compare(key.begin() + x * width, key.begin() + (x + 1) * width,
                                          key.begin() + y * width, key.begin() + (y + 1) * width);
    };
    for (std::size_t s = 0; s < n; ++s) order[s] = static_cast<std::uint32_t>(s);
    std::sort(order.begin(), order.end(), less);
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0 && less(order[i - 1], order[i])) ++count;
      block[order[i]] = static_cast<std::uint32_t>(count);
    }
    ++count;
    if (count == blocks) break;
    blocks = count;
  }
  if (useful_blocks(block, blocks, nl, step, [&](std::size_t s) { return colour[scc[s]] % 2 == 0; }) >=
      limits.fewer_useful_states_than)
    return std::nullopt;

  BuchiAutomaton w;
  w.propositions = a.propositions;
  w.initial = block[0];
  w.accepting.assign(blocks, false);
  w.edges.resize(blocks);
  std::vector<bool> done(blocks, false);
  for (std::size_t s = 0; s < n; ++s) {
    const std::uint32_t b = block[s];
    if (done[b]) continue;
    done[b] = true;
    w.accepting[b] = colour[scc[s]] % 2 == 0;
    std::vector<std::uint32_t> targets(nl);
    for (std::size_t l = 0; l < nl; ++l) targets[l] = block[step(s, l)];
    std::map<std::uint32_t, std::vector<Cube>> by_target;
    shannon_cover(targets, vars, 0, nl, vars.size(), Cube{}, by_target);
    for (auto& [target, cubes] : by_target)
      for (const Cube& c : simplify_dnf(std::move(cubes))) w.edges[b].push_back({target, c});
  }
  return w;
}

namespace {

/// Whether some word `b` accepts leads `w` into its accepting states
/// (w_accepting) or its rejecting ones, over letters of the propositions
/// both mention; nothing past the limits.
std::optional<bool> meets(const BuchiAutomaton& b, const BuchiAutomaton& w, bool w_accepting,
                          const WdbaLimits& limits) {
  const std::vector<std::size_t> vars = (label_variables(w) | label_variables(b)).members();
  if (vars.size() > limits.max_variables + 2) return std::nullopt;
  return product_nonempty(b, w, w_accepting, letters_over(vars), limits.max_work);
}

}  // namespace

std::optional<bool> wdba_includes(const BuchiAutomaton& w, const BuchiAutomaton& a, const WdbaLimits& limits) {
  // w is complete and deterministic: its complement flips its acceptance.
  const auto missed = meets(a, w, false, limits);
  if (!missed) return std::nullopt;
  return !*missed;
}

std::optional<bool> wdba_excludes(const BuchiAutomaton& w, const BuchiAutomaton& not_a, const WdbaLimits& limits) {
  const auto extra = meets(not_a, w, true, limits);
  if (!extra) return std::nullopt;
  return !*extra;
}

std::optional<bool> wdba_equivalent(const BuchiAutomaton& w, const BuchiAutomaton& a, const BuchiAutomaton& not_a,
                                    const WdbaLimits& limits) {
  const auto includes = wdba_includes(w, a, limits);
  if (includes != true) return includes;
  return wdba_excludes(w, not_a, limits);
}

}  // namespace ltl2cbf::automata
