// Numbers as text that reads back bit for bit (std::to_chars, shortest
// round-trip), for generated code, plan files and messages.
#pragma once

#include <string>

namespace ltl2cbf {

/// Shortest round-trip decimal: "0.8", "1", "1e-160". Non-finite values
/// give "inf", "-inf", "nan".
std::string shortest_text(double v);
/// A C++ double literal: shortest round-trip with ".0" added where it would
/// read as an integer. Precondition: v is finite.
std::string cpp_literal(double v);
/// " - v" written as " + |v|" when v is negative (for generated code).
std::string cpp_minus(double v);
/// A short "%g" rendering for messages.
std::string short_text(double v, int digits = 6);

}  // namespace ltl2cbf
