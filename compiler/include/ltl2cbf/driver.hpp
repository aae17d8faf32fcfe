// The compiler as a library: one call compiles a mission (from a file or a
// string) or loads a plan file, into one object that owns everything the
// pipeline made — the source, the formula factory, the mission, the formula's
// automaton and the plan — with every problem reported as diagnostics. The
// CLI and the Python module are thin drivers over these functions and the
// emitters; none of them prints, exits or throws.
//
//   .ltl text ─parse/resolve─► Mission ─translate φ, ¬φ─► automata ─build_plan─► Plan (proven)
//   plan.json ─read_plan_json─► Mission + Plan ─translate φ, ¬φ─► check_plan (proven again)
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ltl2cbf/automata/buchi.hpp"
#include "ltl2cbf/automata/translate.hpp"
#include "ltl2cbf/ltl/formula.hpp"
#include "ltl2cbf/mission/mission.hpp"
#include "ltl2cbf/plan/build_plan.hpp"
#include "ltl2cbf/plan/plan.hpp"
#include "ltl2cbf/plan/replan.hpp"
#include "ltl2cbf/resolve/resolve.hpp"
#include "ltl2cbf/support/diagnostic.hpp"
#include "ltl2cbf/support/progress.hpp"

namespace ltl2cbf::driver {

/// Input files larger than this are refused (a mission or plan is kilobytes).
inline constexpr std::size_t kMaxInputBytes = std::size_t{16} << 20;

struct CompileOptions {
  plan::PlanOptions planning;
  /// Plan for the Robotarium: mission::as_robotarium (GRITSbots at 0.033 s).
  bool robotarium = false;
  /// Parameters set from outside the file (resolve/resolve.hpp), e.g. {"dt", "0.033"}.
  mission::ParameterOverrides parameters;
  /// Called between units of work: "translating" per independent part of the
  /// formula, then planning's stages (plan::PlanOptions::progress, which
  /// this one replaces when set).
  Progress progress;
};

/// What one compilation made. Movable, not copyable; diagnostics point into
/// `source`, which it owns.
struct Compilation {
  enum class Input { Mission, PlanFile };
  Input input = Input::Mission;
  std::unique_ptr<SourceBuffer> source;  ///< the text read (mission or plan file); null if unreadable
  std::unique_ptr<ltl::FormulaFactory> factory = std::make_unique<ltl::FormulaFactory>();
  Diagnostics diagnostics;
  std::optional<mission::Mission> mission;
  /// The formula's Büchi automata over mission->propositions (the run-time
  /// monitor's): one, or one per independent part of the formula
  /// (plan/parts.hpp), whose languages intersect to the formula's. Empty when
  /// translation failed.
  std::vector<automata::BuchiAutomaton> automata;
  /// Per automaton, one of its negation (¬φ, or ¬φ_i per part): what a
  /// plan made while the team runs is proved against (plan/replan.hpp).
  std::vector<automata::BuchiAutomaton> negated;
  std::optional<plan::Plan> plan;
  /// Per automaton, the pruned automaton and the lasso's edges: for compiled
  /// missions only (empty for plan files).
  std::vector<plan::PlanSearch> searches;

  /// A proven plan and no error.
  bool ok() const { return plan.has_value() && !diagnostics.has_errors(); }
  std::vector<std::string> proposition_names() const;
};

/// Compiles mission text named `name` (shown in diagnostics; its stem names the mission).
Compilation compile_mission_text(std::string name, std::string text, const CompileOptions& options = {});
/// Reads and compiles a mission file ("-" reads standard input).
Compilation compile_mission_file(const std::string& path, const CompileOptions& options = {});

/// Reads a plan file and proves its plan again against its own formula and
/// geometry: a plan that was edited so that some trace could violate the
/// formula is refused with the reason.
Compilation load_plan_text(std::string name, std::string text);
Compilation load_plan_file(const std::string& path);

/// A mission file or a plan file, told apart by content (JSON: its first
/// non-blank character is '{' or '['; no mission text starts so).
Compilation open_file(const std::string& path, const CompileOptions& options = {});

/// Reads a regular file (or standard input for "-") of at most kMaxInputBytes;
/// reports a missing or unreadable file, a directory, a device or FIFO, and a
/// file too large.
std::optional<std::string> read_input_file(const std::string& path, Diagnostics& diagnostics);

/// A plan from where a run of `compilation` is (plan/replan.hpp): the trace
/// so far, the poses now and what changed; proven against ¬φ from the
/// trace's state. `replanned` is empty when no plan is found, `diagnostics`
/// saying why (located at the mission's formula).
struct Replanning {
  Diagnostics diagnostics;
  std::optional<plan::Replanned> replanned;
};
Replanning replan(const Compilation& compilation, const plan::ReplanRequest& request,
                  const plan::PlanOptions& options = {});
/// replan() as the service hosts take (sim::SimulationOptions::replanner):
/// `why` gets the diagnostics' text. `compilation` outlives it.
plan::Replanner replanner(const Compilation& compilation, const plan::PlanOptions& options = {});

/// One formula translated (ltl2cbf translate).
struct Translation {
  std::unique_ptr<ltl::FormulaFactory> factory = std::make_unique<ltl::FormulaFactory>();
  ltl::Formula formula = nullptr;
  std::vector<std::string> propositions;
  std::optional<automata::BuchiAutomaton> automaton;  ///< empty on error (diagnostics say why)
  double microseconds = 0;                            ///< translation time, parse excluded
};
/// Parses `range` of `source` as a formula and translates it; errors go to
/// `diagnostics`, located in `source`.
Translation translate_formula(const SourceBuffer& source, SourceRange range, Diagnostics& diagnostics,
                              const automata::TranslateOptions& options = {});

}  // namespace ltl2cbf::driver
