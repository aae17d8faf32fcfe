#include "ltl2cbf/automata/translate.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <unordered_map>

#include "ltl2cbf/automata/containment.hpp"
#include "ltl2cbf/automata/covered_edges.hpp"
#include "ltl2cbf/automata/degeneralize.hpp"
#include "ltl2cbf/automata/gba.hpp"
#include "ltl2cbf/automata/merge.hpp"
#include "ltl2cbf/automata/merge_refutation.hpp"
#include "ltl2cbf/automata/postprocess.hpp"
#include "ltl2cbf/automata/prime_labels.hpp"
#include "ltl2cbf/automata/translation_cache.hpp"
#include "ltl2cbf/automata/wdba.hpp"
#include "ltl2cbf/ltl/classes.hpp"
#include "ltl2cbf/ltl/simplify.hpp"
#include "ltl2cbf/support/flat_map.hpp"

namespace ltl2cbf::automata {

std::string_view stage_name(TranslationStage stage) {
  static constexpr std::array<std::string_view, kTranslationStages> names{"simplify",   "construction", "reduction",
                                                                          "reverse",    "transient",    "negation",
                                                                          "obligation", "containment",  "merge"};
  return names[static_cast<std::size_t>(stage)];
}

namespace {

using ltl::Formula;
using ltl::Op;

/// Adds the time of its scope to a profile's stage; a clock started inside
/// another pauses the outer one, so nested stages are not counted twice.
class StageClock {
 public:
  StageClock(TranslationProfile* profile, TranslationStage stage) : profile_(profile), stage_(stage) {
    if (!profile_) return;
    outer_ = current_;
    if (outer_) outer_->pause();
    current_ = this;
    start_ = std::chrono::steady_clock::now();
  }
  ~StageClock() {
    if (!profile_) return;
    pause();
    ++profile_->runs[static_cast<std::size_t>(stage_)];
    current_ = outer_;
    if (outer_) outer_->start_ = std::chrono::steady_clock::now();
  }
  StageClock(const StageClock&) = delete;
  StageClock& operator=(const StageClock&) = delete;

 private:
  void pause() {
    profile_->microseconds[static_cast<std::size_t>(stage_)] +=
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start_).count();
  }
  TranslationProfile* profile_;
  TranslationStage stage_;
  StageClock* outer_ = nullptr;
  std::chrono::steady_clock::time_point start_;
  static thread_local StageClock* current_;
};
thread_local StageClock* StageClock::current_ = nullptr;

/// One disjunct of an alternating transition: read a letter of `label`, then
/// satisfy every alternating state of `next` (a bit set).
struct Term {
  Cube label;
  Bits next;
  friend bool operator==(const Term&, const Term&) = default;
};
using Terms = std::vector<Term>;

/// Thrown when a transition grows past the translation's budget; caught in
/// translate(), which reports it as an error.
struct TooLarge {};

/// Obligations made redundant by others: G ψ in a state implies every
/// conjunct of ψ that is itself a state (G ψ re-imposes its δ at every step),
/// so the conjunct is dropped from the state and counted as pending for the
/// acceptance condition instead. G F p0 & ... & G F pn then has one
/// generalized state instead of 2^n (the pending F p_i would otherwise tell
/// states apart); acceptance becomes letter-wise (see acceptance()).
struct Absorption {
  std::vector<Bits> absorbs;  ///< per alternating state: the states it makes redundant (transitively)
  bool any = false;           ///< some state absorbs another
  /// The states `mask` makes redundant.
  Bits absorbed(const Bits& mask) const {
    Bits out;
    if (!any) return out;
    mask.for_each([&](std::size_t q) {
      if (q < absorbs.size()) out |= absorbs[q];
    });
    return out;
  }
  Bits canonical(const Bits& mask) const { return any ? mask - absorbed(mask) : mask; }
  Bits closure(const Bits& mask) const { return any ? mask | absorbed(mask) : mask; }
};

/// Elementary steps (terms built, pairs compared) one translation may still
/// take: bounds its time whatever the formula, deterministically (products of
/// many eventualities grow as 2^n). Owned by one Translator.
struct WorkBudget {
  std::uint64_t left = 0;
  void spend(std::uint64_t n) {
    if (n > left) throw TooLarge{};
    left -= n;
  }
};

/// Drops every term implied by another (c ⇒ c' and next' ⊆ next): the
/// disjunction keeps its meaning (Gastin & Oddoux §3, "simplification").
void remove_dominated(Terms& terms, WorkBudget& budget) {
  if (terms.size() < 2) return;
  // Fewest literals and obligations first (a term can only be dominated by
  // one with fewer), each term's size counted once.
  thread_local std::vector<std::pair<std::size_t, std::uint32_t>> order;
  order.clear();
  for (std::uint32_t i = 0; i < terms.size(); ++i) {
    const Term& t = terms[i];
    order.emplace_back(t.next.count() + t.label.pos.count() + t.label.neg.count(), i);
  }
  std::sort(order.begin(), order.end(), [&](const auto& x, const auto& y) {
    if (x.first != y.first) return x.first < y.first;
    const Term& a = terms[x.second];
    const Term& b = terms[y.second];
    if (a.next != b.next) return a.next < b.next;
    return a.label < b.label;
  });
  // A duplicate is dominated by its first copy.
  Terms kept;
  kept.reserve(terms.size());
  for (const auto& [size, i] : order) {
    Term& t = terms[i];
    bool dominated = false;
    budget.spend(kept.size() + 1);
    for (const Term& k : kept)
      if (t.label.implies(k.label) && k.next.subset_of(t.next)) {
        dominated = true;
        break;
      }
    if (!dominated) kept.push_back(std::move(t));
  }
  terms = std::move(kept);
}

Terms product(const Terms& a, const Terms& b, WorkBudget& budget, const Absorption& absorption) {
  Terms out;
  const std::size_t size = a.size() * b.size();
  budget.spend(size);
  out.reserve(size);
  for (const Term& x : a)
    for (const Term& y : b) {
      const Cube c = x.label & y.label;
      if (c.satisfiable()) out.push_back({c, absorption.canonical(x.next | y.next)});
    }
  remove_dominated(out, budget);
  return out;
}

Terms sum(Terms a, const Terms& b, WorkBudget& budget, const Absorption& absorption) {
  a.insert(a.end(), b.begin(), b.end());
  for (Term& t : a) t.next = absorption.canonical(t.next);
  remove_dominated(a, budget);
  return a;
}

class Translator {
 public:
  Translator(const std::vector<std::string>& propositions, const TranslateOptions& options, bool absorb)
      : options_(options), absorb_(absorb) {
    for (std::size_t i = 0; i < propositions.size(); ++i) ap_index_.emplace(propositions[i], i);
  }

