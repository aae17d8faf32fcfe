#include "ltl2cbf/driver.hpp"

#include "ltl2cbf/ltl/print.hpp"

#include "ltl2cbf/mission/robotarium.hpp"
#include "ltl2cbf/resolve/uncertainty.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <iterator>

#include "ltl2cbf/automata/translation_cache.hpp"
#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/geometry/realizability.hpp"
#include "ltl2cbf/ltl/parse.hpp"
#include "ltl2cbf/plan/check_plan.hpp"
#include "ltl2cbf/plan/parts.hpp"
#include "ltl2cbf/plan/plan_file.hpp"
#include "ltl2cbf/resolve/resolve.hpp"
#include "ltl2cbf/support/large_stack.hpp"

namespace ltl2cbf::driver {
namespace {

/// φ and ¬φ over the mission's propositions, per independent part of φ
/// (plan/parts.hpp; usually one part, the whole formula). With several parts
/// also the whole formula when it translates within a small budget to at most
/// 64 states (its product automaton can be exponential in the parts, and a
/// lasso search over a large one costs more than lockstep parts gain): into
/// `whole`, else left empty; not tried when `whole` is null. False on error.
bool translate_parts(Compilation& c, std::vector<plan::PartAutomata>& parts, std::optional<plan::PartAutomata>* whole,
                     const Progress& progress) {
  const SourceSite at{c.input == Compilation::Input::Mission ? c.source.get() : nullptr, c.mission->formula_range};
  const auto names = c.proposition_names();
  automata::TranslationCache cache(*c.factory);  // parts of one shape translated once; φ's work reused for ¬φ
  const std::vector<plan::FormulaPart> formula_parts = plan::independent_parts(*c.factory, *c.mission);
  for (const plan::FormulaPart& part : formula_parts) {
    report_progress(progress, "translating", parts.size(), formula_parts.size());
    auto positive = cache.translate(part.formula, names, c.diagnostics, {}, at);
    if (!positive) return false;
    auto negated = cache.translate(c.factory->not_(part.formula), names, c.diagnostics, {}, at);
    if (!negated) return false;
    parts.push_back({std::move(*positive), std::move(*negated)});
  }
  report_progress(progress, "translating", parts.size(), formula_parts.size());
  // The whole formula's automaton is only of use up to kMaxWholeStates; the
  // parts' automata tell when it cannot be that small (a conjunction over
  // disjoint propositions needs a state for each part's progress: G F p_1 &
  // ... & G F p_n has n + 1), and translating it then costs a team's size
  // squared in simplification alone.
  constexpr std::size_t kMaxWholeStates = 64;
  std::size_t least_states = 1;
  for (const plan::PartAutomata& part : parts)
    least_states += std::max<std::size_t>(part.automaton.num_states(), 1) - 1;
  if (whole && parts.size() > 1 && least_states <= kMaxWholeStates) {
    automata::TranslateOptions small;
    small.max_states = 2000;
    small.max_work = 2'000'000;
    Diagnostics ignored;  // too large is expected here: the parts stand in for it
    auto positive = cache.translate(c.mission->formula, names, ignored, small, at);
    auto negated =
        positive ? cache.translate(c.factory->not_(c.mission->formula), names, ignored, small, at) : std::nullopt;
    if (positive && negated && positive->num_states() <= kMaxWholeStates)
      *whole = plan::PartAutomata{std::move(*positive), std::move(*negated)};
  }
  return true;
}

/// The automata the plan was made in (the run-time monitor's), and their negations' (replanning's proofs): the parts',
/// or the whole formula's.
void keep_automata(Compilation& c, std::vector<plan::PartAutomata>& parts, std::optional<plan::PartAutomata>& whole,
                   bool in_parts) {
  if (!in_parts && whole) {
    c.automata.push_back(std::move(whole->automaton));
    c.negated.push_back(std::move(whole->negated));
    return;
  }
  for (auto& part : parts) {
    c.automata.push_back(std::move(part.automaton));
    c.negated.push_back(std::move(part.negated));
  }
}

/// A compilation that stops at reading its input.
Compilation unread(Compilation::Input input, Diagnostics diagnostics) {
  Compilation c;
  c.input = input;
  c.diagnostics = std::move(diagnostics);
  return c;
}

bool is_plan_text(const std::string& text) {
  const auto k = text.find_first_not_of(" \t\r\n");
  return k != std::string::npos && (text[k] == '{' || text[k] == '[');  // JSON; no mission starts so
}

}  // namespace

std::vector<std::string> Compilation::proposition_names() const {
  std::vector<std::string> out;
  if (mission)
    for (const auto& p : mission->propositions) out.push_back(p.name);
  return out;
}

std::optional<std::string> read_input_file(const std::string& path, Diagnostics& d) {
  if (path == "-") {
    std::string text;
    char buf[65536];
    while (std::cin.read(buf, sizeof buf) || std::cin.gcount() > 0) {
      text.append(buf, static_cast<std::size_t>(std::cin.gcount()));
      if (text.size() > kMaxInputBytes) {
        d.error(nullptr, {}, "standard input is larger than " + std::to_string(kMaxInputBytes >> 20) + " MiB");
        return std::nullopt;
      }
    }
    std::cin.clear();
    return text;
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    d.error(nullptr, {}, "cannot read '" + path + "': no such file");
    return std::nullopt;
  }
  if (S_ISDIR(st.st_mode)) {
    d.error(nullptr, {}, "'" + path + "' is a directory, not a file");
    return std::nullopt;
  }
  if (!S_ISREG(st.st_mode)) {
    d.error(nullptr, {}, "'" + path + "' is not a regular file (a device, FIFO or socket)");
    return std::nullopt;
  }
  if (static_cast<std::size_t>(st.st_size) > kMaxInputBytes) {
    d.error(nullptr, {}, "'" + path + "' is larger than " + std::to_string(kMaxInputBytes >> 20) + " MiB");
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    d.error(nullptr, {}, "cannot read '" + path + "': permission denied or unreadable");
    return std::nullopt;
  }
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) {
    d.error(nullptr, {}, "cannot read '" + path + "'");
    return std::nullopt;
  }
  return text;
}

