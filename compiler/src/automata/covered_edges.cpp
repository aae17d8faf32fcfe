#include "ltl2cbf/automata/covered_edges.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace ltl2cbf::automata {
namespace {

bool accepts_nothing(const GbaEdge& e) { return e.acc.none() && e.partial.empty(); }

/// Whether edge `i` of `edges`, which accepts nothing, is covered by the
/// other edges still kept that have its target, one of them accepting
/// something on its letters (else the edge costs the degeneralization no
/// copy that the others do not, and the check is not worth its time).
bool covered(const std::vector<GbaEdge>& edges, const std::vector<bool>& kept, std::size_t i,
             std::vector<Cube>& cover) {
  const GbaEdge& e = edges[i];
  cover.clear();
  bool accepting = false;
  for (std::size_t j = 0; j < edges.size(); ++j)
    if (j != i && kept[j] && edges[j].target == e.target && edges[j].label.overlaps(e.label)) {
      cover.push_back(edges[j].label);
      accepting = accepting || !accepts_nothing(edges[j]);
    }
  return accepting && implies(e.label, cover);
}

}  // namespace

GeneralizedBuchi without_covered_edges(GeneralizedBuchi gba) {
  if (gba.acceptance_sets == 0) return gba;  // nothing to count
  std::vector<bool> kept;
  std::vector<Cube> cover;
  for (std::vector<GbaEdge>& edges : gba.edges) {
    if (edges.size() < 2 || std::all_of(edges.begin(), edges.end(), accepts_nothing)) continue;
    kept.assign(edges.size(), true);
    bool any = false;
    // One edge at a time, against the edges still kept: each removal keeps
    // the language given the edges that remain.
    for (std::size_t i = 0; i < edges.size(); ++i)
      if (accepts_nothing(edges[i]) && covered(edges, kept, i, cover)) kept[i] = false, any = true;
    if (!any) continue;
    std::size_t n = 0;
    for (std::size_t i = 0; i < edges.size(); ++i)
      if (kept[i]) edges[n++] = std::move(edges[i]);
    edges.resize(n);
  }
  return gba;
}

}  // namespace ltl2cbf::automata
