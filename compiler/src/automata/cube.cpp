#include "ltl2cbf/automata/cube.hpp"

#include <algorithm>

namespace ltl2cbf::automata {

namespace {

// One level of the Shannon expansion over cubes [begin, end) of `given` (the
// caller's DNF) or, when `given` is null, of `pool`. Each level appends its
// cofactors to `pool` and removes them on return, so that one buffer (kept
// per thread) serves every level and every call: a vector per level was the
// translator's largest allocation count.
std::optional<bool> implies_in_pool(const Cube& c, const Cube* given, std::vector<Cube>& pool, std::size_t begin,
                                    std::size_t end, std::uint64_t& work) {
  if (work < end - begin + 1) {
    work = 0;
    return std::nullopt;
  }
  work -= end - begin + 1;
  const std::size_t start = pool.size();
  const auto done = [&](std::optional<bool> answer) {
    pool.resize(start);
    return answer;
  };
  for (std::size_t i = begin; i < end; ++i) {
    const Cube& d = given ? given[i] : pool[i];
    if (!(c & d).satisfiable()) continue;
    if (c.implies(d)) return done(true);
    Cube cofactor{d.pos - c.pos, d.neg - c.neg};  // built before push_back may move pool's cubes
    pool.push_back(std::move(cofactor));
  }
  if (pool.size() == start) return done(false);
  // Split on a proposition that the first remaining cube mentions.
  const std::size_t v = pool[start].variables().lowest();
  const std::size_t stop = pool.size();
  const auto with = implies_in_pool(c & Cube::literal(v, true), nullptr, pool, start, stop, work);
  if (!with || !*with) return done(with);
  return done(implies_in_pool(c & Cube::literal(v, false), nullptr, pool, start, stop, work));
}

}  // namespace

std::optional<bool> implies_within(const Cube& c, std::span<const Cube> dnf, std::uint64_t& work) {
  if (has_table(c) && std::all_of(dnf.begin(), dnf.end(), has_table)) {
    if (work < dnf.size() + 1) {
      work = 0;
      return std::nullopt;
    }
    work -= dnf.size() + 1;
    std::uint64_t covered = 0;
    for (const Cube& d : dnf) covered |= truth_table(d);
    return (truth_table(c) & ~covered) == 0;
  }
  thread_local std::vector<Cube> pool;  // as it was after each call: every level removes what it added
  return implies_in_pool(c, dnf.data(), pool, 0, dnf.size(), work);
}

bool implies(const Cube& c, std::span<const Cube> dnf) {
  std::uint64_t unlimited = ~std::uint64_t{0};
  return *implies_within(c, dnf, unlimited);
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
        const Cube& a = dnf[i];
        const Cube& b = dnf[j];
        if (a.variables() != b.variables()) continue;
        const Bits diff = a.pos ^ b.pos;
        if (diff.count() != 1) continue;
        dnf[i] = Cube{a.pos - diff, a.neg - diff};
        dnf.erase(dnf.begin() + static_cast<std::ptrdiff_t>(j));
        changed = true;
        break;
      }
  }
  return dnf;
}

namespace {

/// The consensus of two cubes that clash in exactly one proposition: both
/// without it, joined (x&v | y&!v implies x&y). Nothing for any other pair.
std::optional<Cube> consensus(const Cube& a, const Cube& b) {
  const Bits clash = (a.pos & b.neg) | (a.neg & b.pos);
  if (clash.count() != 1) return std::nullopt;
  return Cube{(a.pos | b.pos) - clash, (a.neg | b.neg) - clash};
}

/// Adds c to `primes` unless a cube there has its letters; drops the cubes c
/// has the letters of. Whether it was added.
bool absorb(std::vector<Cube>& primes, const Cube& c) {
  for (const Cube& d : primes)
    if (c.implies(d)) return false;
  std::erase_if(primes, [&](const Cube& d) { return d.implies(c); });
  primes.push_back(c);
  return true;
}

}  // namespace

std::optional<std::vector<Cube>> prime_implicants(std::vector<Cube> dnf, std::size_t most) {
  std::vector<Cube> primes;
  for (const Cube& c : dnf) absorb(primes, c);
  // Every pair's consensus, until no new cube: then every prime is there
  // (Quine's theorem), and absorption left only primes.
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t i = 0; i < primes.size() && !grew; ++i)
      for (std::size_t j = i + 1; j < primes.size() && !grew; ++j)
        if (const auto c = consensus(primes[i], primes[j]); c && absorb(primes, *c)) {
          if (primes.size() > most) return std::nullopt;
          grew = true;
        }
  }
  std::sort(primes.begin(), primes.end());
  return primes;
}

std::vector<Cube> subtract(const Cube& c, const std::vector<Cube>& cover) {
  // Over at most six propositions, a cover that misses c or covers it is
  // seen in the truth tables, without splitting.
  if (has_table(c) && std::all_of(cover.begin(), cover.end(), has_table)) {
    std::uint64_t covered = 0;
    for (const Cube& d : cover) covered |= truth_table(d);
    const std::uint64_t mine = truth_table(c);
    if ((mine & covered) == 0) return {c};
    if ((mine & ~covered) == 0) return {};
  }
  std::vector<Cube> pieces{c};
  for (const Cube& d : cover) {
    std::vector<Cube> next;
    for (const Cube& p : pieces) {
      if (!(p & d).satisfiable()) {
        next.push_back(p);
        continue;
      }
      // p minus d: for each literal of d that p lacks, the part of p that
      // agrees with d's earlier literals and falsifies this one.
      Cube prefix = p;
      d.variables().for_each([&](std::size_t i) {
        if (d.pos.test(i) && !p.pos.test(i)) {
          next.push_back(prefix & Cube::literal(i, false));
          prefix.pos.set(i);
        } else if (d.neg.test(i) && !p.neg.test(i)) {
          next.push_back(prefix & Cube::literal(i, true));
          prefix.neg.set(i);
        }
      });
    }
    pieces = std::move(next);
    if (pieces.empty()) break;
  }
  return simplify_dnf(std::move(pieces));
}

namespace {

template <class Lit>
std::string render(std::span<const Cube> dnf, const char* and_sep, const char* or_sep, const char* true_text,
                   const char* false_text, Lit&& literal) {
  if (dnf.empty()) return false_text;
  std::string out;
  for (std::size_t k = 0; k < dnf.size(); ++k) {
    if (k) out += or_sep;
    const Cube& c = dnf[k];
    if (c.is_true()) {
      out += true_text;
      continue;
    }
    bool first = true;
    c.variables().for_each([&](std::size_t i) {
      if (!first) out += and_sep;
      first = false;
      literal(out, i, c.neg.test(i));
    });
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