namespace {

Compilation compile_here(std::string name, std::string text, const CompileOptions& options) {
  Compilation c;
  c.input = Compilation::Input::Mission;
  c.source = std::make_unique<SourceBuffer>(std::move(name), std::move(text));
  c.mission = mission::parse_mission(*c.factory, *c.source, c.diagnostics, options.parameters);
  if (!c.mission) return c;
  if (options.robotarium) {
    c.mission = mission::as_robotarium(*c.mission);
    mission::cost_uncertainty(*c.mission);  // (GRITSbots now: their speed and projection)
  }
  std::vector<plan::PartAutomata> parts;
  std::optional<plan::PartAutomata> whole;
  if (!translate_parts(c, parts, &whole, options.progress)) return c;
  plan::PlanOptions planning = options.planning;
  if (options.progress) planning.progress = options.progress;
  auto result =
      plan::build_plan_in_parts(*c.mission, parts, whole ? &*whole : nullptr, *c.source, c.diagnostics, planning);
  keep_automata(c, parts, whole, result && result->in_parts);
  if (!result) return c;
  c.plan = std::move(result->plan);
  c.searches = std::move(result->searches);
  return c;
}

Compilation load_plan_here(std::string name, std::string text);

}  // namespace

// Long inputs run on a stack of known size (support/large_stack.hpp).
Compilation compile_mission_text(std::string name, std::string text, const CompileOptions& options) {
  Compilation c;
  const std::size_t size = text.size();
  run_for_input(size, [&] { c = compile_here(std::move(name), std::move(text), options); });
  return c;
}

Compilation load_plan_text(std::string name, std::string text) {
  Compilation c;
  const std::size_t size = text.size();
  run_for_input(size, [&] { c = load_plan_here(std::move(name), std::move(text)); });
  return c;
}

