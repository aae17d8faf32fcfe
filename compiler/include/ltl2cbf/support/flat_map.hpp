// A hash map in one array (open addressing, linear probing), for the memo
// tables of the formula passes: they insert many small entries and never
// erase, where std::unordered_map allocates a node per entry.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace ltl2cbf {

/// Keys are compared with ==; `Key{}` marks an empty slot and is never a key
/// (a null pointer, a pair of them). No erase; references from find() stay
/// valid until the next insert.
template <class Key, class Value, class Hash>
class FlatMap {
 public:
  /// The value of `key`, or null.
  Value* find(const Key& key) {
    if (slots_.empty()) return nullptr;
    for (std::size_t i = slot_of(key);; i = (i + 1) & mask()) {
      if (slots_[i].first == key) return &slots_[i].second;
      if (slots_[i].first == Key{}) return nullptr;
    }
  }
  /// Adds `key` → `value` unless `key` is present; returns the value kept.
  Value& insert(const Key& key, Value value) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    std::size_t i = slot_of(key);
    while (!(slots_[i].first == Key{}) && !(slots_[i].first == key)) i = (i + 1) & mask();
    if (slots_[i].first == Key{}) {
      slots_[i] = {key, std::move(value)};
      ++size_;
    }
    return slots_[i].second;
  }
  std::size_t size() const { return size_; }

 private:
  std::size_t mask() const { return slots_.size() - 1; }
  std::size_t slot_of(const Key& key) const {
    return static_cast<std::size_t>((static_cast<std::uint64_t>(Hash{}(key)) * 0x9e3779b97f4a7c15ull) >> shift_);
  }
  void grow() {
    std::vector<std::pair<Key, Value>> old = std::move(slots_);
    const std::size_t capacity = old.empty() ? 16 : 2 * old.size();
    slots_.assign(capacity, {});
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
    size_ = 0;
    for (auto& [k, v] : old)
      if (!(k == Key{})) insert(k, std::move(v));
  }
  std::vector<std::pair<Key, Value>> slots_;
  std::size_t size_ = 0;
  int shift_ = 64;
};

}  // namespace ltl2cbf
