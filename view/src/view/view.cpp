// The viewer page: the plan, its automata and a run as JSON inside the page,
// drawn by the page's own script (view/viewer_page.cpp). The only Graphviz
// translation unit.
#include "ltl2cbf/view/view.hpp"

#include "ltl2cbf_rt/host/to_string.hpp"

#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "ltl2cbf/automata/hoa.hpp"
#include "ltl2cbf/barrier/region_barrier.hpp"
#include "ltl2cbf/plan/time_bounds.hpp"
#include "viewer_page.hpp"

namespace ltl2cbf::view {
namespace {

using nlohmann::json;

/// Graphviz's SVG of a DOT text (layout "dot"), without the XML prolog; empty
/// when Graphviz fails. Graphviz reports through its own error channel,
/// which is silenced: a failed layout shows as "not drawn".
std::string graphviz_svg(const std::string& dot) {
  agseterr(AGMAX);
  GVC_t* gvc = gvContext();
  if (!gvc) return {};
  std::string svg;
  if (Agraph_t* g = agmemread(dot.c_str())) {
    if (gvLayout(gvc, g, "dot") == 0) {
      char* data = nullptr;
      unsigned int length = 0;
      if (gvRenderData(gvc, g, "svg", &data, &length) == 0 && data) {
        svg.assign(data, length);
        gvFreeRenderData(data);
      }
      gvFreeLayout(gvc, g);
    }
    agclose(g);
  }
  gvFreeContext(gvc);
  const auto start = svg.find("<svg");
  return start == std::string::npos ? std::string() : svg.substr(start);
}

/// Edges some run of the plan's letters can take (prefix, then the cycle
/// twice): for plans read from files, which do not record their lasso.
std::vector<std::pair<std::uint32_t, std::uint32_t>> edges_of_word(const automata::BuchiAutomaton& a,
                                                                   const plan::Plan& plan) {
  auto cube = [](const plan::Letter& l) {
    automata::Cube c;
    for (std::uint32_t i : l.pos) c.pos.set(i);
    for (std::uint32_t i : l.neg) c.neg.set(i);
    return c;
  };
  std::vector<automata::Cube> word;
  for (std::size_t k = 1; k < plan.prefix.size(); ++k) word.push_back(cube(plan.prefix[k]));
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& l : plan.cycle) word.push_back(cube(l));
  std::set<std::pair<std::uint32_t, std::uint32_t>> used;
  std::set<std::uint32_t> at{a.initial};
  const automata::Cube first = cube(plan.initial_letter);
  bool initial = true;
  for (std::size_t k = 0; k <= word.size(); ++k) {
    const automata::Cube& letter = initial ? first : word[k - 1];
    std::set<std::uint32_t> next;
    for (std::uint32_t q : at)
      for (const auto& e : a.edges[q])
        if ((e.label & letter).satisfiable()) {
          used.insert({q, e.target});
          next.insert(e.target);
        }
    if (next.empty()) break;
    at = std::move(next);
    initial = false;
  }
  return {used.begin(), used.end()};
}

std::string literal_name(const mission::Mission& m, const plan::Literal& l) {
  return (l.positive ? "" : "!") + m.propositions[l.proposition].name;
}

/// The mission line that declares what proposition i is about (its region or constraint), or 0.
std::size_t line_of(const ViewInput& in, std::uint32_t i) {
  if (!in.source) return 0;
  const auto& p = in.mission->propositions[i];
  const SourceRange r = p.is_region() ? in.mission->regions[static_cast<std::size_t>(p.region)].range
                                      : in.mission->constraints[static_cast<std::size_t>(p.constraint)].range;
  return r.end > r.begin ? in.source->position(r.begin).line : 0;
}

json literals(const ViewInput& in, const plan::Letter& letter) {
  json out = json::array();
  for (const auto& l : letter.literals())
    out.push_back({{"literal", literal_name(*in.mission, l)}, {"line", line_of(in, l.proposition)}});
  return out;
}

/// Drawing precision: 0.1 mm and 1e-4 in h are below a pixel (the page would
/// otherwise carry 17 digits per number).
double rounded(double v) { return std::isfinite(v) ? std::round(v * 1e4) / 1e4 : v; }  // non-finite: null

json rounded(const std::vector<double>& v) {
  json out = json::array();
  for (double x : v) out.push_back(rounded(x));
  return out;
}

json points(const std::vector<mission::Vec2>& pts) {
  json out = json::array();
  for (const auto& p : pts) out.push_back({rounded(p.x), rounded(p.y)});
  return out;
}

/// The mission's regions with their roles and source lines.
json regions_json(const ViewInput& in) {
  const mission::Mission& m = *in.mission;
  const plan::Plan& plan = *in.plan;
  const auto roles = plan::region_roles(m, plan);
  std::vector<std::string> role;
  for (auto r : roles)
    role.push_back(r == plan::RegionRole::Goal ? "goal" : r == plan::RegionRole::Avoid ? "avoid" : "free");
  json regions = json::array();
  for (std::size_t r = 0; r < m.regions.size(); ++r)
    regions.push_back({{"name", m.regions[r].name},
                       {"role", role[r]},
                       {"outline", points(barrier::outline(m.regions[r], m.workspace))},
                       {"line", in.source && m.regions[r].range.end > m.regions[r].range.begin
                                    ? in.source->position(m.regions[r].range.begin).line
                                    : 0}});
  return regions;
}

json agents_json(const mission::Mission& m) {
  json agents = json::array();
  for (const auto& a : m.agents)
    agents.push_back({{"name", a.name},
                      {"unicycle", a.dynamics == mission::Dynamics::Unicycle},
                      {"start", {a.start.x, a.start.y}},
                      {"heading", a.heading},
                      {"radius", a.radius},
                      {"body_offset", a.body_offset},
                      {"projection", a.dynamics == mission::Dynamics::Unicycle ? a.projection_distance : 0.0}});
  return agents;
}

/// The plan's problems with their literals, bounds and routes.
json problems_json(const ViewInput& in) {
  const mission::Mission& m = *in.mission;
  const plan::Plan& plan = *in.plan;
  json problems = json::array();
  for (std::size_t j = 0; j < plan.num_problems(); ++j) {
    const auto& p = plan.problem(j);
    json routes = json::array();
    for (const auto& r : p.routes) {
      std::vector<mission::Vec2> path{r.start};
      path.insert(path.end(), r.waypoints.begin(), r.waypoints.end());
      routes.push_back({{"agent", r.agent}, {"required", r.required}, {"points", points(path)}});
    }
    const double bound = plan::worst_case_bounds(m, p).composite;
    problems.push_back({{"phase", j < plan.prefix_problems.size() ? "prefix" : "cycle"},
                        {"goal", literals(in, p.goal)},
                        {"safe", literals(in, p.safe)},
                        {"bound", std::isfinite(bound) ? json(bound) : json(nullptr)},
                        {"shortest", p.shortest_time},
                        {"routes", routes}});
  }
  return problems;
}

/// Automaton k: its drawing (when small enough), the lasso, and per problem
/// the lasso's edges that hovering the problem lights up.
json automaton_json(const ViewInput& in, std::size_t k) {
  const mission::Mission& m = *in.mission;
  const plan::Plan& plan = *in.plan;
  const auto& a = (*in.automata)[k];
  automata::PrintOptions options;
  options.name = in.automata->size() == 1
                     ? m.formula_text
                     : "part " + std::to_string(k + 1) + " of " + std::to_string(in.automata->size());
  const bool planned = in.searches && k < in.searches->size();
  options.highlight = planned ? (*in.searches)[k].lasso_edges : edges_of_word(a, plan);
  const auto& drawn = planned ? (*in.searches)[k].automaton : a;
  std::string svg;
  if (drawn.num_edges() <= kMaxDrawnEdges) {
    std::ostringstream dot;
    automata::print_dot(dot, drawn, options);
    svg = graphviz_svg(dot.str());
  }
  json lasso = json::array();
  for (const auto& [s, t] : options.highlight) lasso.push_back({s, t});
  // Per problem, the lasso's edges labelled with its target letter (the
  // lasso search's letters are edge labels), else those the letter implies:
  // what hovering a problem lights up in the drawing.
  json per_problem = json::array();
  for (std::size_t j = 0; j < plan.num_problems(); ++j) {
    automata::Cube to;
    for (std::uint32_t i : plan.problem(j).to.pos) to.pos.set(i);
    for (std::uint32_t i : plan.problem(j).to.neg) to.neg.set(i);
    json exact = json::array(), implied = json::array();
    const std::set<std::pair<std::uint32_t, std::uint32_t>> distinct(options.highlight.begin(),
                                                                     options.highlight.end());
    for (const auto& [s, t] : distinct) {
      if (s >= drawn.num_states()) continue;
      bool same = false, reads = false;
      for (const auto& e : drawn.edges[s])
        if (e.target == t) {
          same = same || e.label == to;
          reads = reads || to.implies(e.label);
        }
      if (same)
        exact.push_back({s, t});
      else if (reads)
        implied.push_back({s, t});
    }
    per_problem.push_back(exact.empty() ? implied : exact);
  }
  return json({{"states", drawn.num_states()},
               {"edges", drawn.num_edges()},
               {"svg", svg.empty() ? json(nullptr) : json(svg)},
               {"lasso", lasso},
               {"problem_edges", per_problem}});
}

/// The run's frames, its events, its problem switches (a new plan's first
/// problem among them) and its replans.
json run_json(const std::vector<run::Sample>& run, const std::vector<run::Replan>* replans) {
  const auto moved_on = [&](std::size_t i) {
    return i == 0 || run[i].problem != run[i - 1].problem || run[i].plan != run[i - 1].plan;
  };
  // Frames evenly spaced in steps, plus every step whose status matters.
  std::vector<std::size_t> keep;
  const std::size_t stride = (run.size() + kMaxFrames - 1) / kMaxFrames;
  for (std::size_t i = 0; i < run.size(); ++i)
    if (i % stride == 0 || i + 1 == run.size() || moved_on(i)) keep.push_back(i);
  json t = json::array(), poses = json::array(), problem = json::array(), plan = json::array(), h = json::array(),
       status = json::array();
  for (std::size_t i : keep) {
    t.push_back(run[i].t);
    poses.push_back(rounded(run[i].pose));
    problem.push_back(run[i].problem);
    plan.push_back(run[i].plan);
    h.push_back(rounded(run[i].h));
    status.push_back(rt::to_string(run[i].status));
  }
  json events = json::array();
  for (std::size_t i = 0; i < run.size(); ++i) {
    const auto s = run[i].status;
    if (s == rt::StepStatus::kTracking || s == rt::StepStatus::kSwitched) continue;
    if (i > 0 && run[i - 1].status == s) continue;  // the first step of each episode
    events.push_back(
        {{"t", run[i].t}, {"status", rt::to_string(s)}, {"problem", run[i].problem}, {"plan", run[i].plan}});
  }
  json switches = json::array();
  for (std::size_t i = 0; i < run.size(); ++i)
    if (moved_on(i)) switches.push_back({{"t", run[i].t}, {"problem", run[i].problem}, {"plan", run[i].plan}});
  json made = json::array();
  if (replans)
    for (const auto& rp : *replans)
      made.push_back({{"t", rp.t},
                      {"event", rp.event},
                      {"ok", rp.ok},
                      {"from", rp.from_lasso},
                      {"to", rp.lasso},
                      {"milliseconds", rp.milliseconds}});
  return {{"t", t},          {"poses", poses},      {"problem", problem}, {"plan", plan},
          {"h", h},          {"status", status},    {"events", events},   {"switches", switches},
          {"replans", made}, {"steps", run.size()}, {"end", run.back().t}};
}

json page_data(const ViewInput& in) {
  const mission::Mission& m = *in.mission;
  json d;
  d["mission"] = {
      {"name", m.name},
      {"formula", m.formula_text},
      {"formula_line",
       in.source && m.formula_range.end > m.formula_range.begin ? in.source->position(m.formula_range.begin).line : 0},
      {"workspace", {m.workspace.xmin, m.workspace.xmax, m.workspace.ymin, m.workspace.ymax}}};
  d["regions"] = regions_json(in);
  d["agents"] = agents_json(m);
  json props = json::array();
  for (const auto& p : m.propositions) props.push_back({{"name", p.name}, {"region", p.is_region()}});
  d["propositions"] = props;
  d["problems"] = problems_json(in);
  json automata = json::array();
  for (std::size_t k = 0; k < in.automata->size(); ++k) automata.push_back(automaton_json(in, k));
  d["automata"] = automata;
  d["run"] = in.run && !in.run->empty() ? run_json(*in.run, in.replans) : json(nullptr);
  return d;
}

}  // namespace