  std::string error;
  WorkBudget budget_;

  // --- Very weak alternating automaton ---------------------------------------
  bool collect_states(Formula f) {
    std::vector<Formula> todo{f};
    FlatMap<Formula, bool, std::hash<Formula>> seen;
    while (!todo.empty()) {
      Formula g = todo.back();
      todo.pop_back();
      if (seen.find(g)) continue;
      seen.insert(g, true);
      switch (g->op()) {
        case Op::U:
        case Op::R:
        case Op::W:
        case Op::M:
        case Op::F:
        case Op::G:
          state_index_.insert(g, states_.size());
          states_.push_back(g);
          break;
        case Op::Ap:
          if (!ap_index_.count(g->name())) {
            error = "proposition '" + g->name() + "' is not in the automaton's proposition list";
            return false;
          }
          break;
        default: break;
      }
      for (Formula c : g->children()) todo.push_back(c);
    }
    // Acceptance sets: one per eventuality (U, F, M states).
    for (std::size_t i = 0; i < states_.size(); ++i) {
      const Op op = states_[i]->op();
      if (op == Op::U || op == Op::F || op == Op::M) {
        acc_state_.push_back(static_cast<int>(i));
      }
    }
    // G ψ absorbs the conjuncts of ψ that are states, transitively.
    absorption_.absorbs.assign(states_.size(), Bits{});
    for (std::size_t i = 0; i < states_.size() && absorb_; ++i) {
      if (states_[i]->op() != Op::G) continue;
      const Formula psi = states_[i]->child(0);
      std::vector<Formula> conjuncts;
      if (psi->op() == Op::And)
        conjuncts.assign(psi->children().begin(), psi->children().end());
      else
        conjuncts.push_back(psi);
      for (Formula c : conjuncts)
        if (const std::size_t* k = state_index_.find(c); k && *k != i && absorbable(c)) absorption_.absorbs[i].set(*k);
    }
    absorb_ = false;  // letter-wise acceptance only where something was absorbed
    for (const Bits& a : absorption_.absorbs) absorb_ = absorb_ || a.any();
    absorption_.any = absorb_;
    for (bool changed = absorb_; changed;) {
      changed = false;
      for (std::size_t i = 0; i < states_.size(); ++i) {
        Bits more = absorption_.absorbed(absorption_.absorbs[i]);
        more.reset(i);
        if (!more.subset_of(absorption_.absorbs[i])) {
          absorption_.absorbs[i] |= more;
          changed = true;
        }
      }
    }
    state_delta_.resize(states_.size());
    for (std::size_t i = 0; i < states_.size(); ++i) state_delta_[i] = delta(states_[i]);
    return true;
  }

