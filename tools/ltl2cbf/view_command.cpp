// ltl2cbf view: the plan viewer, one self-contained HTML page (view/view.hpp).
#include "commands.hpp"
#include "ltl2cbf/sim/report.hpp"
#include "ltl2cbf/view/view.hpp"

namespace ltl2cbf::cli {
namespace {

struct Options {
  std::string input, run, output;
  driver::CompileOptions compile;
};

}  // namespace

Command add_view(CLI::App& app) {
  auto* cmd = app.add_subcommand("view", "write the plan viewer: one self-contained HTML page (no network)");
  auto o = std::make_shared<Options>();
  cmd->add_option("INPUT", o->input, "a plan file (JSON) or a mission file (.ltl, compiled first)")->required();
  cmd->add_option("--run", o->run, "a run to animate: the CSV of 'ltl2cbf simulate --csv'")->type_name("CSV");
  cmd->add_option("-o,--output", o->output, "the page to write ('-': standard output)")->type_name("FILE")->required();
  add_compile_options(cmd, o->compile);
  return [o]() {
    const driver::Compilation c = driver::open_file(o->input, o->compile);
    if (report(c.diagnostics) || !c.ok()) return 1;
    std::optional<std::vector<run::Sample>> run;
    std::vector<run::Replan> replans;
    std::unique_ptr<SourceBuffer> csv;
    if (!o->run.empty()) {
      Diagnostics d;
      auto text = driver::read_input_file(o->run, d);
      if (!text) return report(d) | 1;
      csv = std::make_unique<SourceBuffer>(o->run, std::move(*text));
      run = sim::read_csv(*c.mission, *csv, d, &replans);
      if (run && !view::check_run(*c.plan, *run, o->run, d)) run.reset();
      if (!run) return report(d) | 1;
    }
    return write_output(o->output, viewer_page(c, *c.mission, run ? &*run : nullptr, &replans)) ? 0 : 1;
  };
}

std::string viewer_page(const driver::Compilation& c, const mission::Mission& m, const std::vector<run::Sample>* run,
                        const std::vector<run::Replan>* replans) {
  view::ViewInput in;
  in.mission = &m;
  in.plan = &*c.plan;
  in.automata = &c.automata;
  in.searches = c.searches.empty() ? nullptr : &c.searches;
  in.run = run;
  in.replans = replans;
  in.source = c.input == driver::Compilation::Input::Mission ? c.source.get() : nullptr;
  return view::viewer_html(in);
}

}  // namespace ltl2cbf::cli
