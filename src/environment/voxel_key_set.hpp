#pragma once
// A set of voxel indices in [-2^20, 2^20) per axis, packed into 64-bit keys in an open-addressing table (linear
// probing, the table doubled at half load): some 16-32 bytes a voxel, where std::unordered_set takes about 40,
// and no allocation per insertion. Used where millions of voxels are collected (a point cloud's import, the
// zone detector's lookups).

#include <cstdint>
#include <vector>

#include "arena/core/geometry.hpp"

namespace arena::detail {

class VoxelKeySet {
 public:
  static constexpr int kBits = 21;
  static constexpr std::int64_t kBias = std::int64_t{1} << (kBits - 1);  // 2^20
  static constexpr std::uint64_t kMask = (std::uint64_t{1} << kBits) - 1;
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};  // no packed key has all 64 bits set

  static bool inRange(const Index3& v) {
    for (int a = 0; a < 3; ++a)
      if (v[a] < -kBias || v[a] >= kBias) return false;
    return true;
  }
  static std::uint64_t pack(const Index3& v) {
    return static_cast<std::uint64_t>(v.x() + kBias) | (static_cast<std::uint64_t>(v.y() + kBias) << kBits) |
           (static_cast<std::uint64_t>(v.z() + kBias) << (2 * kBits));
  }
  static Index3 unpack(std::uint64_t key) {
    return Index3(static_cast<int>(static_cast<std::int64_t>(key & kMask) - kBias),
                  static_cast<int>(static_cast<std::int64_t>((key >> kBits) & kMask) - kBias),
                  static_cast<int>(static_cast<std::int64_t>((key >> (2 * kBits)) & kMask) - kBias));
  }

  VoxelKeySet() { slots_.assign(1024, kEmpty); }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

  /// Inserts `v` (which must be inRange); true when it was new.
  bool insert(const Index3& v) { return insertKey(pack(v)); }
  bool insertKey(std::uint64_t key) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    std::size_t i = slot(key);
    while (slots_[i] != kEmpty) {
      if (slots_[i] == key) return false;
      i = (i + 1) & (slots_.size() - 1);
    }
    slots_[i] = key;
    ++size_;
    return true;
  }
  bool contains(const Index3& v) const { return inRange(v) && containsKey(pack(v)); }
  bool containsKey(std::uint64_t key) const {
    std::size_t i = slot(key);
    while (slots_[i] != kEmpty) {
      if (slots_[i] == key) return true;
      i = (i + 1) & (slots_.size() - 1);
    }
    return false;
  }

  /// Calls f(key) for every key, in table order (callers sort what must be deterministic).
  template <typename F>
  void forEachKey(F&& f) const {
    for (const std::uint64_t k : slots_)
      if (k != kEmpty) f(k);
  }
  /// The voxels, sorted by packed key (z, then y, then x).
  std::vector<Index3> sorted() const;

 private:
  std::size_t slot(std::uint64_t key) const {
    key ^= key >> 33;  // splitmix64's finaliser
    key *= 0xff51afd7ed558ccdULL;
    key ^= key >> 33;
    key *= 0xc4ceb9fe1a85ec53ULL;
    key ^= key >> 33;
    return static_cast<std::size_t>(key) & (slots_.size() - 1);
  }
  void grow();

  std::vector<std::uint64_t> slots_;
  std::size_t size_ = 0;
};

}  // namespace arena::detail
