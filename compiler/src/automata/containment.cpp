#include "ltl2cbf/automata/containment.hpp"

#include <map>
#include <unordered_map>

#include "ltl2cbf/ltl/implication.hpp"
#include "ltl2cbf/ltl/simplify.hpp"

namespace ltl2cbf::automata {
namespace {

using ltl::Formula;
using ltl::Op;

class Simplifier {
 public:
  Simplifier(ltl::FormulaFactory& m, const std::vector<std::string>& propositions, const ContainmentOptions& options)
      : m_(m), propositions_(propositions), options_(options) {}

  Formula rewrite(Formula f) {
    if (f->is_boolean()) return f;
    if (const auto it = done_.find(f); it != done_.end()) return it->second;
    std::vector<Formula> kids;
    for (Formula c : f->children()) kids.push_back(rewrite(c));
    Formula out = m_.make(f->op(), kids);
    if (out->op() == f->op() && out->size() == kids.size()) out = rewrite_node(out);
    done_.emplace(f, out);
    return out;
  }

 private:
  /// Whether L(a) ⊆ L(b), when it can be decided within the budgets.
  bool implies(Formula a, Formula b) {
    if (syntactic_(a, b)) return true;
    if (a->is_boolean() || b->is_boolean()) return false;  // worth a check only between temporal sides
    const auto key = std::make_pair(a, b);
    if (const auto it = memo_.find(key); it != memo_.end()) return it->second;
    bool result = false;
    if (checks_ < options_.max_checks) {
      ++checks_;
      result = satisfiable(m_, m_.and_(a, ltl::to_nnf(m_, m_.not_(b))), propositions_, options_.check_work) == false;
    }
    memo_.emplace(key, result);
    return result;
  }
  Formula rewrite_node(Formula f) {
    return ltl::rewrite_by_implication(
        m_, f, [&](Formula a, Formula b) { return implies(a, b); },
        [&](Formula a) { return ltl::to_nnf(m_, m_.not_(a)); });
  }

  ltl::FormulaFactory& m_;
  const std::vector<std::string>& propositions_;
  const ContainmentOptions& options_;
  std::size_t checks_ = 0;
  std::map<std::pair<Formula, Formula>, bool> memo_;
  ltl::SyntacticImplication syntactic_;
  std::unordered_map<Formula, Formula> done_;
};

}  // namespace

ltl::Formula simplify_by_containment(ltl::FormulaFactory& factory, ltl::Formula f,
                                     const std::vector<std::string>& propositions, const ContainmentOptions& options) {
  Simplifier s(factory, propositions, options);
  return ltl::simplify(factory, s.rewrite(f));
}

}  // namespace ltl2cbf::automata
