#include "ltl2cbf/view/view.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/sim/events.hpp"
#include "ltl2cbf/sim/report.hpp"

namespace ltl2cbf::view {
namespace {

driver::Compilation compiled(const std::string& spec) {
  driver::Compilation c = driver::compile_mission_file(std::string(LTL2CBF_SPECS) + "/" + spec);
  EXPECT_TRUE(c.ok()) << format_diagnostics(c.diagnostics);
  return c;
}

nlohmann::json data_of(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"data\">";
  const auto a = page.find(open), b = page.find("</script>", a);
  EXPECT_NE(a, std::string::npos);
  return nlohmann::json::parse(page.substr(a + open.size(), b - a - open.size()));
}

// The page carries the plan as the viewer draws it: regions by role, the
// mission line of each literal, the automaton laid out with its lasso.
TEST(Viewer, PaperPageHasRolesLinesAndTheAutomaton) {
  const auto c = compiled("paper.ltl");
  ViewInput in;
  in.mission = &*c.mission;
  in.plan = &*c.plan;
  in.automata = &c.automata;
  in.searches = &c.searches;
  in.source = c.source.get();
  const std::string page = viewer_html(in);
  EXPECT_EQ(page.find("http://"), page.find("http://www.w3.org"));  // only namespaces, nothing fetched
  EXPECT_EQ(page.find("https://"), std::string::npos);
  const auto d = data_of(page);
  std::map<std::string, std::string> role;
  for (const auto& r : d["regions"]) role[r["name"]] = r["role"];
  EXPECT_EQ(role["A"], "goal");
  EXPECT_EQ(role["C"], "goal");
  EXPECT_EQ(role["O"], "avoid");
  ASSERT_EQ(d["problems"].size(), 3u);
  // Γ_1 = r1.A, r2.B: regions A and B are declared on lines 16 and 17 of the spec.
  EXPECT_EQ(d["problems"][0]["goal"][0]["literal"], "r1.A");
  EXPECT_EQ(d["problems"][0]["goal"][0]["line"], 16);
  EXPECT_EQ(d["problems"][0]["safe"][0]["literal"], "link");
  EXPECT_EQ(d["problems"][0]["safe"][0]["line"], 21);
  ASSERT_EQ(d["automata"].size(), 1u);
  EXPECT_EQ(d["automata"][0]["states"], 3);
  EXPECT_NE(d["automata"][0]["svg"].get<std::string>().find("<svg"), std::string::npos);
  EXPECT_FALSE(d["automata"][0]["lasso"].empty());
  EXPECT_TRUE(d["run"].is_null());
}

// A run read back from simulate's CSV is the run simulated (to the CSV's
// digits), and the page gets frames, switches and status events.
TEST(Viewer, RunFromTheCsvRoundTrips) {
  const auto c = compiled("paper_unicycles.ltl");
  sim::SimulationOptions options;
  options.cycles = 1;
  const auto r = sim::simulate(*c.mission, *c.plan, c.automata, options);
  const SourceBuffer csv("run.csv", sim::csv_text(*c.mission, r));
  Diagnostics d;
  const auto run = sim::read_csv(*c.mission, csv, d);
  ASSERT_TRUE(run) << format_diagnostics(d);
  ASSERT_EQ(run->size(), r.samples.size());
  for (std::size_t i = 0; i < run->size(); i += 97) {
    EXPECT_NEAR((*run)[i].t, r.samples[i].t, 1e-4);
    EXPECT_EQ((*run)[i].problem, r.samples[i].problem);
    EXPECT_EQ((*run)[i].status, r.samples[i].status);
    ASSERT_EQ((*run)[i].pose.size(), r.samples[i].pose.size());
    for (std::size_t k = 0; k < (*run)[i].pose.size(); ++k)
      EXPECT_NEAR((*run)[i].pose[k], r.samples[i].pose[k], 1e-5 * (1 + std::abs(r.samples[i].pose[k])));
  }
  EXPECT_TRUE(check_run(*c.plan, *run, "run.csv", d));
  ViewInput in;
  in.mission = &*c.mission;
  in.plan = &*c.plan;
  in.automata = &c.automata;
  in.run = &*run;
  const auto data = data_of(viewer_html(in));
  EXPECT_LE(data["run"]["t"].size(), kMaxFrames);
  EXPECT_EQ(data["run"]["steps"], run->size());
  EXPECT_GE(data["run"]["switches"].size(), 3u);  // the prefix and a cycle's two problems
  // Without the planner's lasso (a plan file), the edges the plan's letters take are marked.
  EXPECT_FALSE(data["automata"][0]["lasso"].empty());
}

// A run with replans: the CSV carries each (the old and the new lasso) and
// which plan each step ran, and the page marks them on its timeline.
TEST(Viewer, ReplansRoundTripThroughTheCsvOntoTheTimeline) {
  const auto c = compiled("mutual_exclusion.ltl");
  const SourceBuffer text("pad.events", "5 block Pad\n25 open Pad\n");
  Diagnostics d;
  sim::SimulationOptions options;
  options.cycles = 2;
  options.events = sim::parse_events(text, *c.mission, d).value_or(std::vector<sim::WorldEvent>{});
  options.replanner = driver::replanner(c);
  const auto r = sim::simulate(*c.mission, *c.plan, c.automata, options);
  ASSERT_EQ(r.replans.size(), 2u);
  ASSERT_FALSE(r.replans[0].ok);
  ASSERT_TRUE(r.replans[1].ok);
  EXPECT_NE(r.replans[1].lasso.find("cycle: "), std::string::npos) << r.replans[1].lasso;
  const SourceBuffer csv("run.csv", sim::csv_text(*c.mission, r));
  std::vector<run::Replan> replans;
  const auto run = sim::read_csv(*c.mission, csv, d, &replans);
  ASSERT_TRUE(run) << format_diagnostics(d);
  ASSERT_EQ(replans.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_NEAR(replans[k].t, r.replans[k].t, 1e-3);
    EXPECT_NEAR(replans[k].milliseconds, r.replans[k].milliseconds, 0.06);
    EXPECT_EQ(replans[k].event, r.replans[k].event);
    EXPECT_EQ(replans[k].ok, r.replans[k].ok);
    EXPECT_EQ(replans[k].from_lasso, r.replans[k].from_lasso);
    EXPECT_EQ(replans[k].lasso, r.replans[k].lasso);
  }
  EXPECT_EQ(run->front().plan, 0u);
  EXPECT_EQ(run->back().plan, 1u);
  ViewInput in;
  in.mission = &*c.mission;
  in.plan = &*c.plan;
  in.automata = &c.automata;
  in.run = &*run;
  in.replans = &replans;
  const auto data = data_of(viewer_html(in));
  ASSERT_EQ(data["run"]["replans"].size(), 2u);
  EXPECT_EQ(data["run"]["replans"][1]["event"], "25 open Pad");
  EXPECT_EQ(data["run"]["replans"][1]["to"], r.replans[1].lasso);
  bool switched_to_new_plan = false;
  for (const auto& s : data["run"]["switches"]) switched_to_new_plan = switched_to_new_plan || s["plan"] == 1;
  EXPECT_TRUE(switched_to_new_plan);
}

TEST(Viewer, BadRunsAreRefusedWithTheirPlace) {
  const auto c = compiled("paper.ltl");
  auto refused = [&](const std::string& text) {
    const SourceBuffer csv("run.csv", text);
    Diagnostics d;
    EXPECT_FALSE(sim::read_csv(*c.mission, csv, d)) << text;
    return format_diagnostics(d);
  };
  const std::string header =
      "t,r1.x,r1.y,r2.x,r2.y,problem,plan,h_r1.A,h_r2.B,h_r1.C,h_r2.C,h_link,h_r1.O,h_r2.O,status,replan\n";
  EXPECT_NE(refused("t,a.x,a.y,problem,status\n0,0,0,1,tracking\n")
                .find("run.csv:1:1: error: this is not a run of mission 'paper'"),
            std::string::npos);
  EXPECT_NE(refused(header + "0.01,1,2,3,4,1,0,0,0,0,0,0,0,x,tracking,\n")
                .find("run.csv:2:30: error: expected a number, found 'x'"),
            std::string::npos);
  EXPECT_NE(refused(header + "0.01,1,2,3,4,1,0,0,0,0,0,0,0,0,dancing,\n").find("expected an executor status"),
            std::string::npos);
  EXPECT_NE(refused(header + "0.01,1,2,3,4,0,0,0,0,0,0,0,0,0,tracking,\n").find("expected a problem number"),
            std::string::npos);
  EXPECT_NE(refused(header + "0.01,1,2,3,4,1,-1,0,0,0,0,0,0,0,tracking,\n").find("expected a plan number"),
            std::string::npos);
  EXPECT_NE(refused(header + "0.01,1,2,3,4,1,0,0,0,0,0,0,0,0,tracking,\"3 s: half\n").find("quotes are not closed"),
            std::string::npos);
  EXPECT_NE(refused(header + "0.01,1,2,3,4,1,0,0,0,0,0,0,0,0,tracking,soon\n")
                .find("run.csv:2:41: error: expected a replan (TIME s (MS ms): EVENT | LASSO => LASSO), found 'soon'"),
            std::string::npos);
  EXPECT_NE(refused(header + "0.01,1,2\n").find("expected 16 fields, found 3"), std::string::npos);
  EXPECT_NE(refused(header).find("the run has no steps"), std::string::npos);
  // A problem the plan does not have.
  const SourceBuffer csv("run.csv", header + "0.01,1,2,3,4,9,0,0,0,0,0,0,0,0,tracking,\n");
  Diagnostics d;
  const auto run = sim::read_csv(*c.mission, csv, d);
  ASSERT_TRUE(run);
  EXPECT_FALSE(check_run(*c.plan, *run, "run.csv", d));
  EXPECT_NE(format_diagnostics(d).find("the run names problem 9, but the plan has 3"), std::string::npos);
  // The same problem of a plan made while running is not the compiled plan's.
  const SourceBuffer later("run.csv", header + "0.01,1,2,3,4,9,1,0,0,0,0,0,0,0,tracking,\n");
  const auto replanned = sim::read_csv(*c.mission, later, d);
  ASSERT_TRUE(replanned);
  EXPECT_TRUE(check_run(*c.plan, *replanned, "run.csv", d));
}

}  // namespace
}  // namespace ltl2cbf::view
