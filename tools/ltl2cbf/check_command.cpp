// ltl2cbf check: compile a mission and report, writing nothing.
#include <iostream>

#include "commands.hpp"

namespace ltl2cbf::cli {

Command add_check(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "check a mission file (.ltl): diagnostics only");
  auto path = std::make_shared<std::string>();
  cmd->add_option("MISSION", *path, "the mission file ('-' reads stdin)")->required();
  return [path]() {
    driver::CompileOptions options;
    options.progress = terminal_progress();
    const driver::Compilation c = driver::compile_mission_file(*path, options);
    if (report(c.diagnostics) || !c.ok()) return 1;
    std::cout << *path << ": ok: ";
    if (c.automata.size() == 1)
      std::cout << c.plan->automaton_states << "-state automaton";
    else
      std::cout << c.automata.size() << " independent parts (" << c.plan->automaton_states << " automaton states)";
    std::cout << ", a plan of " << c.plan->prefix_problems.size() << " + " << c.plan->cycle_problems.size()
              << " problems (cycle)\n";
    return 0;
  };
}

}  // namespace ltl2cbf::cli
