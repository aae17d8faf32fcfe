#include "ltl2cbf/automata/gba.hpp"

namespace ltl2cbf::automata {

bool acceptance_implies(const GbaEdge& e, int k, int j) {
  if (!e.any(k) || e.full(j)) return true;
  if (!e.any(j)) return false;
  const std::vector<Cube>& to = *e.letters_in(j);
  if (e.full(k)) return implies(e.label, to);
  for (const Cube& c : *e.letters_in(k))
    if (!implies(c, to)) return false;
  return true;
}

bool acceptance_covers(const GbaEdge& j, const GbaEdge& i, std::size_t sets) {
  for (std::size_t k = 0; k < sets; ++k) {
    const int s = static_cast<int>(k);
    if (!i.any(s) || j.full(s)) continue;
    if (!j.any(s)) return false;
    const std::vector<Cube>& to = *j.letters_in(s);
    if (i.full(s)) {
      if (!implies(i.label, to)) return false;
    } else {
      for (const Cube& c : *i.letters_in(s))
        if (!implies(c, to)) return false;
    }
  }
  return true;
}

}  // namespace ltl2cbf::automata
