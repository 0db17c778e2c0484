#pragma once
// The oracle's closed set and best-f table: a flat open-addressing hash map from a bin's
// 64-bit key to its entry (linear probing, power-of-two capacity, grown at half full, key and
// entry side by side). Its lookups are the search's hottest memory accesses: one cache line
// each, where std::unordered_map's nodes cost a miss for the bucket and another for the node.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ramp::planner {

template <class Value>
class BinTable {
 public:
  explicit BinTable(std::size_t capacity = 1 << 16) { rehash(capacity); }

  /// The entry of `key`, value-initialised on first use. The reference lives until the next call.
  Value& operator[](std::uint64_t key) {
    if (2 * (size_ + 1) > slots_.size()) rehash(2 * slots_.size());
    Slot& s = slots_[find(key)];
    if (s.key == kEmpty) {
      s.key = key;
      s.value = Value{};
      ++size_;
    }
    return s.value;
  }

  std::size_t size() const { return size_; }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};  ///< never a key

  struct Slot {
    std::uint64_t key{kEmpty};
    Value value{};
  };

  static std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ULL;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
  }

  std::size_t find(std::uint64_t key) const {
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = mix(key) & mask;
    while (slots_[i].key != kEmpty && slots_[i].key != key) i = (i + 1) & mask;
    return i;
  }

  void rehash(std::size_t capacity) {
    std::size_t c = 16;
    while (c < capacity) c *= 2;
    std::vector<Slot> old(c);
    old.swap(slots_);
    for (const Slot& s : old)
      if (s.key != kEmpty) slots_[find(s.key)] = s;
  }

  std::vector<Slot> slots_;
  std::size_t size_{0};
};

}  // namespace ramp::planner