  /// Whether a state may be absorbed: anything but an eventuality whose
  /// fulfilment leaves obligations behind. An absorbed eventuality's
  /// discharge must show in the letter alone (F p, p U q, p M q with p, q
  /// Boolean): the state no longer records it (a term that discharges it
  /// into new obligations would be dominated by the one that postpones it).
  static bool absorbable(Formula f) {
    auto boolean = [](Formula g) {
      std::vector<Formula> todo{g};
      while (!todo.empty()) {
        Formula h = todo.back();
        todo.pop_back();
        switch (h->op()) {
          case Op::U:
          case Op::R:
          case Op::W:
          case Op::M:
          case Op::F:
          case Op::G: return false;
          default: break;
        }
        for (Formula c : h->children()) todo.push_back(c);
      }
      return true;
    };
    switch (f->op()) {
      case Op::F: return boolean(f->child(0));
      case Op::U: return boolean(f->child(1));
      case Op::M: return boolean(f->child(0)) && boolean(f->child(1));
      default: return true;
    }
  }

  /// δ of a formula: its one-step unfolding as terms (Gastin & Oddoux, Def. 2).
  const Terms& delta(Formula f) {
    if (auto it = delta_memo_.find(f); it != delta_memo_.end()) return it->second;
    Terms r;
    auto self = [&] { return Terms{Term{Cube{}, Bits::single(*state_index_.find(f))}}; };
    const Absorption& ab = absorption_;
    switch (f->op()) {
      case Op::True: r = {Term{}}; break;
      case Op::False: break;
      case Op::Ap: r = {Term{Cube::literal(ap_index_.at(f->name()), true), {}}}; break;
      case Op::Not: r = {Term{Cube::literal(ap_index_.at(f->child(0)->name()), false), {}}}; break;
      case Op::And: {
        r = {Term{}};
        for (Formula c : f->children()) r = product(r, delta(c), budget_, ab);
        break;
      }
      case Op::Or:
        for (Formula c : f->children()) r = sum(std::move(r), delta(c), budget_, ab);
        break;
      case Op::U:
      case Op::W: r = sum(delta(f->child(1)), product(delta(f->child(0)), self(), budget_, ab), budget_, ab); break;
      case Op::F: r = sum(delta(f->child(0)), self(), budget_, ab); break;
      case Op::R: r = product(delta(f->child(1)), sum(delta(f->child(0)), self(), budget_, ab), budget_, ab); break;
      case Op::G:
        // Conjunct by conjunct, starting from the state itself: each product
        // absorbs what G f makes redundant at once (G(F p0 & ... & F pn) stays
        // one term instead of 2^n on the way).
        r = self();
        if (f->child(0)->op() == Op::And)
          for (Formula c : f->child(0)->children()) r = product(r, delta(c), budget_, ab);
        else
          r = product(r, delta(f->child(0)), budget_, ab);
        break;
      case Op::M:
        r = sum(product(delta(f->child(0)), delta(f->child(1)), budget_, ab),
                product(delta(f->child(1)), self(), budget_, ab), budget_, ab);
        break;
      default: break;  // not in NNF: excluded by the caller
    }
    return delta_memo_.emplace(f, std::move(r)).first->second;
  }

  // --- Generalized Büchi automaton -------------------------------------------
  /// Acceptance of a step that reads `label` into `next`, letter by letter:
  /// a letter is in set k unless eventuality k stays pending (in `next`, or
  /// absorbed by a state of it) without that letter fulfilling it (Gastin &
  /// Oddoux, Def. 8, with the letter instead of the whole label: a term of
  /// δ(q_k) that leaves q_k and whose obligations `next` already has).
  void acceptance(const Cube& label, const Bits& next, GbaEdge& edge) {
    edge.acc = Bits{};
    edge.partial.clear();
    const Bits have = absorption_.closure(next);
    for (std::size_t k = 0; k < acc_state_.size(); ++k) {
      const auto q = static_cast<std::size_t>(acc_state_[k]);
      if (!have.test(q)) {
        edge.acc.set(k);
        continue;
      }
      std::vector<Cube>& letters = letters_;
      letters.clear();
      bool all = false;
      for (const Term& t : state_delta_[acc_state_[k]]) {
        if (t.next.test(q) || !t.next.subset_of(have)) continue;
        if (label.implies(t.label)) {
          all = true;
          break;
        }
        const Cube c = label & t.label;
        if (c.satisfiable()) letters.push_back(c);
      }
      budget_.spend(letters.size() + 1);
      if (!all && !letters.empty()) all = implies(label, letters);
      if (all) edge.acc.set(k);
      // Without absorption, Gastin & Oddoux's edge-wise acceptance as published.
      else if (!letters.empty() && absorb_)
        edge.partial.push_back({static_cast<int>(k), simplify_dnf(letters)});
    }
  }

