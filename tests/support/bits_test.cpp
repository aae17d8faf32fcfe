#include "ltl2cbf/support/bits.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace ltl2cbf {
namespace {

Bits of(const std::set<std::size_t>& members) {
  Bits b;
  for (std::size_t i : members) b.set(i);
  return b;
}

TEST(Bits, MembersAcrossWords) {
  Bits b;
  EXPECT_TRUE(b.none());
  EXPECT_EQ(b.lowest(), Bits::npos);
  EXPECT_EQ(b.extent(), 0u);
  for (std::size_t i : {0u, 63u, 64u, 129u, 1000u}) b.set(i);
  EXPECT_EQ(b.count(), 5u);
  EXPECT_EQ(b.members(), (std::vector<std::size_t>{0, 63, 64, 129, 1000}));
  EXPECT_EQ(b.next(1), 63u);
  EXPECT_EQ(b.next(65), 129u);
  EXPECT_EQ(b.next(1001), Bits::npos);
  EXPECT_EQ(b.extent(), 1001u);
  EXPECT_TRUE(b.test(1000) && !b.test(999) && !b.test(5000));
  b.reset(1000);
  b.reset(129);
  EXPECT_EQ(b, of({0, 63, 64}));  // trailing words dropped: equal to a fresh set
  EXPECT_EQ(b.words(), 2u);
  b.reset(64);
  EXPECT_EQ(b, Bits(0x8000000000000001ULL));
  EXPECT_EQ(b.words(), 1u);
}

TEST(Bits, FirstN) {
  for (std::size_t n : {0u, 1u, 63u, 64u, 65u, 128u, 200u}) {
    const Bits b = Bits::first(n);
    EXPECT_EQ(b.count(), n);
    EXPECT_EQ(b.extent(), n);
  }
}

// Set algebra against std::set on random sets with members up to 300.
TEST(Bits, AlgebraMatchesStdSet) {
  std::mt19937_64 rng(7);
  auto random_set = [&] {
    std::set<std::size_t> s;
    const std::size_t range = rng() % 3 == 0 ? 64 : 300;
    for (int k = static_cast<int>(rng() % 12); k-- > 0;) s.insert(rng() % range);
    return s;
  };
  for (int trial = 0; trial < 2000; ++trial) {
    const auto x = random_set(), y = random_set();
    const Bits a = of(x), b = of(y);
    std::set<std::size_t> u = x, i, d, sd;
    u.insert(y.begin(), y.end());
    for (std::size_t v : x) (y.count(v) ? i : d).insert(v);
    for (std::size_t v : u)
      if (x.count(v) != y.count(v)) sd.insert(v);
    EXPECT_EQ(a | b, of(u));
    EXPECT_EQ(a & b, of(i));
    EXPECT_EQ(a - b, of(d));
    EXPECT_EQ(a ^ b, of(sd));
    EXPECT_EQ(a.intersects(b), !i.empty());
    EXPECT_EQ(a.subset_of(b), d.empty());
    EXPECT_EQ(a == b, x == y);
    if (a == b) {
      EXPECT_EQ(a.hash(), b.hash());
    }
    // The order is that of binary numbers: compare from the highest member down.
    std::vector<std::size_t> hx(x.rbegin(), x.rend()), hy(y.rbegin(), y.rend());
    bool expected_less = false;
    for (std::size_t k = 0;; ++k) {
      if (k == hx.size() || k == hy.size()) {
        expected_less = hx.size() < hy.size() && k == hx.size();
        break;
      }
      if (hx[k] != hy[k]) {
        expected_less = hx[k] < hy[k];
        break;
      }
    }
    EXPECT_EQ(a < b, expected_less);
  }
}

TEST(Bits, HexAndKeys) {
  EXPECT_EQ(Bits{}.hex(), "0");
  EXPECT_EQ(Bits(0xabcULL).hex(), "abc");
  EXPECT_EQ(Bits::single(64).hex(), "10000000000000000");
  // Keys of different sets never concatenate to the same words.
  std::vector<std::uint64_t> k1, k2;
  Bits::single(64).append_key(k1);
  Bits(1).append_key(k1);
  Bits(1).append_key(k2);
  Bits::single(64).append_key(k2);
  EXPECT_NE(k1, k2);
}

}  // namespace
}  // namespace ltl2cbf
