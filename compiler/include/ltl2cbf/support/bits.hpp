// Sets of small indices (propositions, automaton states, acceptance sets,
// region slots) without an upper bound. The first 64 indices live in one
// inline word, so sets over small missions never allocate; larger indices
// spill into an array of words. boost::dynamic_bitset always allocates and requires
// operands of one size, which costs the translator its speed on the common
// case of a few propositions.
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ltl2cbf {

/// Column i of a 64-row truth table over six variables: bit v is set when
/// bit i of v is (row v is the valuation whose variable i is bit i of v).
inline constexpr std::uint64_t kTruthTableColumns[6] = {0xAAAAAAAAAAAAAAAAull, 0xCCCCCCCCCCCCCCCCull,
                                                        0xF0F0F0F0F0F0F0F0ull, 0xFF00FF00FF00FF00ull,
                                                        0xFFFF0000FFFF0000ull, 0xFFFFFFFF00000000ull};

/// A finite set of non-negative integers. Value semantics; equality, order
/// and hash depend only on the members (the spilled words never end in a zero
/// word).
class Bits {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  Bits() = default;
  // Nearly every set fits in w0_: copies, moves and destruction test for
  // spilled words inline and leave the rest out of line.
  Bits(const Bits& o) : w0_(o.w0_) {
    if (o.rest_ != nullptr) [[unlikely]]
      assign_rest(o);
  }
  Bits(Bits&& o) noexcept : w0_(o.w0_), rest_(o.rest_) { o.rest_ = nullptr; }
  Bits& operator=(const Bits& o) {
    w0_ = o.w0_;
    if ((o.rest_ != nullptr) | (rest_ != nullptr)) [[unlikely]]
      assign_rest(o);
    return *this;
  }
  Bits& operator=(Bits&& o) noexcept {
    if (this != &o) {
      release();
      w0_ = o.w0_, rest_ = o.rest_;
      o.rest_ = nullptr;
    }
    return *this;
  }
  ~Bits() {
    if (rest_ != nullptr) [[unlikely]]
      release();
  }
  /// The set whose members are the set bits of `word` (indices 0–63);
  /// implicit, as std::bitset's constructor from an integer.
  Bits(std::uint64_t word) : w0_(word) {}  // NOLINT(google-explicit-constructor)
  /// {i}.
  static Bits single(std::size_t i) {
    Bits b;
    b.set(i);
    return b;
  }
  /// {0, …, n−1}.
  static Bits first(std::size_t n) {
    Bits b;
    if (n == 0) return b;
    const std::size_t words = (n + 63) / 64;
    b.w0_ = ~std::uint64_t{0};
    if (words > 1) {
      b.grow(words - 1);
      std::fill(b.rest_, b.rest_ + b.spilled(), ~std::uint64_t{0});
    }
    std::uint64_t& last = words > 1 ? b.rest_[b.spilled() - 1] : b.w0_;
    if (n % 64) last = (std::uint64_t{1} << (n % 64)) - 1;
    return b;
  }

  bool test(std::size_t i) const { return (word(i / 64) >> (i % 64)) & 1U; }
  void set(std::size_t i) {
    if (i < 64) {
      w0_ |= std::uint64_t{1} << i;
      return;
    }
    const std::size_t k = i / 64 - 1;
    if (spilled() <= k) grow(k + 1);
    rest_[k] |= std::uint64_t{1} << (i % 64);
  }
  void reset(std::size_t i) {
    if (i < 64) {
      w0_ &= ~(std::uint64_t{1} << i);
      return;
    }
    const std::size_t k = i / 64 - 1;
    if (k >= spilled()) return;
    rest_[k] &= ~(std::uint64_t{1} << (i % 64));
    trim();
  }

  bool none() const { return w0_ == 0 && spilled() == 0; }
  bool any() const { return !none(); }
  std::size_t count() const {
    std::size_t n = static_cast<std::size_t>(std::popcount(w0_));
    for (std::size_t k = 0; k < spilled(); ++k) n += static_cast<std::size_t>(std::popcount(rest_[k]));
    return n;
  }
  /// The smallest member, or npos for the empty set.
  std::size_t lowest() const { return next(0); }
  /// The smallest member ≥ i, or npos.
  std::size_t next(std::size_t i) const {
    for (std::size_t k = i / 64; k < words(); ++k) {
      std::uint64_t w = word(k);
      if (k == i / 64) w &= ~std::uint64_t{0} << (i % 64);
      if (w) return k * 64 + static_cast<std::size_t>(std::countr_zero(w));
    }
    return npos;
  }
  /// The largest member + 1 (0 for the empty set).
  std::size_t extent() const {
    if (none()) return 0;
    const std::uint64_t top = spilled() == 0 ? w0_ : rest_[spilled() - 1];
    return (words() - 1) * 64 + 64 - static_cast<std::size_t>(std::countl_zero(top));
  }
  /// Calls f(i) for every member i, in increasing order.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t k = 0; k < words(); ++k)
      for (std::uint64_t w = word(k); w; w &= w - 1) f(k * 64 + static_cast<std::size_t>(std::countr_zero(w)));
  }
  /// The members in increasing order.
  std::vector<std::size_t> members() const {
    std::vector<std::size_t> out;
    for_each([&](std::size_t i) { out.push_back(i); });
    return out;
  }

  bool subset_of(const Bits& o) const {
    if ((w0_ & ~o.w0_) != 0 || spilled() > o.spilled()) return false;
    for (std::size_t k = 0; k < spilled(); ++k)
      if (rest_[k] & ~o.rest_[k]) return false;
    return true;
  }
  bool intersects(const Bits& o) const {
    if (w0_ & o.w0_) return true;
    const std::size_t n = std::min(spilled(), o.spilled());
    for (std::size_t k = 0; k < n; ++k)
      if (rest_[k] & o.rest_[k]) return true;
    return false;
  }

  Bits& operator|=(const Bits& o) {
    w0_ |= o.w0_;
    if (o.spilled() != 0) [[unlikely]] {
      if (spilled() < o.spilled()) grow(o.spilled());
      for (std::size_t k = 0; k < o.spilled(); ++k) rest_[k] |= o.rest_[k];
    }
    return *this;
  }
  Bits& operator&=(const Bits& o) {
    w0_ &= o.w0_;
    if (spilled() != 0) [[unlikely]] {
      if (spilled() > o.spilled()) set_spilled(o.spilled());
      for (std::size_t k = 0; k < spilled(); ++k) rest_[k] &= o.rest_[k];
      trim();
    }
    return *this;
  }
  /// Set difference: removes o's members.
  Bits& operator-=(const Bits& o) {
    w0_ &= ~o.w0_;
    if (spilled() != 0 && o.spilled() != 0) [[unlikely]] {
      const std::size_t n = std::min(spilled(), o.spilled());
      for (std::size_t k = 0; k < n; ++k) rest_[k] &= ~o.rest_[k];
      trim();
    }
    return *this;
  }
  Bits& operator^=(const Bits& o) {
    w0_ ^= o.w0_;
    if (o.spilled() != 0) [[unlikely]] {
      if (spilled() < o.spilled()) grow(o.spilled());
      for (std::size_t k = 0; k < o.spilled(); ++k) rest_[k] ^= o.rest_[k];
      trim();
    }
    return *this;
  }
  friend Bits operator|(Bits a, const Bits& b) { return a |= b; }
  friend Bits operator&(Bits a, const Bits& b) { return a &= b; }
  friend Bits operator-(Bits a, const Bits& b) { return a -= b; }
  friend Bits operator^(Bits a, const Bits& b) { return a ^= b; }

  friend bool operator==(const Bits& a, const Bits& b) {
    return a.w0_ == b.w0_ && a.spilled() == b.spilled() && std::equal(a.rest_, a.rest_ + a.spilled(), b.rest_);
  }
  /// The order of the sets read as binary integers (bit i = member i).
  friend bool operator<(const Bits& a, const Bits& b) {
    if (a.spilled() != b.spilled()) return a.spilled() < b.spilled();
    for (std::size_t k = a.spilled(); k-- > 0;)
      if (a.rest_[k] != b.rest_[k]) return a.rest_[k] < b.rest_[k];
    return a.w0_ < b.w0_;
  }

  std::size_t hash() const {
    std::uint64_t h = w0_ * 0x9E3779B97F4A7C15ULL;
    for (std::size_t k = 0; k < spilled(); ++k) h = (h ^ rest_[k]) * 0x9E3779B97F4A7C15ULL + (h >> 29);
    return static_cast<std::size_t>(h ^ (h >> 32));
  }

  /// Number of 64-bit words that hold members (at least 1).
  std::size_t words() const { return 1 + spilled(); }
  /// Word k (members 64k … 64k+63); 0 beyond the stored words.
  std::uint64_t word(std::size_t k) const { return k == 0 ? w0_ : k - 1 < spilled() ? rest_[k - 1] : 0; }
  /// Appends the length and the words, so that concatenated keys stay unambiguous.
  void append_key(std::vector<std::uint64_t>& key) const {
    key.push_back(spilled());
    key.push_back(w0_);
    key.insert(key.end(), rest_, rest_ + spilled());
  }
  /// Lower-case hexadecimal, most significant first, no leading zeros ("0" when empty).
  std::string hex() const {
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string out;
    for (std::size_t k = words(); k-- > 0;)
      for (int s = 60; s >= 0; s -= 4) {
        const auto d = (word(k) >> s) & 0xF;
        if (out.empty() && d == 0) continue;
        out += kDigits[d];
      }
    return out.empty() ? "0" : out;
  }

 private:
  // Spilled words live in one block: its first word holds the count in use
  // (low half) and the capacity (high half), the words follow; rest_ points
  // at the words, so that a set that never spills is two words.
  std::size_t spilled() const { return rest_ == nullptr ? 0 : static_cast<std::uint32_t>(rest_[-1]); }
  std::size_t capacity() const { return rest_ == nullptr ? 0 : static_cast<std::size_t>(rest_[-1] >> 32); }
  void set_spilled(std::size_t n) {
    if (rest_ != nullptr) rest_[-1] = (rest_[-1] & ~std::uint64_t{0xFFFFFFFF}) | n;
  }
  void release() {
    if (rest_ != nullptr) delete[](rest_ - 1);
    rest_ = nullptr;
  }
  void trim() {
    std::size_t n = spilled();
    while (n != 0 && rest_[n - 1] == 0) --n;
    set_spilled(n);
  }
  /// Room for at least `n` words, the first `keep` of them kept.
  void reserve(std::size_t n, std::size_t keep) {
    if (n <= capacity()) return;
    auto* block = new std::uint64_t[n + 1];
    block[0] = (static_cast<std::uint64_t>(n) << 32) | keep;
    std::copy(rest_, rest_ + keep, block + 1);
    release();
    rest_ = block + 1;
  }
  /// At least `n` spilled words, the new ones 0.
  void grow(std::size_t n) {
    const std::size_t old = spilled();
    reserve(n, old);
    std::fill(rest_ + old, rest_ + n, std::uint64_t{0});
    set_spilled(n);
  }
  void assign_rest(const Bits& o) {
    const std::size_t n = o.spilled();
    if (n == 0) {
      set_spilled(0);
      return;
    }
    reserve(n, 0);
    std::copy(o.rest_, o.rest_ + n, rest_);
    set_spilled(n);
  }

  std::uint64_t w0_ = 0;
  std::uint64_t* rest_ = nullptr;  ///< words 1 … spilled(), in a block (see above); never ends in 0
};

struct BitsHash {
  std::size_t operator()(const Bits& b) const { return b.hash(); }
};

}  // namespace ltl2cbf