  /// Builds the GBA on the fly from δ(formula). State 0 is the initial one.
  bool build_gba(Formula f) {
    std::vector<Terms> out_terms;
    std::unordered_map<Bits, std::uint32_t, BitsHash> id_of;
    std::vector<Bits> mask_of;
    auto state_for = [&](const Bits& mask) -> std::uint32_t {
      auto [it, inserted] = id_of.emplace(mask, static_cast<std::uint32_t>(mask_of.size()));
      if (inserted) mask_of.push_back(mask);
      return it->second;
    };
    // The initial pseudo-state reads δ(formula); it is not an alternating state.
    gba_edges_.clear();
    std::vector<Terms> pending{delta(f)};
    mask_of.push_back(Bits::single(states_.size()));  // placeholder key for the initial state: no alternating state
    for (std::size_t s = 0; s < mask_of.size(); ++s) {
      if (mask_of.size() > options_.max_states) {
        error = "the automaton exceeds " + std::to_string(options_.max_states) + " states";
        return false;
      }
      Terms terms;
      if (s == 0) {
        terms = pending[0];
      } else {
        terms = {Term{}};
        mask_of[s].for_each([&](std::size_t q) { terms = product(terms, state_delta_[q], budget_, absorption_); });
      }
      std::vector<GbaEdge> edges(terms.size());
      for (std::size_t i = 0; i < terms.size(); ++i) {
        edges[i].label = terms[i].label;
        acceptance(terms[i].label, terms[i].next, edges[i]);
      }
      // Drop edges dominated by one with a weaker label, fewer obligations and
      // at least the same acceptance (Gastin & Oddoux §4, simplification).
      std::vector<bool> dropped(terms.size(), false);
      budget_.spend(terms.size() * terms.size());
      for (std::size_t i = 0; i < terms.size(); ++i)
        for (std::size_t j = 0; j < terms.size() && !dropped[i]; ++j) {
          if (i == j || dropped[j]) continue;
          if (terms[i].label.implies(terms[j].label) && terms[j].next.subset_of(terms[i].next) &&
              acceptance_covers(edges[j], edges[i], acc_state_.size()))
            dropped[i] = true;
        }
      std::vector<GbaEdge> kept;
      for (std::size_t i = 0; i < terms.size(); ++i)
        if (!dropped[i]) {
          GbaEdge e = std::move(edges[i]);
          e.target = state_for(terms[i].next);
          kept.push_back(std::move(e));
        }
      gba_edges_.push_back(std::move(kept));
    }
    acc_count_ = acc_state_.size();
    return true;
  }

  /// Whether the generalized automaton accepts some word: an SCC whose inner
  /// edges meet every acceptance set (a partial edge meets its sets on some
  /// of its letters, which a run may choose). Every state is reachable.
  bool gba_nonempty() const {
    BuchiAutomaton shape;
    shape.accepting.assign(gba_edges_.size(), false);
    shape.edges.resize(gba_edges_.size());
    for (std::size_t s = 0; s < gba_edges_.size(); ++s)
      for (const GbaEdge& e : gba_edges_[s]) shape.edges[s].push_back({e.target, Cube{}});
    std::uint32_t count = 0;
    const auto scc = strongly_connected_components(shape, count);
    std::vector<Bits> met(count);
    std::vector<bool> cyclic(count, false);
    for (std::size_t s = 0; s < gba_edges_.size(); ++s)
      for (const GbaEdge& e : gba_edges_[s]) {
        if (scc[e.target] != scc[s]) continue;
        cyclic[scc[s]] = true;
        met[scc[s]] |= e.acc;
        for (const auto& p : e.partial) met[scc[s]].set(static_cast<std::size_t>(p.set));
      }
    const Bits all = Bits::first(acc_count_);
    for (std::uint32_t c = 0; c < count; ++c)
      if (cyclic[c] && all.subset_of(met[c])) return true;
    return false;
  }

