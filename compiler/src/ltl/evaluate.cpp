#include "ltl2cbf/ltl/evaluate.hpp"

#include <unordered_map>

namespace ltl2cbf::ltl {
namespace {

class Evaluator {
 public:
  Evaluator(const LassoWord& w, const std::vector<std::string>& props) : word_(w) {
    for (std::size_t i = 0; i < props.size(); ++i) index_.emplace(props[i], i);
    n_ = w.prefix.size() + w.cycle.size();
  }

  const std::vector<bool>& values(Formula f) {
    if (auto it = memo_.find(f); it != memo_.end()) return it->second;
    std::vector<bool> v(n_, false);
    switch (f->op()) {
      case Op::False: break;
      case Op::True: v.assign(n_, true); break;
      case Op::Ap: {
        auto it = index_.find(f->name());
        if (it != index_.end())
          for (std::size_t i = 0; i < n_; ++i) v[i] = letter(i).test(it->second);
        break;
      }
      case Op::Not: {
        const auto& a = values(f->child(0));
        for (std::size_t i = 0; i < n_; ++i) v[i] = !a[i];
        break;
      }
      case Op::And:
      case Op::Or: {
        const bool conj = f->op() == Op::And;
        v.assign(n_, conj);
        for (Formula c : f->children()) {
          const auto& a = values(c);
          for (std::size_t i = 0; i < n_; ++i) v[i] = conj ? (v[i] && a[i]) : (v[i] || a[i]);
        }
        break;
      }
      case Op::Xor:
      case Op::Implies:
      case Op::Equiv: {
        const auto a = values(f->child(0));
        const auto& b = values(f->child(1));
        for (std::size_t i = 0; i < n_; ++i)
          v[i] = f->op() == Op::Xor ? a[i] != b[i] : f->op() == Op::Implies ? (!a[i] || b[i]) : a[i] == b[i];
        break;
      }
      case Op::F: v = fixpoint(values(f->child(0)), std::vector<bool>(n_, true), false, true); break;
      case Op::G: v = fixpoint(std::vector<bool>(n_, false), values(f->child(0)), true, false); break;
      case Op::U: {
        const auto a = values(f->child(0));
        v = fixpoint(values(f->child(1)), a, false, true);
        break;
      }
      case Op::W: {
        const auto a = values(f->child(0));
        v = fixpoint(values(f->child(1)), a, true, true);
        break;
      }
      case Op::R: {
        const auto a = values(f->child(0));
        v = fixpoint(a, values(f->child(1)), true, false);
        break;
      }
      case Op::M: {
        const auto a = values(f->child(0));
        v = fixpoint(a, values(f->child(1)), false, false);
        break;
      }
    }
    return memo_.emplace(f, std::move(v)).first->second;
  }

 private:
  const Bits& letter(std::size_t i) const {
    return i < word_.prefix.size() ? word_.prefix[i] : word_.cycle[i - word_.prefix.size()];
  }
  std::size_t next(std::size_t i) const { return i + 1 < n_ ? i + 1 : word_.prefix.size(); }

  // until_form: v = now | (keep & next(v))  (U, W, F);
  // release_form: v = now & (keep | next(v)) (R, M, G) — here `now` is the
  // left argument (the releaser) and `keep` the right one.
  // Least fixpoint when `greatest` is false, greatest otherwise.
  std::vector<bool> fixpoint(const std::vector<bool>& now, const std::vector<bool>& keep, bool greatest,
                             bool until_form) {
    std::vector<bool> v(n_, greatest);
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t k = n_; k-- > 0;) {
        const bool nv = until_form ? (now[k] || (keep[k] && v[next(k)])) : (keep[k] && (now[k] || v[next(k)]));
        if (nv != v[k]) {
          v[k] = nv;
          changed = true;
        }
      }
    }
    return v;
  }

  const LassoWord& word_;
  std::size_t n_ = 0;
  std::unordered_map<std::string, std::size_t> index_;
  std::unordered_map<Formula, std::vector<bool>> memo_;
};

}  // namespace

bool evaluate(Formula f, const LassoWord& word, const std::vector<std::string>& propositions) {
  if (word.cycle.empty()) return false;
  Evaluator e(word, propositions);
  return e.values(f)[0];
}

}  // namespace ltl2cbf::ltl
