#include "ltl2cbf/automata/translation_cache.hpp"

#include <algorithm>
#include <unordered_map>

namespace ltl2cbf::automata {
namespace {

using ltl::Formula;

/// `f` with every atomic proposition replaced as `rename` says, node by node
/// (iterative: formulas may nest deeper than the stack allows).
Formula renamed(ltl::FormulaFactory& factory, Formula f, const std::unordered_map<Formula, Formula>& rename) {
  std::unordered_map<Formula, Formula> done;
  std::vector<std::pair<Formula, bool>> todo{{f, false}};
  while (!todo.empty()) {
    auto [g, children_done] = todo.back();
    todo.pop_back();
    if (done.count(g)) continue;
    if (g->op() == ltl::Op::Ap) {
      done.emplace(g, rename.at(g));
      continue;
    }
    if (!children_done) {
      todo.emplace_back(g, true);
      for (Formula c : g->children())
        if (!done.count(c)) todo.emplace_back(c, false);
      continue;
    }
    done.emplace(g, factory.map(g, [&](Formula c) { return done.at(c); }));
  }
  return done.at(f);
}

/// A hash of `f`'s shape: its operators, every proposition alike, the
/// operands of ∧ and ∨ in any order. Memoised over the DAG in `memo`.
std::size_t shape(Formula f, std::unordered_map<Formula, std::size_t>& memo) {
  if (const auto it = memo.find(f); it != memo.end()) return it->second;
  std::vector<std::size_t> kids;
  for (Formula c : f->children()) kids.push_back(shape(c, memo));
  const bool commutative = f->op() == ltl::Op::And || f->op() == ltl::Op::Or;
  if (commutative) std::sort(kids.begin(), kids.end());
  std::size_t h = static_cast<std::size_t>(f->op()) * 0x9E3779B97F4A7C15ULL + kids.size();
  for (std::size_t k : kids) h = (h ^ k) * 0x100000001B3ULL + (h >> 29);
  return memo.emplace(f, h).first->second;
}

/// `f`'s propositions in order of first occurrence, the operands of ∧ and ∨
/// visited in the order of their shapes: formulas that differ only in their
/// propositions (and in the order the factory keeps operands) list them alike.
std::vector<Formula> propositions_in_shape_order(Formula f) {
  std::unordered_map<Formula, std::size_t> memo;
  shape(f, memo);
  std::vector<Formula> out;
  std::unordered_map<Formula, bool> seen;
  std::vector<Formula> todo{f};
  while (!todo.empty()) {
    Formula g = todo.back();
    todo.pop_back();
    if (!seen.emplace(g, true).second) continue;
    if (g->op() == ltl::Op::Ap) {
      out.push_back(g);
      continue;
    }
    std::vector<Formula> kids(g->children().begin(), g->children().end());
    if (g->op() == ltl::Op::And || g->op() == ltl::Op::Or)
      std::stable_sort(kids.begin(), kids.end(), [&](Formula x, Formula y) { return memo.at(x) < memo.at(y); });
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) todo.push_back(*it);
  }
  return out;
}

/// `a`'s labels with each proposition `from` of `moves` (from, to) moved to
/// `to`, and every other one left where it is.
BuchiAutomaton relabelled(const BuchiAutomaton& a, const std::vector<std::pair<std::size_t, std::size_t>>& moves,
                          const std::vector<std::string>& propositions) {
  BuchiAutomaton out = a;
  out.propositions = propositions;
  const auto move = [&](const Bits& bits) {
    Bits moved;
    bits.for_each([&](std::size_t i) {
      const auto it = std::find_if(moves.begin(), moves.end(), [&](const auto& m) { return m.first == i; });
      moved.set(it == moves.end() ? i : it->second);
    });
    return moved;
  };
  for (auto& edges : out.edges)
    for (BuchiEdge& e : edges) e.label = Cube{move(e.label.pos), move(e.label.neg)};
  return out;
}

}  // namespace

std::optional<BuchiAutomaton> TranslationCache::translate(Formula formula, const std::vector<std::string>& propositions,
                                                          Diagnostics& diagnostics, TranslateOptions options,
                                                          SourceSite at) {
  // One proposition list per cache: the automata kept use its indices.
  if (!propositions_) {
    propositions_ = propositions;
    for (std::size_t i = 0; i < propositions.size(); ++i) position_.emplace(propositions[i], i);
  }
  if (*propositions_ != propositions)
    return automata::translate(factory_, formula, propositions, diagnostics, options, at);
  options.cache = this;
  std::vector<Formula> aps = propositions_in_shape_order(formula);
  std::unordered_map<Formula, Formula> rename;
  for (std::size_t i = 0; i < aps.size(); ++i)
    rename.emplace(aps[i], factory_.ap("#" + std::to_string(i)));  // no proposition of a mission is named so
  const Key key{renamed(factory_, formula, rename),
                options.simplify_formula,
                options.postprocess,
                options.reverse_simulation,
                options.minimize_obligations,
                options.containment,
                options.merge_states,
                options.max_states,
                options.max_work};
  const auto it = results_.find(key);
  if (it == results_.end()) {
    // The first formula of a shape is translated as it is: the same
    // automaton as without the cache.
    ++misses_;
    auto result = automata::translate(factory_, formula, propositions, diagnostics, options, at);
    if (result) results_.emplace(key, Kept{*result, std::move(aps)});
    return result;
  }
  ++hits_;
  std::vector<std::pair<std::size_t, std::size_t>> moves;  // the kept automaton's propositions to this formula's
  for (std::size_t i = 0; i < aps.size(); ++i) {
    const auto from = position_.find(it->second.propositions[i]->name());
    const auto to = position_.find(aps[i]->name());
    // A proposition not listed: translate() itself says so.
    if (from == position_.end() || to == position_.end())
      return automata::translate(factory_, formula, propositions, diagnostics, options, at);
    moves.emplace_back(from->second, to->second);
  }
  return relabelled(it->second.automaton, moves, propositions);
}

const BuchiAutomaton* TranslationCache::unreduced(Formula simplified) const {
  const auto it = unreduced_.find(simplified);
  return it == unreduced_.end() ? nullptr : &it->second;
}

void TranslationCache::keep_unreduced(Formula simplified, const BuchiAutomaton& automaton) {
  unreduced_.emplace(simplified, automaton);
}

}  // namespace ltl2cbf::automata
