// Rewriting of LTL formulas: negation normal form and language-preserving
// simplifications that make the automata smaller.
#pragma once

#include "ltl2cbf/ltl/formula.hpp"

namespace ltl2cbf::ltl {

/// Negation normal form: negations only on atomic propositions; xor, ->, <->
/// expanded; operators left are true false ap !ap & | U R W M F G.
/// Postcondition: the result is equivalent to `f`.
Formula to_nnf(FormulaFactory& factory, Formula f);

/// NNF followed by bottom-up rewriting to a fixpoint. Every rule is an
/// equivalence (the oracle tests check this on random formulas):
///  - Etessami & Holzmann, "Optimizing Büchi automata" (CONCUR 2000), §4:
///    F e = e and a U e = e for purely eventual e; G u = u and a R u = u for
///    purely universal u (so F F a = F a, G F G a = F G a, F G F a = G F a);
///    F(a & s) = F a & s and G(a | s) = G a | s for s both eventual and universal;
///    for such s (suspendable: true at every position or at none) also
///    s U b = b | (s & F b), s W b = s | b, s R b = G b | (s & b), s M b = s & b;
///    a W e = e | G a for eventual e, a M u = u & F a for universal u.
///  - Somenzi & Bloem, "Efficient Büchi automata from LTL formulae" (CAV 2000),
///    Table 1: (a U c) & (b U c) = (a & b) U c, (a U b) | (a U c) = a U (b | c),
///    (a R b) & (a R c) = a R (b & c), (a R c) | (b R c) = (a | b) R c,
///    F G a & F G b = F G (a & b), G F a | G F b = G F (a | b).
///  - The distributive identities F a | F b = F(a | b) and G a & G b = G(a & b),
///    oriented towards one alternating-automaton state instead of two.
///  - (a U b) | G a = a W b and (a R b) & F a = a M b.
///  - Boolean absorption: a & (a | b) = a, a | (a & b) = a, and in context
///    a & ((a & b) | c) = a & (b | c), a | (b & (a | c)) = a | (b & c).
Formula simplify(FormulaFactory& factory, Formula f);

}  // namespace ltl2cbf::ltl