  /// Merges GBA states with the same outgoing edges (same labels, acceptance
  /// and target classes), by partition refinement. An edge's label and
  /// acceptance are numbered once (their keys sorted); each round a state's
  /// signature is its class, then its distinct (number, target class) pairs
  /// in order, in one buffer, and the distinct signatures are numbered by
  /// sorting.
  void merge_equivalent_gba_states() {
    const std::size_t n = gba_edges_.size();
    if (n < 2) return;
    const std::vector<std::uint32_t> content = number_edge_contents();
    std::vector<std::uint32_t> cls(n, 0), next(n), by_signature(n);
    std::size_t classes = 1;
    std::vector<std::uint64_t> signatures;
    std::vector<std::size_t> start(n + 1);
    for (int round = 0; round < 64; ++round) {
      signatures.clear();
      std::size_t edge = 0;
      for (std::size_t s = 0; s < n; ++s) {
        start[s] = signatures.size();
        signatures.push_back(cls[s]);  // refine, never coarsen
        const std::size_t from = signatures.size();
        for (const GbaEdge& e : gba_edges_[s])
          signatures.push_back(std::uint64_t{content[edge++]} << 32 | cls[e.target]);
        std::sort(signatures.begin() + static_cast<std::ptrdiff_t>(from), signatures.end());
        signatures.erase(std::unique(signatures.begin() + static_cast<std::ptrdiff_t>(from), signatures.end()),
                         signatures.end());
      }
      start[n] = signatures.size();
      const auto signature_less = [&](std::uint32_t x, std::uint32_t y) {
        return std::lexicographical_compare(signatures.begin() + static_cast<std::ptrdiff_t>(start[x]),
                                            signatures.begin() + static_cast<std::ptrdiff_t>(start[x + 1]),
                                            signatures.begin() + static_cast<std::ptrdiff_t>(start[y]),
                                            signatures.begin() + static_cast<std::ptrdiff_t>(start[y + 1]));
      };
      for (std::uint32_t s = 0; s < n; ++s) by_signature[s] = s;
      std::sort(by_signature.begin(), by_signature.end(), signature_less);
      std::uint32_t count = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (i > 0 && signature_less(by_signature[i - 1], by_signature[i])) ++count;
        next[by_signature[i]] = count;
      }
      const std::size_t new_classes = n == 0 ? 0 : count + 1;
      cls.swap(next);
      if (new_classes == classes) break;
      classes = new_classes;
    }
    if (classes == n) return;  // nothing merged: the edges stay as built
    // Rebuild with class representatives; the initial state keeps id 0.
    std::vector<std::uint32_t> new_id(classes, UINT32_MAX);
    std::vector<std::uint32_t> order;
    new_id[cls[0]] = 0;
    order.push_back(0);
    for (std::size_t s = 0; s < n; ++s)
      if (new_id[cls[s]] == UINT32_MAX) {
        new_id[cls[s]] = static_cast<std::uint32_t>(order.size());
        order.push_back(static_cast<std::uint32_t>(s));
      }
    std::vector<std::vector<GbaEdge>> merged(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      for (GbaEdge e : gba_edges_[order[i]]) {
        e.target = new_id[cls[e.target]];
        if (std::find(merged[i].begin(), merged[i].end(), e) == merged[i].end()) merged[i].push_back(e);
      }
    }
    gba_edges_ = std::move(merged);
  }

  /// For every edge, in order of states then edges, a number that two edges
  /// share exactly when their labels, acceptance and partial acceptance are
  /// the same (the edges sorted by them).
  std::vector<std::uint32_t> number_edge_contents() const {
    std::vector<const GbaEdge*> edges;
    for (const auto& out : gba_edges_)
      for (const GbaEdge& e : out) edges.push_back(&e);
    const auto less = [&](std::uint32_t i, std::uint32_t j) {
      const GbaEdge &x = *edges[i], &y = *edges[j];
      if (!(x.label == y.label)) return x.label < y.label;
      if (!(x.acc == y.acc)) return x.acc < y.acc;
      return std::lexicographical_compare(x.partial.begin(), x.partial.end(), y.partial.begin(), y.partial.end(),
                                          [](const PartialAcceptance& a, const PartialAcceptance& b) {
                                            return a.set != b.set ? a.set < b.set
                                                                  : std::lexicographical_compare(
                                                                        a.letters.begin(), a.letters.end(),
                                                                        b.letters.begin(), b.letters.end());
                                          });
    };
    std::vector<std::uint32_t> order(edges.size()), number(edges.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), less);
    std::uint32_t count = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (i > 0 && less(order[i - 1], order[i])) ++count;
      number[order[i]] = count;
    }
    return number;
  }

 private:
  const TranslateOptions& options_;
  bool absorb_;
  std::unordered_map<std::string, std::size_t> ap_index_;
  std::vector<Formula> states_;
  FlatMap<Formula, std::size_t, std::hash<Formula>> state_index_;
  std::vector<int> acc_state_;  ///< alternating state of each acceptance set
  std::vector<Terms> state_delta_;
  Absorption absorption_;
  std::unordered_map<Formula, Terms> delta_memo_;
  std::vector<Cube> letters_;  ///< acceptance()'s buffer
  std::vector<std::vector<GbaEdge>> gba_edges_;
  std::size_t acc_count_ = 0;

 public:
  std::size_t acceptance_sets() const { return acc_count_; }
  /// The generalized automaton built (state 0 initial).
  GeneralizedBuchi gba() const { return {gba_edges_, acc_count_}; }
  /// Whether some obligation was absorbed (else the construction is the plain one).
  bool absorbed_anything() const { return absorb_; }
};

}  // namespace

std::optional<bool> satisfiable(ltl::FormulaFactory& factory, ltl::Formula formula,
                                const std::vector<std::string>& propositions, std::uint64_t max_work) {
  const Formula f = ltl::simplify(factory, formula);
  if (f == factory.ff()) return false;
  if (f == factory.tt()) return true;
  TranslateOptions options;
  options.max_work = max_work;
  Translator t(propositions, options, true);
  t.budget_.left = max_work;
  try {
    if (!t.collect_states(f) || !t.build_gba(f)) return std::nullopt;
  } catch (const TooLarge&) {
    return std::nullopt;
  }
  return t.gba_nonempty();
}

