#include "ltl2cbf/support/number_text.hpp"

#include <charconv>
#include <cstdio>

namespace ltl2cbf {

std::string shortest_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string cpp_literal(double v) {
  std::string s = shortest_text(v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string cpp_minus(double v) { return v < 0 ? " + " + cpp_literal(-v) : " - " + cpp_literal(v); }

std::string short_text(double v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace ltl2cbf
