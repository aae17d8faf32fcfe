// ltl2cbf check: compile a mission and report, writing nothing.
#include <iostream>

#include "commands.hpp"

namespace ltl2cbf::cli {

Command add_check(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "check a mission file (.ltl): diagnostics only");
  auto path = std::make_shared<std::string>();
  cmd->add_option("MISSION", *path, "the mission file ('-' reads stdin)")->required();
  return [path]() {
    const driver::Compilation c = driver::compile_mission_file(*path);
    if (report(c.diagnostics) || !c.ok()) return 1;
    std::cout << *path << ": ok: " << c.plan->automaton_states << "-state automaton, a plan of "
              << c.plan->prefix_problems.size() << " + " << c.plan->cycle_problems.size() << " problems (cycle)\n";
    return 0;
  };
}

}  // namespace ltl2cbf::cli
