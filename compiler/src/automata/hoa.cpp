#include "ltl2cbf/automata/hoa.hpp"

#include <algorithm>
#include <ostream>

namespace ltl2cbf::automata {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  out += '"';
  return out;
}

void print_hoa(std::ostream& out, const BuchiAutomaton& a, const PrintOptions& options) {
  out << "HOA: v1\n";
  if (!options.name.empty()) out << "name: " << quoted(options.name) << '\n';
  out << "States: " << a.num_states() << '\n';
  out << "Start: " << a.initial << '\n';
  out << "AP: " << a.propositions.size();
  for (const std::string& p : a.propositions) out << ' ' << quoted(p);
  out << '\n';
  out << "acc-name: Buchi\n";
  out << "Acceptance: 1 Inf(0)\n";
  out << "properties: trans-labels explicit-labels state-acc";
  if (a.is_deterministic()) out << " deterministic";
  if (a.is_complete()) out << " complete";
  if (options.stutter_invariant) out << " stutter-invariant";
  out << '\n';
  out << "--BODY--\n";
  for (std::uint32_t s = 0; s < a.num_states(); ++s) {
    out << "State: " << s;
    if (a.accepting[s]) out << " {0}";
    out << '\n';
    for (const auto& [target, label] : a.merged_edges(s)) out << '[' << hoa_label(label) << "] " << target << '\n';
  }
  out << "--END--\n";
}

void print_dot(std::ostream& out, const BuchiAutomaton& a, const PrintOptions& options) {
  out << "digraph \"\" {\n";
  out << "  rankdir=LR\n";
  if (!options.name.empty()) out << "  label=" << quoted(options.name) << "\n  labelloc=\"t\"\n";
  out << "  node [shape=\"circle\"]\n";
  out << "  I [label=\"\", style=invis, width=0]\n";
  out << "  I -> " << a.initial << '\n';
  for (std::uint32_t s = 0; s < a.num_states(); ++s) {
    out << "  " << s << " [label=\"" << s << '"';
    if (a.accepting[s]) out << ", peripheries=2";
    out << "]\n";
    for (const auto& [target, label] : a.merged_edges(s)) {
      out << "  " << s << " -> " << target << " [label=" << quoted(named_label(label, a.propositions));
      const std::pair<std::uint32_t, std::uint32_t> edge{s, target};
      if (std::find(options.highlight.begin(), options.highlight.end(), edge) != options.highlight.end())
        out << ", penwidth=3, color=\"#d62728\", fontcolor=\"#d62728\"";
      out << "]\n";
    }
  }
  out << "}\n";
}

}  // namespace ltl2cbf::automata
