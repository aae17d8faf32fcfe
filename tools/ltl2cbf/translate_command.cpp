// ltl2cbf translate: next-free LTL formulas → state-based Büchi automata (HOA v1, DOT or sizes).
#include <sstream>

#include "commands.hpp"
#include "ltl2cbf/automata/hoa.hpp"
#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/ltl/print.hpp"

namespace ltl2cbf::cli {
namespace {

struct Input {
  std::unique_ptr<SourceBuffer> source;
  std::vector<SourceRange> lines;  ///< one formula each
};

std::vector<SourceRange> non_empty_lines(const std::string& text) {
  std::vector<SourceRange> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    if (text.find_first_not_of(" \t\r", start) < end) out.push_back({start, end});
    start = end + 1;
  }
  return out;
}

struct Options {
  std::vector<std::pair<char, std::string>> inputs;  ///< ('f', formula) or ('F', file), in command-line order
  bool hoa = false, dot = false, stats = false;
  std::vector<std::string> without;  ///< reductions switched off
  std::string profile;               ///< where to write the time per stage ("" for nowhere)
};

/// `stage,runs,microseconds,share` per stage, the shares of the total in percent.
std::string profile_csv(const automata::TranslationProfile& p) {
  double total = 0;
  for (double t : p.microseconds) total += t;
  std::ostringstream out;
  out << "stage,runs,microseconds,share\n";
  for (std::size_t i = 0; i < automata::kTranslationStages; ++i) {
    out << automata::stage_name(static_cast<automata::TranslationStage>(i)) << ',' << p.runs[i] << ','
        << static_cast<long long>(p.microseconds[i] + 0.5) << ',';
    out << std::fixed;
    out.precision(1);
    out << (total > 0 ? 100 * p.microseconds[i] / total : 0.0) << '\n';
    out.unsetf(std::ios::floatfield);
  }
  return out.str();
}

}  // namespace

Command add_translate(CLI::App& app) {
  auto* cmd = app.add_subcommand("translate", "translate next-free LTL formulas into Büchi automata");
  auto o = std::make_shared<Options>();
  cmd->add_option_function<std::string>(
         "-f,--formula",
         [o](const std::string& v) {
           o->inputs.push_back({'f', v});
         },
         "translate FORMULA (Spot's LTL syntax, without X)")
      ->type_name("FORMULA")
      ->trigger_on_parse()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option_function<std::string>(
         "-F,--file",
         [o](const std::string& v) {
           o->inputs.push_back({'F', v});
         },
         "translate each non-empty line of FILE ('-' reads stdin)")
      ->type_name("FILE")
      ->trigger_on_parse()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  auto* hoa = cmd->add_flag("--hoa", o->hoa, "print HOA v1 (default), as Spot's ltl2tgba -B does");
  auto* dot = cmd->add_flag("--dot", o->dot, "print Graphviz DOT");
  auto* stats = cmd->add_flag("--stats", o->stats, "print 'states,edges,time_us' per formula");
  cmd->add_option("--without", o->without,
                  "switch a reduction off (repeatable): simplify (formula rewriting), simulation (automaton "
                  "reduction), reverse (reverse-simulation quotients), wdba (obligation minimisation), "
                  "containment (containment-based rewriting), merge (state merging checked against the negation)")
      ->type_name("REDUCTION")
      ->check(CLI::IsMember({"simplify", "simulation", "reverse", "wdba", "containment", "merge"}));
  cmd->add_option("--profile", o->profile,
                  "write the time each stage of the translation took, summed over the formulas, to FILE as CSV "
                  "(stage,runs,microseconds,share; '-' for standard output, after the automata)")
      ->type_name("FILE");
  hoa->excludes(dot)->excludes(stats);
  dot->excludes(stats);
  return [o, cmd]() {
    if (o->inputs.empty()) return fail("translate needs a formula (-f) or a file (-F); see 'ltl2cbf translate --help'");
    (void)cmd;
    automata::TranslateOptions options;
    automata::TranslationProfile profile;
    if (!o->profile.empty()) options.profile = &profile;
    for (const std::string& r : o->without) {
      if (r == "simplify") options.simplify_formula = false;
      if (r == "simulation") options.postprocess = false;
      if (r == "reverse") options.reverse_simulation = false;
      if (r == "wdba") options.minimize_obligations = false;
      if (r == "containment") options.containment = false;
      if (r == "merge") options.merge_states = false;
    }
    std::vector<Input> inputs;
    for (const auto& [kind, value] : o->inputs) {
      Input in;
      if (kind == 'f') {
        in.source = std::make_unique<SourceBuffer>("<formula>", value);
        in.lines.push_back({0, value.size()});
      } else {
        Diagnostics d;
        auto text = driver::read_input_file(value, d);
        if (!text) return report(d);
        in.source = std::make_unique<SourceBuffer>(value, std::move(*text));
        in.lines = non_empty_lines(in.source->text());
      }
      inputs.push_back(std::move(in));
    }
    bool failed = false;
    std::ostringstream out;
    for (const Input& in : inputs)
      for (SourceRange line : in.lines) {
        Diagnostics diagnostics;
        const driver::Translation t = driver::translate_formula(*in.source, line, diagnostics, options);
        if (t.automaton) {
          const automata::PrintOptions print{ltl::to_string(t.formula), true, {}};
          if (o->dot)
            automata::print_dot(out, *t.automaton, print);
          else if (o->stats)
            out << t.automaton->num_states() << ',' << t.automaton->num_edges() << ','
                << static_cast<long long>(t.microseconds + 0.5) << '\n';
          else
            automata::print_hoa(out, *t.automaton, print);
        }
        if (diagnostics.has_errors()) {
          // What was translated before comes first, as the formulas were given.
          if (!write_output("-", out.str())) return 1;
          out.str("");
          report(diagnostics);
          failed = true;
        }
      }
    if (!write_output("-", out.str())) return 1;
    if (!o->profile.empty() && !write_output(o->profile, profile_csv(profile))) return 1;
    return failed ? 1 : 0;
  };
}

}  // namespace ltl2cbf::cli
