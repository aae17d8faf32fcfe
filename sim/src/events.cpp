#include "ltl2cbf/sim/events.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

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

/// One line's event, or nothing with the problem reported.
std::optional<WorldEvent> parse_line(const SourceBuffer& src, const std::vector<Word>& w, const mission::Mission& m,
                                     Diagnostics& d) {
  char* end = nullptr;
  const double t = std::strtod(w[0].text.c_str(), &end);
  if (*end || !std::isfinite(t) || t < 0) {
    d.error(&src, w[0].range, "expected a time in seconds (a number ≥ 0), not '" + w[0].text + "'");
    return std::nullopt;
  }
  if (w.size() < 3) {
    d.error(&src, {w.back().range.end, w.back().range.end},
            w.size() == 1 ? "expected an event after the time: block, open or lose"
                          : "expected a name after '" + w[1].text + "'");
    return std::nullopt;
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
    if (!r) {
      d.error(&src, w[2].range, "no region named '" + w[2].text + "' (regions: " + names_of(m.regions) + ")");
      return std::nullopt;
    }
    e.index = *r;
  } else if (w[1].text == "lose") {
    e.kind = WorldEvent::Kind::Lose;
    const auto a = index_named(m.agents, w[2].text);
    if (!a) {
      d.error(&src, w[2].range, "no agent named '" + w[2].text + "' (agents: " + names_of(m.agents) + ")");
      return std::nullopt;
    }
    e.index = *a;
  } else {
    d.error(&src, w[1].range, "unknown event '" + w[1].text + "': expected block, open or lose");
    return std::nullopt;
  }
  return e;
}

}  // namespace

std::optional<std::vector<WorldEvent>> parse_events(const SourceBuffer& source, const mission::Mission& mission,
                                                    Diagnostics& diagnostics) {
  std::vector<WorldEvent> events;
  bool ok = true;
  const std::string& text = source.text();
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const auto w = words_of(text, begin, end);
    if (!w.empty()) {
      auto e = parse_line(source, w, mission, diagnostics);
      ok = ok && e.has_value();
      if (e) events.push_back(std::move(*e));
    }
    begin = end + 1;
  }
  if (!ok) return std::nullopt;
  std::stable_sort(events.begin(), events.end(), [](const WorldEvent& a, const WorldEvent& b) { return a.t < b.t; });
  return events;
}

void apply_event(const WorldEvent& e, plan::WorldChanges& c) {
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
