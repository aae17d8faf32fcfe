#include "ltl2cbf/automata/hoa.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "ltl2cbf/automata/translate.hpp"
#include "ltl2cbf/ltl/parse.hpp"
#include "ltl2cbf/ltl/print.hpp"

namespace ltl2cbf::automata {
namespace {

std::string hoa_of(const std::string& text, bool dot = false) {
  ltl::FormulaFactory m;
  SourceBuffer src("t", text);
  Diagnostics d;
  auto p = ltl::parse_formula(m, src, d);
  auto r = translate(m, p.formula, p.ap_names, d);
  std::ostringstream out;
  const PrintOptions options{ltl::to_string(p.formula), true, {}};
  if (dot)
    print_dot(out, *r, options);
  else
    print_hoa(out, *r, options);
  return out.str();
}

TEST(Hoa, GoldenGFa) {
  EXPECT_EQ(hoa_of("GFa"),
            "HOA: v1\n"
            "name: \"GFa\"\n"
            "States: 2\n"
            "Start: 0\n"
            "AP: 1 \"a\"\n"
            "acc-name: Buchi\n"
            "Acceptance: 1 Inf(0)\n"
            "properties: trans-labels explicit-labels state-acc deterministic complete stutter-invariant\n"
            "--BODY--\n"
            "State: 0\n"
            "[!0] 0\n"
            "[0] 1\n"
            "State: 1 {0}\n"
            "[!0] 0\n"
            "[0] 1\n"
            "--END--\n");
}

TEST(Hoa, NamesAreEscapedAndApsKeptAsWritten) {
  const std::string g = hoa_of("\"a b\" U r1.A");
  EXPECT_NE(g.find("AP: 2 \"a b\" \"r1.A\"\n"), std::string::npos);
  EXPECT_NE(g.find("name: \"\\\"a b\\\" U r1.A\"\n"), std::string::npos);
}

TEST(Hoa, QuotedEscapesBackslashAndQuote) { EXPECT_EQ(quoted("a\"b\\c"), "\"a\\\"b\\\\c\""); }

TEST(Hoa, EmptyLanguage) {
  const std::string h = hoa_of("a & !a");
  EXPECT_NE(h.find("States: 1\n"), std::string::npos);
  EXPECT_NE(h.find("--BODY--\nState: 0\n--END--\n"), std::string::npos);
}

TEST(Dot, MarksAcceptingStatesAndTheInitialArrow) {
  const std::string d = hoa_of("GFa", true);
  EXPECT_NE(d.find("digraph"), std::string::npos);
  EXPECT_NE(d.find("I -> 0"), std::string::npos);
  EXPECT_NE(d.find("1 [label=\"1\", peripheries=2]"), std::string::npos);
  EXPECT_NE(d.find("0 -> 1 [label=\"a\"]"), std::string::npos);
}

}  // namespace
}  // namespace ltl2cbf::automata

#include <random>
#include <regex>

#include "random_formula.hpp"

