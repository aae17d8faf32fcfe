//===--- ltl2cbf — compile LTL missions into finite-time barrier controllers ---===//
//
//   ltl2cbf translate -f FORMULA | -F FILE [--dot | --stats]
//       LTL → state-based Büchi automaton, printed as HOA v1 (default), DOT, or
//       one line `states,edges,time_us` per formula.
//   ltl2cbf check MISSION.ltl            diagnostics only
//   ltl2cbf compile MISSION.ltl [-o plan.json] [--emit-cpp DIR] [--dot automaton.dot]
//   ltl2cbf inspect plan.json            a readable summary of a plan
//   ltl2cbf simulate MISSION.ltl         closed-loop simulation with a trace monitor
//
// A thin driver: parsing, translation and printing are library calls; this
// file only reads arguments and files and decides where output goes.
//===----------------------------------------------------------------------===//
#include <chrono>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "ltl2cbf/automata/hoa.hpp"
#include "ltl2cbf/automata/translate.hpp"
#include "ltl2cbf/ltl/parse.hpp"
#include "ltl2cbf/support/diagnostic.hpp"

namespace {

using namespace ltl2cbf;

constexpr const char* kUsage =
    "usage: ltl2cbf <command> [options]\n"
    "\n"
    "commands:\n"
    "  translate   translate next-free LTL formulas into Büchi automata\n"
    "  check       check a mission file (.ltl): diagnostics only\n"
    "  compile     compile a mission file into a checked plan (JSON)\n"
    "  inspect     summarize a plan (JSON)\n"
    "  simulate    run a mission's plan in closed loop and check the trace\n"
    "\n"
    "ltl2cbf translate (-f FORMULA | -F FILE)... [--hoa | --dot | --stats]\n"
    "  -f FORMULA  translate FORMULA (Spot's LTL syntax, without X)\n"
    "  -F FILE     translate each non-empty line of FILE ('-' reads stdin)\n"
    "  --hoa       print HOA v1 (default), as Spot's ltl2tgba -B does\n"
    "  --dot       print Graphviz DOT\n"
    "  --stats     print 'states,edges,time_us' per formula\n"
    "\n"
    "ltl2cbf check MISSION.ltl\n"
    "ltl2cbf compile MISSION.ltl [-o plan.json] [--emit-cpp DIR] [--dot automaton.dot]\n"
    "  -o FILE     write the plan as JSON to FILE (default: standard output)\n"
    "  --emit-cpp DIR  write plan_config.hpp and plan_data.hpp (C++17, for the runtime) into DIR\n"
    "  --dot FILE  write the Büchi automaton as Graphviz, the chosen lasso in bold\n"
    "ltl2cbf inspect plan.json\n"
    "ltl2cbf simulate MISSION.ltl [--cycles K] [--time T] [--dt DT] [--csv FILE] [--figures PREFIX]\n"
    "  --cycles K     stop after K completed cycles (default 3)\n"
    "  --time T       stop after T seconds (default: from the plan's time bounds)\n"
    "  --dt DT        control period (default: the mission's dt)\n"
    "  --csv FILE     every step: time, poses, active problem, every h, QP status\n"
    "  --figures P    P_trajectories.{svg,png} (Fig. 1) and P_barriers.{svg,png} (Fig. 2)\n";

enum class Format { Hoa, Dot, Stats };

struct Input {
  std::unique_ptr<SourceBuffer> source;
  std::vector<SourceRange> lines;  // one formula each
};

}  // namespace

namespace ltl2cbf::cli {
int check_command(const std::vector<std::string>& args);
int compile_command(const std::vector<std::string>& args);
int inspect_command(const std::vector<std::string>& args);
int simulate_command(const std::vector<std::string>& args);
}  // namespace ltl2cbf::cli

namespace {

using namespace ltl2cbf;

int usage_error(const std::string& message) {
  std::cerr << "ltl2cbf: error: " << message << "\n\n" << kUsage;
  return 1;
}

bool read_file(const std::string& path, std::string& text) {
  if (path == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    return true;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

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

int translate_command(const std::vector<std::string>& args) {
  Format format = Format::Hoa;
  std::vector<Input> inputs;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--hoa") format = Format::Hoa;
    else if (a == "--dot") format = Format::Dot;
    else if (a == "--stats") format = Format::Stats;
    else if (a == "-h" || a == "--help") { std::cout << kUsage; return 0; }
    else if (a == "-f" || a == "-F") {
      if (i + 1 == args.size()) return usage_error("option '" + a + "' needs an argument");
      const std::string& value = args[++i];
      Input in;
      if (a == "-f") {
        in.source = std::make_unique<SourceBuffer>("<formula>", value);
        in.lines.push_back({0, value.size()});
      } else {
        std::string text;
        if (!read_file(value, text)) return usage_error("cannot read '" + value + "'");
        in.source = std::make_unique<SourceBuffer>(value, std::move(text));
        in.lines = non_empty_lines(in.source->text());
      }
      inputs.push_back(std::move(in));
    } else {
      return usage_error("unknown option '" + a + "'");
    }
  }
  if (inputs.empty()) return usage_error("translate needs a formula (-f) or a file (-F)");

  bool failed = false;
  std::ostringstream out;
  for (const Input& in : inputs) {
    for (SourceRange line : in.lines) {
      Diagnostics diagnostics;
      ltl::FormulaFactory factory;
      const ltl::ParsedFormula parsed = ltl::parse_formula(factory, *in.source, line, diagnostics);
      if (parsed) {
        const auto start = std::chrono::steady_clock::now();
        const auto result = automata::translate(factory, parsed.formula, parsed.ap_names);
        const auto micros = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start);
        if (!result.automaton) {
          diagnostics.error(in.source.get(), line, result.error);
        } else {
          const automata::PrintOptions options{ltl::to_string(parsed.formula), true};
          if (format == Format::Hoa) automata::print_hoa(out, *result.automaton, options);
          else if (format == Format::Dot) automata::print_dot(out, *result.automaton, options);
          else out << result.automaton->num_states() << ',' << result.automaton->num_edges() << ','
                   << static_cast<long long>(micros.count() + 0.5) << '\n';
        }
      }
      if (diagnostics.has_errors()) {
        std::cout << out.str() << std::flush;
        out.str("");
        format_diagnostics(std::cerr, diagnostics);
        failed = true;
      }
    }
  }
  std::cout << out.str();
  return failed ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usage_error("no command given");
  const std::string command = args.front();
  args.erase(args.begin());
  if (command == "translate") return translate_command(args);
  if (command == "check") return ltl2cbf::cli::check_command(args);
  if (command == "compile") return ltl2cbf::cli::compile_command(args);
  if (command == "inspect") return ltl2cbf::cli::inspect_command(args);
  if (command == "simulate") return ltl2cbf::cli::simulate_command(args);
  if (command == "-h" || command == "--help" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (command == "--version") {
    std::cout << "ltl2cbf 0.1.0\n";
    return 0;
  }
  return usage_error("unknown command '" + command + "'");
}
