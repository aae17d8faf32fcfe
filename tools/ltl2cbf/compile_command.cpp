// ltl2cbf compile: a mission → a proven plan (JSON), optionally C++ headers and the automaton as DOT.
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "commands.hpp"
#include "ltl2cbf/automata/hoa.hpp"
#include "ltl2cbf/emit/plan_c.hpp"
#include "ltl2cbf/emit/plan_cpp.hpp"
#include "ltl2cbf/plan/plan_file.hpp"

namespace ltl2cbf::cli {
namespace {

struct Options {
  std::string input, output, cpp_dir, dot, scalar = "double";
  driver::CompileOptions compile;
};

}  // namespace

Command add_compile(CLI::App& app) {
  auto* cmd = app.add_subcommand("compile", "compile a mission file into a proven plan (JSON)");
  auto o = std::make_shared<Options>();
  cmd->add_option("MISSION", o->input, "the mission file ('-' reads stdin)")->required();
  cmd->add_option("-o,--output", o->output, "write the plan as JSON to FILE (default: standard output)")
      ->type_name("FILE");
  auto* emit_cpp =
      cmd->add_option("--emit-cpp", o->cpp_dir,
                      "write plan_config.hpp and plan_data.hpp (C++17, for the runtime) and a C interface, "
                      "ltl2cbf_<mission>.h over ltl2cbf_<mission>.cpp, into DIR")
          ->type_name("DIR");
  cmd->add_option("--scalar", o->scalar,
                  "the C interface's arithmetic: double (default) or float (single-precision FPUs, e.g. Cortex-M4F)")
      ->check(CLI::IsMember({"double", "float"}))
      ->needs(emit_cpp)
      ->type_name("TYPE");
  cmd->add_option("--dot", o->dot, "write the Büchi automaton as Graphviz, the chosen lasso in bold")
      ->type_name("FILE");
  add_compile_options(cmd, o->compile);
  return [o]() {
    const driver::Compilation c = driver::compile_mission_file(o->input, o->compile);
    if (report(c.diagnostics) || !c.ok()) return 1;
    if (!write_output(o->output, plan::write_plan_json(*c.mission, *c.plan))) return 1;
    if (!o->cpp_dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(o->cpp_dir, ec);
      if (ec) return fail("cannot create directory '" + o->cpp_dir + "': " + ec.message());
      auto files = emit::emit_cpp(*c.mission, *c.plan, o->input);
      for (auto& file : emit::emit_c_interface(*c.mission, o->input,
                                               o->scalar == "float" ? emit::CScalar::kFloat : emit::CScalar::kDouble))
        files.push_back(std::move(file));
      for (const auto& file : files)
        if (!write_output((std::filesystem::path(o->cpp_dir) / file.name).string(), file.text)) return 1;
      // Fixed capacities hold every row dense: ~(16·N + 8·N) rows × (2·N + 3) columns.
      const std::size_t n = c.mission->agents.size();
      if (n > 16)
        std::fprintf(
            stderr,
            "ltl2cbf: warning: the generated plan's executor keeps its QP rows dense in fixed capacities "
            "(about %.0f KiB for %zu agents, growing as agents²): it suits firmware for small teams; run "
            "large teams with the host executor (ltl2cbf simulate, the Python module), whose rows are sparse\n",
            24.0 * static_cast<double>(n) * (2.0 * static_cast<double>(n) + 3) * 8 / 1024, n);
    }
    if (!o->dot.empty()) {
      // One graph per automaton: the formula's, or each independent part's.
      std::ostringstream dot;
      for (const auto& search : c.searches) {
        automata::PrintOptions options;
        options.name = c.searches.size() == 1
                           ? c.mission->formula_text
                           : "part " + std::to_string(&search - c.searches.data() + 1) + " of " +
                                 std::to_string(c.searches.size()) + " of " + c.mission->formula_text;
        options.highlight = search.lasso_edges;
        automata::print_dot(dot, search.automaton, options);
      }
      if (!write_output(o->dot, dot.str())) return 1;
    }
    return 0;
  };
}

}  // namespace ltl2cbf::cli