namespace ltl2cbf::automata {
namespace {

// A reader for the HOA subset ltl2cbf prints, written from the format's
// definition (not from our printer): it checks the header a consumer such as
// autfilt needs and rebuilds the automaton from the body, so that the printed
// text can be compared with the automaton it came from on random words.
struct HoaReadResult {
  BuchiAutomaton automaton;
  std::string error;
};

HoaReadResult read_hoa(const std::string& text) {
  HoaReadResult r;
  std::istringstream in(text);
  std::string line;
  std::size_t states = 0, aps = 0;
  bool body = false, acc = false, start = false;
  int current = -1;
  auto fail = [&](std::string why) {
    r.error = std::move(why) + " in: " + line;
    return r;
  };
  if (!std::getline(in, line) || line != "HOA: v1") return fail("missing HOA: v1");
  while (std::getline(in, line)) {
    if (!body) {
      if (line == "--BODY--") {
        if (!acc || !start) return fail("Acceptance or Start missing before --BODY--");
        body = true;
        r.automaton.accepting.assign(states, false);
        r.automaton.edges.assign(states, {});
        continue;
      }
      std::smatch m;
      if (std::regex_match(line, m, std::regex(R"(States: (\d+))")))
        states = std::stoul(m[1]);
      else if (std::regex_match(line, m, std::regex(R"(Start: (\d+))"))) {
        r.automaton.initial = static_cast<std::uint32_t>(std::stoul(m[1]));
        start = true;
      } else if (std::regex_match(line, m, std::regex(R"re(AP: (\d+)((?: "(?:[^"\\]|\\.)*")*))re"))) {
        aps = std::stoul(m[1]);
        const std::string names = m[2];
        std::regex name(R"re("((?:[^"\\]|\\.)*)")re");
        for (auto it = std::sregex_iterator(names.begin(), names.end(), name); it != std::sregex_iterator(); ++it)
          r.automaton.propositions.push_back((*it)[1]);
        if (r.automaton.propositions.size() != aps) return fail("AP count differs from the names given");
      } else if (line == "Acceptance: 1 Inf(0)") {
        acc = true;
      } else if (!std::regex_match(line, std::regex(R"((name|acc-name|properties|tool): .*)"))) {
        return fail("unexpected header line");
      }
      continue;
    }
    std::smatch m;
    if (line == "--END--") return r;
    if (std::regex_match(line, m, std::regex(R"(State: (\d+)( \{0\})?)"))) {
      current = std::stoi(m[1]);
      if (static_cast<std::size_t>(current) >= states) return fail("state out of range");
      r.automaton.accepting[static_cast<std::size_t>(current)] = m[2].matched;
    } else if (std::regex_match(line, m, std::regex(R"(\[([^\]]*)\] (\d+))"))) {
      if (current < 0) return fail("edge before any State:");
      const auto target = static_cast<std::uint32_t>(std::stoul(m[2]));
      if (target >= states) return fail("edge target out of range");
      // label: disjunction of conjunctions of [!]index, or t
      std::string label = m[1];
      std::istringstream disjuncts(std::regex_replace(label, std::regex(" \\| "), "|"));
      for (std::string cube_text; std::getline(disjuncts, cube_text, '|');) {
        Cube cube;
        if (cube_text != "t") {
          std::istringstream lits(cube_text);
          for (std::string lit; std::getline(lits, lit, '&');) {
            const bool neg = !lit.empty() && lit[0] == '!';
            const std::size_t index = std::stoul(neg ? lit.substr(1) : lit);
            if (index >= aps) return fail("proposition index out of range");
            (neg ? cube.neg : cube.pos) |= std::uint64_t{1} << index;
          }
        }
        r.automaton.edges[static_cast<std::size_t>(current)].push_back({target, cube});
      }
    } else {
      return fail("unexpected body line");
    }
  }
  return fail("missing --END--");
}

TEST(Hoa, PrintedAutomataReadBackToTheSameLanguage) {
  std::mt19937_64 rng(2024);
  const auto props = testing::prop_names(3);
  for (int i = 0; i < 500; ++i) {
    ltl::FormulaFactory m;
    const ltl::Formula f = testing::random_formula(m, rng, 1 + static_cast<int>(rng() % 20), 3);
    Diagnostics d;
    auto t = translate(m, f, props, d);
    ASSERT_TRUE(t);
    std::ostringstream out;
    print_hoa(out, *t, {ltl::to_string(f), true, {}});
    const HoaReadResult back = read_hoa(out.str());
    ASSERT_EQ(back.error, "") << out.str();
    EXPECT_EQ(back.automaton.propositions, props);
    EXPECT_EQ(back.automaton.num_states(), t->num_states());
    for (int k = 0; k < 20; ++k) {
      const auto w = testing::random_word(rng, 3);
      ASSERT_EQ(accepts(back.automaton, w), accepts(*t, w)) << out.str();
    }
  }
}

}  // namespace
}  // namespace ltl2cbf::automata
