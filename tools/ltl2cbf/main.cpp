//===--- ltl2cbf — compile LTL missions into finite-time barrier controllers ---===//
//
//   ltl2cbf translate -f FORMULA | -F FILE [--hoa | --dot | --stats]
//   ltl2cbf check MISSION.ltl
//   ltl2cbf compile MISSION.ltl [-o plan.json] [--emit-cpp DIR] [--dot automaton.dot]
//   ltl2cbf inspect plan.json
//   ltl2cbf simulate MISSION.ltl|plan.json [--cycles K] [--time T] [--dt DT] [--csv FILE] [--figures PREFIX]
//   ltl2cbf run | fleet | monitor MISSION.ltl|plan.json [--domain ID] [--use-sim-time] ...   (ROS 2 over DDS)
//
// A thin driver over ltl2cbf/driver.hpp: each command is one file here.
//===----------------------------------------------------------------------===//
#include <cstdio>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace ltl2cbf::cli;
  CLI::App app{"ltl2cbf: compile next-free LTL missions for robot teams into finite-time control barrier controllers",
               "ltl2cbf"};
  app.set_version_flag("--version", std::string("ltl2cbf ") + LTL2CBF_VERSION);
  app.require_subcommand(1, 1);
  app.fallthrough(false);
  const Command commands[] = {add_translate(app), add_check(app), add_compile(app), add_inspect(app), add_simulate(app),
                              add_sweep(app),     add_view(app),  add_run(app),     add_fleet(app),   add_monitor(app)};
  if (argc == 1) {
    std::cerr << app.help() << "\nltl2cbf: error: no command given\n";
    return 1;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One exit status for every usage error, as for every other error.
    std::cerr << "ltl2cbf: error: " << e.what() << "\n";
    std::cerr << "Run 'ltl2cbf --help' or 'ltl2cbf COMMAND --help' for the options.\n";
    return 1;
  }
  int status = 1;
  // The commands in the order they were registered, as `commands` holds them.
  const auto chosen = app.get_subcommands().front();
  const auto all = app.get_subcommands([](const CLI::App*) { return true; });
  for (std::size_t i = 0; i < all.size() && i < std::size(commands); ++i)
    if (all[i] == chosen) status = commands[i]();
  // Output that could not be written is a failure.
  std::cout.flush();
  const bool written = std::cout.good() && std::fflush(stdout) == 0;
  if (status == 0 && !written) {
    std::cerr << "ltl2cbf: error: cannot write to standard output\n";
    return 1;
  }
  return status;
}