Compilation compile_mission_file(const std::string& path, const CompileOptions& options) {
  Diagnostics d;
  auto text = read_input_file(path, d);
  if (!text) return unread(Compilation::Input::Mission, std::move(d));
  return compile_mission_text(path, std::move(*text), options);
}

namespace {

Compilation load_plan_here(std::string name, std::string text) {
  Compilation c;
  c.input = Compilation::Input::PlanFile;
  c.source = std::make_unique<SourceBuffer>(std::move(name), std::move(text));
  auto file = plan::read_plan_json(*c.source, *c.factory, c.diagnostics);
  if (!file) return c;
  c.mission = std::move(file->mission);
  std::vector<plan::PartAutomata> parts;
  if (!translate_parts(c, parts, nullptr, {})) return c;
  // The plan check of the compiler, applied to what was read: a plan file is
  // untrusted input that is about to drive robots.
  geometry::Realizability realizability(*c.mission);
  plan::Letter start;
  const std::vector<double> x0 = barrier::start_state(*c.mission);
  for (std::uint32_t i = 0; i < c.mission->propositions.size(); ++i)
    (barrier::proposition_holds(*c.mission, i, x0) ? start.pos : start.neg).push_back(i);
  if (!(start == file->plan.initial_letter)) {
    c.diagnostics.file_error(c.source.get(),
                             "the plan's initial letter is not what holds at the agents' start positions");
    return c;
  }
  bool proven = true;
  for (const auto& part : parts) proven = proven && plan::check_plan_part(file->plan, part.negated, realizability);
  if (!proven) {
    c.diagnostics.file_error(c.source.get(), "the plan does not prove its formula: some trace it allows violates '" +
                                                 c.mission->formula_text +
                                                 "' (was it edited?); compile the mission again");
    return c;
  }
  if (!plan::check_derived_fields(*c.source, *c.mission, file->plan, c.diagnostics)) return c;
  c.plan = std::move(file->plan);
  std::optional<plan::PartAutomata> none;
  keep_automata(c, parts, none, true);  // the parts prove what the whole formula would
  return c;
}

}  // namespace

Compilation load_plan_file(const std::string& path) {
  Diagnostics d;
  auto text = read_input_file(path, d);
  if (!text) return unread(Compilation::Input::PlanFile, std::move(d));
  return load_plan_text(path, std::move(*text));
}

Compilation open_file(const std::string& path, const CompileOptions& options) {
  Diagnostics d;
  auto text = read_input_file(path, d);
  if (!text) return unread(Compilation::Input::Mission, std::move(d));
  if (is_plan_text(*text)) return load_plan_text(path, std::move(*text));
  return compile_mission_text(path, std::move(*text), options);
}

