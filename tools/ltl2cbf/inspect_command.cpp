// ltl2cbf inspect: a readable summary of a plan file, after checking it.
#include <sstream>

#include "commands.hpp"
#include "ltl2cbf/emit/plan_summary.hpp"

namespace ltl2cbf::cli {

Command add_inspect(CLI::App& app) {
  auto* cmd = app.add_subcommand("inspect", "summarize a plan (JSON)");
  auto path = std::make_shared<std::string>();
  cmd->add_option("PLAN", *path, "the plan file ('-' reads stdin)")->required();
  return [path]() {
    const driver::Compilation c = driver::load_plan_file(*path);
    if (report(c.diagnostics) || !c.ok()) return 1;
    std::ostringstream out;
    emit::write_plan_summary(out, *c.mission, *c.plan);
    return write_output("-", out.str()) ? 0 : 1;
  };
}

}  // namespace ltl2cbf::cli
