#pragma once
// The oracle's closed set and best-f table: a flat open-addressing hash map from a bin's
// 64-bit key to its entry (linear probing, power-of-two capacity, grown at half full). Its
// lookups are the search's hottest memory accesses; std::unordered_map's nodes cost a cache miss each.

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
    if (2 * (size_ + 1) > keys_.size()) rehash(2 * keys_.size());
    std::size_t i = slot(key);
    if (keys_[i] == kEmpty) {
      keys_[i] = key;
      values_[i] = Value{};
      ++size_;
    }
    return values_[i];
  }

  std::size_t size() const { return size_; }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};  ///< never a key

  static std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ULL;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
  }

  std::size_t slot(std::uint64_t key) const {
    const std::size_t mask = keys_.size() - 1;
    std::size_t i = mix(key) & mask;
    while (keys_[i] != kEmpty && keys_[i] != key) i = (i + 1) & mask;
    return i;
  }

  void rehash(std::size_t capacity) {
    std::size_t c = 16;
    while (c < capacity) c *= 2;
    std::vector<std::uint64_t> keys(c, kEmpty);
    std::vector<Value> values(c);
    keys.swap(keys_);
    values.swap(values_);
    for (std::size_t j = 0; j < keys.size(); ++j)
      if (keys[j] != kEmpty) {
        const std::size_t i = slot(keys[j]);
        keys_[i] = keys[j];
        values_[i] = values[j];
      }
  }

  std::vector<std::uint64_t> keys_;
  std::vector<Value> values_;
  std::size_t size_{0};
};

}  // namespace ramp::planner
