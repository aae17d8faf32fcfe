#include "ltl2cbf/sim/events.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "ltl2cbf/resolve/resolve.hpp"

namespace ltl2cbf::sim {

namespace {

struct Word {
  std::string text;
  SourceRange range;
};

/// The words of the line [begin, end) up to a `#`.
std::vector<Word> words_of(const std::string& text, std::size_t begin, std::size_t end) {
  std::vector<Word> out;
  std::size_t i = begin;
  while (i < end && text[i] != '#') {
    if (text[i] == ' ' || text[i] == '\t' || text[i] == '\r') {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < end && text[i] != ' ' && text[i] != '\t' && text[i] != '\r' && text[i] != '#') ++i;
    out.push_back({text.substr(start, i - start), {start, i}});
  }
  return out;
}

template <class T>
std::optional<std::size_t> index_named(const std::vector<T>& items, const std::string& name) {
  for (std::size_t k = 0; k < items.size(); ++k)
    if (items[k].name == name) return k;
  return std::nullopt;
}

template <class T>
std::string names_of(const std::vector<T>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i.name;
  return out.empty() ? "none" : out;
}

/// `TIME obstacle NAME SHAPE CLAUSES`: the region after the event word,
/// resolved as the mission file's regions are (errors located in `src`).
std::optional<WorldEvent> obstacle_line(const SourceBuffer& src, const std::vector<Word>& w, const mission::Mission& m,
                                        Diagnostics& d) {
  // The line as a region statement at its own offsets: `obstacle` becomes
  // `region  ` (as long), the rest of the text blank.
  std::string statement(src.text().size(), ' ');
  const std::size_t from = w[1].range.begin, to = w.back().range.end;
  statement.replace(from, to - from, src.text().substr(from, to - from));
  statement.replace(from, 8, "region  ");
  for (std::size_t i = 0; i < statement.size(); ++i)
    if (src.text()[i] == '\n') statement[i] = '\n';  // (lines and columns as in the file)
  auto region = mission::resolve_region(m, src, statement, {w[2].range.begin, to}, d);
  if (!region) return std::nullopt;
  region->range = {};  // (not in the mission's text)
  WorldEvent e;
  e.kind = WorldEvent::Kind::Obstacle;
  e.obstacle = std::move(*region);
  e.text = src.text().substr(w[0].range.begin, w.back().range.end - w[0].range.begin);
  return e;
}

/// One line's event, or nothing with the problem reported. `obstacles`: the
/// names of obstacles reported on earlier lines (which `open` may name).
std::optional<WorldEvent> parse_line(const SourceBuffer& src, const std::vector<Word>& w, const mission::Mission& m,
                                     const std::vector<std::string>& obstacles, Diagnostics& d) {
  char* end = nullptr;
  const double t = std::strtod(w[0].text.c_str(), &end);
  if (*end || !std::isfinite(t) || t < 0) {
    d.error(&src, w[0].range, "expected a time in seconds (a number ≥ 0), not '" + w[0].text + "'");
    return std::nullopt;
  }
  if (w.size() < 3) {
    d.error(&src, {w.back().range.end, w.back().range.end},
            w.size() == 1 ? "expected an event after the time: block, open, lose or obstacle"
                          : "expected a name after '" + w[1].text + "'");
    return std::nullopt;
  }
  if (w[1].text == "obstacle") {
    auto e = obstacle_line(src, w, m, d);
    if (e) e->t = t;
    return e;
  }
  if (w.size() > 3) {
    d.error(&src, w[3].range, "unexpected '" + w[3].text + "': a line is TIME EVENT NAME");
    return std::nullopt;
  }
  WorldEvent e;
  e.t = t;
  e.text = w[0].text + " " + w[1].text + " " + w[2].text;
  if (w[1].text == "block" || w[1].text == "open") {
    e.kind = w[1].text == "block" ? WorldEvent::Kind::Block : WorldEvent::Kind::Open;
    const auto r = index_named(m.regions, w[2].text);
    const bool obstacle = std::find(obstacles.begin(), obstacles.end(), w[2].text) != obstacles.end();
    if (!r && !(obstacle && e.kind == WorldEvent::Kind::Open)) {
      std::string known = "regions: " + names_of(m.regions);
      if (!obstacles.empty()) known += "; obstacles reported above, which open may name:";
      for (std::size_t k = 0; k < obstacles.size(); ++k) known += (k ? ", " : " ") + obstacles[k];
      d.error(&src, w[2].range, "no region named '" + w[2].text + "' (" + known + ")");
      return std::nullopt;
    }
    e.index = r ? *r : WorldEvent::kObstacle;
    if (!r) e.obstacle.name = w[2].text;
  } else if (w[1].text == "lose") {
    e.kind = WorldEvent::Kind::Lose;
    const auto a = index_named(m.agents, w[2].text);
    if (!a) {
      d.error(&src, w[2].range, "no agent named '" + w[2].text + "' (agents: " + names_of(m.agents) + ")");
      return std::nullopt;
    }
    e.index = *a;
  } else {
    d.error(&src, w[1].range, "unknown event '" + w[1].text + "': expected block, open, lose or obstacle");
    return std::nullopt;
  }
  return e;
}

}  // namespace

std::optional<std::vector<WorldEvent>> parse_events(const SourceBuffer& source, const mission::Mission& mission,
                                                    Diagnostics& diagnostics) {
  std::vector<WorldEvent> events;
  std::vector<std::string> obstacles;
  bool ok = true;
  const std::string& text = source.text();
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const auto w = words_of(text, begin, end);
    if (!w.empty()) {
      auto e = parse_line(source, w, mission, obstacles, diagnostics);
      ok = ok && e.has_value();
      if (e && e->kind == WorldEvent::Kind::Obstacle) obstacles.push_back(e->obstacle.name);
      if (e) events.push_back(std::move(*e));
    }
    begin = end + 1;
  }
  if (!ok) return std::nullopt;
  std::stable_sort(events.begin(), events.end(), [](const WorldEvent& a, const WorldEvent& b) { return a.t < b.t; });
  return events;
}

void apply_event(const WorldEvent& e, plan::WorldChanges& c) {
  // An obstacle is in force from its report until it is opened; reported
  // again, its new shape replaces the old.
  const std::string& name = e.obstacle.name;
  auto& obstacles = c.obstacles;
  if (e.kind == WorldEvent::Kind::Obstacle || (e.kind == WorldEvent::Kind::Open && e.index == WorldEvent::kObstacle)) {
    obstacles.erase(
        std::remove_if(obstacles.begin(), obstacles.end(), [&](const mission::Region& r) { return r.name == name; }),
        obstacles.end());
    if (e.kind == WorldEvent::Kind::Obstacle) obstacles.push_back(e.obstacle);
    return;
  }
  auto& list = e.kind == WorldEvent::Kind::Lose ? c.lost : c.blocked;
  const auto at = std::find(list.begin(), list.end(), e.index);
  if (e.kind == WorldEvent::Kind::Open) {
    if (at != list.end()) list.erase(at);
  } else if (at == list.end()) {
    list.push_back(e.index);
    if (e.kind == WorldEvent::Kind::Lose && c.lost_since.size() + 1 == c.lost.size()) c.lost_since.push_back(e.t);
  }
}

}  // namespace ltl2cbf::sim