namespace {

void translate_here(Translation& t, const SourceBuffer& source, SourceRange range, Diagnostics& diagnostics,
                    const automata::TranslateOptions& options) {
  const ltl::ParsedFormula parsed = ltl::parse_formula(*t.factory, source, range, diagnostics);
  if (!parsed) return;
  t.formula = parsed.formula;
  t.propositions = parsed.ap_names;
  const auto start = std::chrono::steady_clock::now();
  t.automaton = automata::translate(*t.factory, t.formula, t.propositions, diagnostics, options, {&source, range});
  t.microseconds = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Translation translate_formula(const SourceBuffer& source, SourceRange range, Diagnostics& diagnostics,
                              const automata::TranslateOptions& options) {
  Translation t;
  run_for_input(range.end > range.begin ? range.end - range.begin : 0,
                [&] { translate_here(t, source, range, diagnostics, options); });
  return t;
}

namespace {

/// After a failed replan: the formula's top-level conjuncts that cannot be
/// met from here on their own, each planned alone (at most 64 are tried).
std::vector<ltl::Formula> unmet_conjuncts(const Compilation& c, const plan::ReplanRequest& request,
                                          const plan::PlanOptions& options) {
  const ltl::Formula f = c.mission->formula;
  std::vector<ltl::Formula> conjuncts;
  if (f->op() == ltl::Op::And)
    conjuncts.assign(f->children().begin(), f->children().end());
  else
    conjuncts.push_back(f);
  std::vector<ltl::Formula> unmet;
  if (conjuncts.size() < 2 || conjuncts.size() > 64) return unmet;
  const auto names = c.proposition_names();
  automata::TranslationCache cache(*c.factory);
  for (ltl::Formula conjunct : conjuncts) {
    Diagnostics quiet;
    auto positive = cache.translate(conjunct, names, quiet);
    auto negated = positive ? cache.translate(c.factory->not_(conjunct), names, quiet) : std::nullopt;
    if (!positive || !negated) continue;
    const std::vector<plan::PartAutomata> alone{{std::move(*positive), std::move(*negated)}};
    if (!plan::replan(*c.mission, alone, request, *c.source, quiet, options)) unmet.push_back(conjunct);
  }
  return unmet;
}

/// Why an unmet conjunct cannot be met: the lost agents its propositions
/// name ("needs r2, which is lost since 41.2 s"), else the blocked regions
/// they name, else the changes in general.
std::string why_unmet(const mission::Mission& m, const ltl::Formula& conjunct, const plan::WorldChanges& changes) {
  std::string lost, blocked;
  for (const ltl::Formula& ap : ltl::atomic_propositions(conjunct)) {
    const auto p = std::find_if(m.propositions.begin(), m.propositions.end(),
                                [&](const mission::Proposition& q) { return q.name == ap->name(); });
    if (p == m.propositions.end() || !p->is_region()) continue;
    const auto agent = static_cast<std::size_t>(p->agent), region = static_cast<std::size_t>(p->region);
    const auto k = std::find(changes.lost.begin(), changes.lost.end(), agent) - changes.lost.begin();
    const std::string who = m.agents[agent].name + ", which is lost" + plan::lost_since_text(changes, k);
    if (static_cast<std::size_t>(k) < changes.lost.size() && lost.find(who) == std::string::npos)
      lost += (lost.empty() ? "" : "; and ") + who;
    const std::string where = m.regions[region].name + ", which is blocked";
    if (std::find(changes.blocked.begin(), changes.blocked.end(), region) != changes.blocked.end() &&
        blocked.find(where) == std::string::npos)
      blocked += (blocked.empty() ? "" : "; and ") + where;
  }
  if (!lost.empty()) return "needs " + lost;
  if (!blocked.empty()) return "needs " + blocked;
  return "cannot be met from here under the changes in force";
}

}  // namespace

Replanning replan(const Compilation& c, const plan::ReplanRequest& request, const plan::PlanOptions& options) {
  Replanning out;
  if (!c.ok() || c.automata.size() != c.negated.size()) {
    out.diagnostics.error(c.source.get(), {}, "nothing to replan: the mission has no proven plan");
    return out;
  }
  std::vector<plan::PartAutomata> parts;
  for (std::size_t k = 0; k < c.automata.size(); ++k) parts.push_back({c.automata[k], c.negated[k]});
  out.replanned = plan::replan(*c.mission, parts, request, *c.source, out.diagnostics, options);
  if (!out.replanned)
    for (const ltl::Formula& conjunct : unmet_conjuncts(c, request, options))
      out.diagnostics.note(c.source.get(), c.mission->formula_range,
                           "'" + ltl::to_string(conjunct) + "' " + why_unmet(*c.mission, conjunct, request.changes));
  return out;
}

plan::Replanner replanner(const Compilation& c, const plan::PlanOptions& options) {
  return [&c, options](const plan::ReplanRequest& request, std::string& why) -> std::optional<plan::Replanned> {
    Replanning r = replan(c, request, options);
    if (!r.replanned) why = format_diagnostics(r.diagnostics);
    return std::move(r.replanned);
  };
}

}  // namespace ltl2cbf::driver
