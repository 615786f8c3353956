#include "environment/voxel_key_set.hpp"

#include <algorithm>

namespace arena::detail {

void VoxelKeySet::grow() {
  std::vector<std::uint64_t> old(slots_.size() * 2, kEmpty);
  old.swap(slots_);
  size_ = 0;
  for (const std::uint64_t k : old)
    if (k != kEmpty) insertKey(k);
}

std::vector<Index3> VoxelKeySet::sorted() const {
  std::vector<std::uint64_t> keys;
  keys.reserve(size_);
  forEachKey([&](std::uint64_t k) { keys.push_back(k); });
  std::sort(keys.begin(), keys.end());
  std::vector<Index3> out;
  out.reserve(keys.size());
  for (const std::uint64_t k : keys) out.push_back(unpack(k));
  return out;
}

}  // namespace arena::detail