bool check_run(const plan::Plan& plan, const std::vector<run::Sample>& run, const std::string& run_name,
               Diagnostics& diagnostics) {
  for (const auto& s : run)
    if (s.plan == 0 && s.problem >= plan.num_problems()) {
      diagnostics.error(nullptr, {},
                        run_name + ": the run names problem " + std::to_string(s.problem + 1) + ", but the plan has " +
                            std::to_string(plan.num_problems()));
      return false;
    }
  return true;
}

std::string viewer_html(const ViewInput& in) {
  std::string data = page_data(in).dump();
  // Inside <script>: no "</" may end it early.
  std::string safe;
  safe.reserve(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (data[i] == '<' && i + 1 < data.size() && data[i + 1] == '/') {
      safe += "<\\/";
      ++i;
    } else {
      safe += data[i];
    }
  }
  std::string title = in.mission->name;
  std::string escaped;
  for (char ch : title)
    escaped += ch == '<' ? std::string("&lt;") : ch == '&' ? std::string("&amp;") : std::string(1, ch);
  std::string page = kViewerPage;
  auto put = [&](const std::string& key, const std::string& value) {
    const auto at = page.find(key);
    if (at != std::string::npos) page.replace(at, key.size(), value);
  };
  put("@DATA@", safe);  // first: the title's placeholder comes earlier in the page
  put("@TITLE@", escaped);
  return page;
}

}  // namespace ltl2cbf::view