namespace {

/// One construction's generalized automaton, and the work it took.
struct Construction {
  GeneralizedBuchi gba;
  bool plain = false;  ///< nothing was absorbed: the plain construction's automaton
  std::uint64_t work = 0;
};

/// The generalized automaton of f, with or without absorbed obligations,
/// within `budget` steps; nothing, with `error` set unless it already was,
/// when it fails.
std::optional<Construction> construct(Formula f, const std::vector<std::string>& propositions,
                                      const TranslateOptions& options, bool absorb, std::uint64_t budget,
                                      std::string& error) {
  const StageClock clock(options.profile, TranslationStage::Construction);
  Translator t(propositions, options, absorb);
  t.budget_.left = budget;
  try {
    if (!t.collect_states(f) || !t.build_gba(f)) {
      if (error.empty()) error = t.error;
      return std::nullopt;
    }
  } catch (const TooLarge&) {
    if (error.empty())
      error = "the formula is too large to translate: its automaton's construction exceeds the work limit (" +
              std::to_string(options.max_work) + " steps; TranslateOptions::max_work)";
    return std::nullopt;
  }
  const std::uint64_t work = budget - t.budget_.left;
  t.merge_equivalent_gba_states();
  GeneralizedBuchi gba = options.postprocess ? without_covered_edges(t.gba()) : t.gba();
  return Construction{std::move(gba), !t.absorbed_anything(), work};
}

/// The degeneralization counting the acceptance sets in their own order.
BuchiAutomaton first_degeneralization(const GeneralizedBuchi& gba, const std::vector<std::string>& propositions) {
  std::vector<int> order(gba.acceptance_sets);
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  return remove_useless_states(degeneralize(gba, propositions, order));
}

/// The smallest reduced degeneralization of `gba` (the first order's on
/// ties), `first` being the first order's. The order in which the
/// degeneralization counts acceptance sets changes the result's size; with
/// 2–3 sets every order is tried, and each distinct automaton (orders often
/// give the same one: symmetric eventualities, sets that share an SCC's
/// counter) reduced once. Unreduced without postprocessing.
BuchiAutomaton smallest_degeneralization(const GeneralizedBuchi& gba, const std::vector<std::string>& propositions,
                                         const TranslateOptions& options, BuchiAutomaton first) {
  const StageClock clock(options.profile, TranslationStage::Reduction);
  if (!options.postprocess) return first;
  const bool try_orders = gba.acceptance_sets >= 2 && gba.acceptance_sets <= 3;
  std::vector<int> order(gba.acceptance_sets);
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::vector<BuchiAutomaton> tried;
  if (try_orders) tried.push_back(first);
  BuchiAutomaton best = reduce(std::move(first), 1500, 1'000'000, false);
  while (try_orders && std::next_permutation(order.begin(), order.end())) {
    BuchiAutomaton ba = remove_useless_states(degeneralize(gba, propositions, order));
    if (std::find(tried.begin(), tried.end(), ba) != tried.end()) continue;
    tried.push_back(ba);
    BuchiAutomaton reduced = reduce(std::move(ba), 1500, 1'000'000, false);
    if (reduced.num_states() < best.num_states()) best = std::move(reduced);
  }
  return best;
}

/// The two constructions: with absorbed obligations (linear on G F
/// conjunctions, where the plain one is exponential) and without (smaller on
/// some formulas, where the pending obligations the absorbed construction
/// forgets let the degeneralization count less; ties go to it: its automata
/// commit to an order of the eventualities later, more freedom for the plan's
/// lasso search). The absorbed one runs first and sets the plain one's
/// budget, in proportion to its work (where absorption made the automaton
/// linear, the plain one would spend the whole budget failing). Its
/// automaton is reduced only when the plain construction failed or reduced
/// to more states than the absorbed one has before reduction: on the
/// patterns and random500 it is never smaller than the plain one's
/// (docs/translator.md). Nothing, with `error` set, only when both fail.
std::optional<BuchiAutomaton> smallest_construction(Formula f, const std::vector<std::string>& propositions,
                                                    const TranslateOptions& options, std::string& error) {
  std::optional<Construction> absorbed = construct(f, propositions, options, true, options.max_work, error);
  std::optional<BuchiAutomaton> first;
  if (absorbed) {
    const StageClock clock(options.profile, TranslationStage::Reduction);
    first = first_degeneralization(absorbed->gba, propositions);
    // What translate() makes with every reduction off: the negation's
    // automaton when ¬f is translated later.
    if (options.cache && options.postprocess && !options.cache->unreduced(f)) options.cache->keep_unreduced(f, *first);
    // Unreduced, the first construction will do.
    if (absorbed->plain || !options.postprocess)
      return smallest_degeneralization(absorbed->gba, propositions, options, std::move(*first));
  }
  const std::uint64_t budget =
      absorbed ? std::min(options.max_work, 50 * absorbed->work + 1'000'000) : options.max_work;
  std::optional<BuchiAutomaton> result;
  if (const auto plain = construct(f, propositions, options, false, budget, error))
    result =
        smallest_degeneralization(plain->gba, propositions, options, first_degeneralization(plain->gba, propositions));
  if (absorbed && (!result || first->num_states() < result->num_states())) {
    BuchiAutomaton other = smallest_degeneralization(absorbed->gba, propositions, options, std::move(*first));
    if (!result || other.num_states() < result->num_states()) result = std::move(other);
  }
  return result;
}

/// Merging tries each pair of states at most once, each with a product walk
/// within one work budget: cheap up to this size, where it still removes
/// states (docs/translator.md has the figures).
constexpr std::size_t kMostStatesToMerge = 40;
/// Words try to refute every merge first up to this size (docs/translator.md).
constexpr std::size_t kMostStatesToRefute = 16;

/// The reductions after the construction, each kept only when it makes the
/// automaton smaller, in order: reverse simulation, simulation without
/// transient marks, WDBA minimisation of obligations, the containment rewrite
/// and state merging (the last three against an automaton of the negation,
/// built at most once).
class Reductions {
 public:
  Reductions(ltl::FormulaFactory& factory, Formula formula, Formula f, const std::vector<std::string>& propositions,
             const TranslateOptions& options, SourceSite at, std::optional<BuchiAutomaton>& result)
      : factory_(factory),
        formula_(formula),
        f_(f),
        propositions_(propositions),
        options_(options),
        at_(at),
        result_(result) {}

