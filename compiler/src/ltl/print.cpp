#include "ltl2cbf/ltl/print.hpp"

#include <string>

namespace ltl2cbf::ltl {
namespace {

bool is_keyword(std::string_view s) {
  return s == "true" || s == "false" || s == "xor" || s == "U" || s == "W" || s == "R" || s == "V" || s == "M" ||
         s == "F" || s == "G" || s == "X";
}

bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool needs_quotes(const std::string& name) {
  if (name.empty() || !is_alpha(name[0]) || is_keyword(name)) return true;
  for (char c : name)
    if (!is_alpha(c) && !is_digit(c) && c != '.') return true;
  // A word starting with F, G or X lexes as that operator unless a digit follows.
  if ((name[0] == 'F' || name[0] == 'G' || name[0] == 'X') && (name.size() < 2 || !is_digit(name[1]))) return true;
  return false;
}

bool is_atomic_for_print(Formula f) {
  switch (f->op()) {
    case Op::True:
    case Op::False:
    case Op::Ap:
    case Op::Not:
    case Op::F:
    case Op::G: return true;
    default: return false;
  }
}

void print(std::string& out, Formula f);

void print_operand(std::string& out, Formula f) {
  if (is_atomic_for_print(f)) {
    print(out, f);
  } else {
    out += '(';
    print(out, f);
    out += ')';
  }
}

void print(std::string& out, Formula f) {
  switch (f->op()) {
    case Op::False: out += '0'; return;
    case Op::True: out += '1'; return;
    case Op::Ap:
      if (needs_quotes(f->name())) {
        out += '"';
        out += f->name();
        out += '"';
      } else {
        out += f->name();
      }
      return;
    case Op::Not:
    case Op::F:
    case Op::G:
      out += op_name(f->op());
      print_operand(out, f->child(0));
      return;
    case Op::And:
    case Op::Or: {
      const char* sep = f->op() == Op::And ? " & " : " | ";
      for (std::size_t i = 0; i < f->size(); ++i) {
        if (i) out += sep;
        print_operand(out, f->child(i));
      }
      return;
    }
    default:
      print_operand(out, f->child(0));
      out += ' ';
      out += op_name(f->op());
      out += ' ';
      print_operand(out, f->child(1));
      return;
  }
}

}  // namespace

std::string to_string(Formula f) {
  std::string out;
  print(out, f);
  return out;
}

}  // namespace ltl2cbf::ltl
