#include "ltl2cbf/automata/cube.hpp"

#include <algorithm>
#include <bit>

namespace ltl2cbf::automata {

bool implies(Cube c, std::span<const Cube> dnf) {
  std::vector<Cube> rest;
  rest.reserve(dnf.size());
  for (Cube d : dnf) {
    if (!(c & d).satisfiable()) continue;
    if (c.implies(d)) return true;
    rest.push_back({d.pos & ~c.pos, d.neg & ~c.neg});
  }
  if (rest.empty()) return false;
  // Split on a proposition that the first remaining cube mentions.
  const std::uint64_t vars = rest[0].pos | rest[0].neg;
  const std::uint64_t v = vars & (~vars + 1);
  return implies(Cube{c.pos | v, c.neg}, rest) && implies(Cube{c.pos, c.neg | v}, rest);
}

bool pairwise_disjoint(std::span<const Cube> cubes) {
  for (std::size_t i = 0; i < cubes.size(); ++i)
    for (std::size_t j = i + 1; j < cubes.size(); ++j)
      if ((cubes[i] & cubes[j]).satisfiable()) return false;
  return true;
}

std::vector<Cube> simplify_dnf(std::vector<Cube> dnf) {
  bool changed = true;
  while (changed) {
    changed = false;
    std::sort(dnf.begin(), dnf.end());
    dnf.erase(std::unique(dnf.begin(), dnf.end()), dnf.end());
    // Subsumption: drop c when c ⇒ d for another d.
    for (std::size_t i = 0; i < dnf.size() && !changed; ++i)
      for (std::size_t j = 0; j < dnf.size(); ++j)
        if (i != j && dnf[i].implies(dnf[j])) {
          dnf.erase(dnf.begin() + static_cast<std::ptrdiff_t>(i));
          changed = true;
          break;
        }
    if (changed) continue;
    // Resolution on one literal: x&v | x&!v = x.
    for (std::size_t i = 0; i < dnf.size() && !changed; ++i)
      for (std::size_t j = i + 1; j < dnf.size(); ++j) {
        const Cube a = dnf[i], b = dnf[j];
        if ((a.pos | a.neg) != (b.pos | b.neg)) continue;
        const std::uint64_t diff = a.pos ^ b.pos;
        if (std::popcount(diff) != 1) continue;
        dnf[i] = Cube{a.pos & ~diff, a.neg & ~diff};
        dnf.erase(dnf.begin() + static_cast<std::ptrdiff_t>(j));
        changed = true;
        break;
      }
  }
  return dnf;
}

std::vector<Cube> subtract(Cube c, const std::vector<Cube>& cover) {
  std::vector<Cube> pieces{c};
  for (Cube d : cover) {
    std::vector<Cube> next;
    for (Cube p : pieces) {
      if (!(p & d).satisfiable()) {
        next.push_back(p);
        continue;
      }
      // p minus d: for each literal of d that p lacks, the part of p that
      // agrees with d's earlier literals and falsifies this one.
      Cube prefix = p;
      for (std::size_t i = 0; i < kMaxPropositions; ++i) {
        const std::uint64_t bit = std::uint64_t{1} << i;
        if ((d.pos & bit) && !(p.pos & bit)) {
          next.push_back(Cube{prefix.pos, prefix.neg | bit});
          prefix.pos |= bit;
        } else if ((d.neg & bit) && !(p.neg & bit)) {
          next.push_back(Cube{prefix.pos | bit, prefix.neg});
          prefix.neg |= bit;
        }
      }
    }
    pieces = std::move(next);
    if (pieces.empty()) break;
  }
  return simplify_dnf(std::move(pieces));
}


namespace {

template <class Lit>
std::string render(std::span<const Cube> dnf, const char* and_sep, const char* or_sep,
                   const char* true_text, const char* false_text, Lit&& literal) {
  if (dnf.empty()) return false_text;
  std::string out;
  for (std::size_t k = 0; k < dnf.size(); ++k) {
    if (k) out += or_sep;
    const Cube c = dnf[k];
    if (c.is_true()) {
      out += true_text;
      continue;
    }
    bool first = true;
    for (std::size_t i = 0; i < kMaxPropositions; ++i) {
      const std::uint64_t bit = std::uint64_t{1} << i;
      if (!((c.pos | c.neg) & bit)) continue;
      if (!first) out += and_sep;
      first = false;
      literal(out, i, (c.neg & bit) != 0);
    }
  }
  return out;
}

}  // namespace

std::string hoa_label(std::span<const Cube> dnf) {
  return render(dnf, "&", " | ", "t", "f", [](std::string& out, std::size_t i, bool negated) {
    if (negated) out += '!';
    out += std::to_string(i);
  });
}

std::string named_label(std::span<const Cube> dnf, std::span<const std::string> names) {
  return render(dnf, " & ", " | ", "1", "0", [&](std::string& out, std::size_t i, bool negated) {
    if (negated) out += '!';
    out += i < names.size() ? names[i] : "p" + std::to_string(i);
  });
}

}  // namespace ltl2cbf::automata