  void run() {
    reverse();
    transient();
    obligations();
    containment();
    merging();
  }

 private:
  std::size_t states() const { return result_->num_states(); }

  /// Reverse simulation once, on the smallest candidate (it costs as much as
  /// the direct one); when it merges states, direct simulation again. Only
  /// where merging does not reach, as for containment: on the patterns and
  /// random500 it removes no state that merging keeps, and none from
  /// automata of up to three states (docs/translator.md).
  void reverse() {
    if (!options_.postprocess || !options_.reverse_simulation || states() <= 1) return;
    if (options_.merge_states && states() <= kMostStatesToMerge) return;
    const StageClock clock(options_.profile, TranslationStage::Reverse);
    BuchiAutomaton merged = reverse_quotient(*result_);
    if (merged.num_states() < states()) result_ = reduce(std::move(merged), 1500, 1'000'000, false);
  }

  /// The simulation marks states on no cycle accepting (their mark is free),
  /// which lets them be simulated by more states but keeps a transient state
  /// apart from a non-accepting twin (the initial state of G b & F G !a,
  /// which G(b xor (G F a & G F b)) becomes, and its loop): once more with
  /// them non-accepting, on the chosen result (which, without such states,
  /// is already reduced: the marking changes nothing).
  void transient() {
    if (!options_.postprocess || states() <= 1 || !has_transient_states(*result_)) return;
    const StageClock clock(options_.profile, TranslationStage::Transient);
    BuchiAutomaton other = reduce(*result_, 1500, 1'000'000, false, false);
    if (other.num_states() < states()) result_ = std::move(other);
  }

  /// The minimal weak deterministic automaton when the language is an
  /// obligation. The powerset construction is exact for obligation languages
  /// (Dax, Eisinger & Klaedtke 2007). A syntactic obligation is one; any other
  /// formula's result must agree with the automaton and its negation's. Only
  /// a smaller automaton is worth building.
  void obligations() {
    if (!options_.minimize_obligations || states() <= 2) return;
    const StageClock clock(options_.profile, TranslationStage::Obligation);
    obligation_ = ltl::syntactic_classes(f_).obligation;
    WdbaLimits limits;
    limits.fewer_useful_states_than = states();
    auto w = minimize_wdba(*result_, limits);
    if (!w) return;
    BuchiAutomaton trimmed = remove_useless_states(*w);  // the checks need w complete
    if (trimmed.num_states() >= states()) return;
    // The half without the negation first: where it fails (most formulas
    // that are not obligations), no negation is built. Any automaton of the
    // negation serves.
    if (!obligation_ && wdba_includes(*w, *result_).value_or(false)) {
      const BuchiAutomaton* n = unreduced_negation(options_.max_states, options_.max_work);
      obligation_ = n && wdba_excludes(*w, *n).value_or(false);
    }
    if (obligation_) result_ = std::move(trimmed);
  }

  /// Merging is left to automata of 4 to 40 states whose language is not
  /// known to be an obligation: an obligation's automaton is step 5's
  /// business, and on the patterns and random500 merging never removed a
  /// state from one (docs/translator.md).
  bool merging_applies() const {
    return options_.merge_states && !obligation_ && states() >= 4 && states() <= kMostStatesToMerge;
  }

