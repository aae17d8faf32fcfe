#include "ltl2cbf/support/flat_map.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace ltl2cbf {
namespace {

struct IntHash {
  std::size_t operator()(int k) const { return static_cast<std::size_t>(k); }
};

TEST(FlatMap, AgreesWithStdMapThroughGrowth) {
  FlatMap<int, int, IntHash> m;
  std::map<int, int> expected;
  std::mt19937 rng(7);
  EXPECT_EQ(m.find(5), nullptr);  // empty: no slots yet
  for (int i = 0; i < 5000; ++i) {
    const int key = 1 + static_cast<int>(rng() % 3000);  // 0 is the empty key
    const int value = static_cast<int>(rng());
    const int kept = m.insert(key, value);
    const auto [it, added] = expected.emplace(key, value);
    EXPECT_EQ(kept, it->second) << "insert keeps the first value of a key";
    (void)added;
  }
  EXPECT_EQ(m.size(), expected.size());
  for (int key = 1; key <= 3000; ++key) {
    const int* got = m.find(key);
    const auto it = expected.find(key);
    ASSERT_EQ(got != nullptr, it != expected.end()) << key;
    if (got) EXPECT_EQ(*got, it->second);
  }
}

TEST(FlatMap, KeysThatCollideAreKeptApart) {
  struct Constant {
    std::size_t operator()(int) const { return 42; }
  };
  FlatMap<int, int, Constant> m;
  for (int k = 1; k <= 100; ++k) m.insert(k, -k);
  for (int k = 1; k <= 100; ++k) {
    ASSERT_NE(m.find(k), nullptr) << k;
    EXPECT_EQ(*m.find(k), -k);
  }
  EXPECT_EQ(m.find(101), nullptr);
}

}  // namespace
}  // namespace ltl2cbf
