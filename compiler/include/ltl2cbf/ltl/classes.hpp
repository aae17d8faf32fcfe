// Syntactic classes of the temporal hierarchy (Manna & Pnueli 1990;
// Černá & Pelánek, "Relating hierarchy of temporal properties to model
// checking", MFCS 2003): sufficient, not necessary, conditions for a formula
// to express a safety, guarantee or obligation property.
#pragma once

#include "ltl2cbf/ltl/formula.hpp"

namespace ltl2cbf::ltl {

struct SyntacticClasses {
  bool safety = true;      ///< every violation has a finite bad prefix
  bool guarantee = true;   ///< every satisfaction has a finite good prefix
  bool obligation = true;  ///< a Boolean combination of safety and guarantee
};

/// The classes `f` belongs to by construction: safety formulas are built
/// from Boolean ones with ∧, ∨, G, R, W; guarantee formulas with ∧, ∨, F, U,
/// M; negation swaps the two; obligations are Boolean combinations of both.
/// A formula outside a class may still express a property of that class
/// (`G F a | G a | F !a` is valid).
SyntacticClasses syntactic_classes(Formula f);

}  // namespace ltl2cbf::ltl