  /// Containment checks cost constructions, and a rewrite one more
  /// translation: only where it could remove states that matter (automata of
  /// up to three states gain nothing from it) and that merging does not
  /// reach: on the patterns and random500 it removes no state that merging
  /// keeps (docs/translator.md).
  void containment() {
    const bool merging_reaches = options_.merge_states && states() <= kMostStatesToMerge;
    if (!options_.containment || states() < 4 || merging_reaches) return;
    const StageClock clock(options_.profile, TranslationStage::Containment);
    const Formula g = simplify_by_containment(factory_, f_, propositions_);
    if (g == f_) return;
    TranslateOptions inner = options_;
    inner.profile = nullptr;
    inner.containment = false;
    inner.merge_states = false;  // merged after, once, whichever result is kept
    Diagnostics ignored;
    auto other = translate(factory_, g, propositions_, ignored, inner, at_);
    if (other && other->num_states() < states()) result_ = std::move(other);
  }

  /// Merging costs an automaton of the negation and a product per pair: on
  /// the patterns and random500, automata of up to three states gain nothing.
  /// A negation far costlier than the formula is not worth a few states:
  /// unless the obligation check built it already, its construction gets a
  /// small budget (milliseconds), and no merging happens when that runs out.
  void merging() {
    if (!merging_applies()) return;
    const StageClock clock(options_.profile, TranslationStage::Merge);
    // Words refute most failing pairs without the negation: where they
    // refute every pair, nothing would merge, and no negation is built.
    // Larger automata have many pairs to refute, and rarely all of them.
    MergeRefutations words;
    if (states() <= kMostStatesToRefute) words = refute_merges_by_words(*result_);
    if (words.all) return;
    const BuchiAutomaton* n = unreduced_negation(std::min<std::size_t>(options_.max_states, 5000),
                                                 std::min<std::uint64_t>(options_.max_work, 2'000'000));
    if (!n) return;
    BuchiAutomaton merged = merge_states(*result_, *n, 100'000, words.refuted);
    if (merged.num_states() < states())
      result_ = options_.postprocess ? reduce(std::move(merged), 1500, 1'000'000, false) : std::move(merged);
  }

  /// The negation's first construction, unreduced (exact, and the cheapest
  /// automaton of it): built at most once, within the limits of the first
  /// stage that asks for it.
  const BuchiAutomaton* unreduced_negation(std::size_t max_states, std::uint64_t max_work) {
    if (!negation_built_) {
      const StageClock clock(options_.profile, TranslationStage::Negation);
      negation_built_ = true;
      TranslateOptions inner = options_;
      inner.profile = nullptr;
      inner.postprocess = false;
      inner.minimize_obligations = false;
      inner.containment = false;
      inner.merge_states = false;
      inner.max_states = max_states;
      inner.max_work = max_work;
      Diagnostics ignored;
      negation_ = translate(factory_, factory_.not_(formula_), propositions_, ignored, inner, at_);
    }
    return negation_ ? &*negation_ : nullptr;
  }

  ltl::FormulaFactory& factory_;
  Formula formula_;  ///< as given
  Formula f_;        ///< as translated (simplified)
  const std::vector<std::string>& propositions_;
  const TranslateOptions& options_;
  SourceSite at_;
  std::optional<BuchiAutomaton>& result_;
  std::optional<BuchiAutomaton> negation_;
  bool negation_built_ = false;
  bool obligation_ = false;  ///< the language is known to be an obligation (step 5)
};

}  // namespace

std::optional<BuchiAutomaton> translate(ltl::FormulaFactory& factory, ltl::Formula formula,
                                        const std::vector<std::string>& propositions, Diagnostics& diagnostics,
                                        const TranslateOptions& options, SourceSite at) {
  std::optional<StageClock> clock(std::in_place, options.profile, TranslationStage::Simplify);
  const Formula f = options.simplify_formula ? ltl::simplify(factory, formula) : ltl::to_nnf(factory, formula);
  clock.reset();
  if (f == factory.ff()) return empty_automaton(propositions);
  const bool unreduced_only =
      !options.postprocess && !options.minimize_obligations && !options.containment && !options.merge_states;
  if (options.cache && unreduced_only)
    if (const BuchiAutomaton* kept = options.cache->unreduced(f)) {
      // Its labels use the canonical propositions, the same indices here.
      BuchiAutomaton copy = with_prime_labels(*kept);
      copy.propositions = propositions;
      return copy;
    }
  std::string error;
  std::optional<BuchiAutomaton> result = smallest_construction(f, propositions, options, error);
  if (!result) {
    diagnostics.error(at, error);
    return result;
  }
  Reductions(factory, formula, f, propositions, options, at, result).run();
  if (options.cache && unreduced_only) options.cache->keep_unreduced(f, *result);
  *result = with_prime_labels(std::move(*result));
  return result;
}

}  // namespace ltl2cbf::automata
