#include "arena/environment/voxel_map.hpp"

#include "arena/core/error.hpp"

namespace arena {

Box3 VoxelMap::occupiedExtent() const {
  if (occupied.empty()) {
    throw InvalidInput("map '" + source + "': no occupied voxel, so it has no extent");
  }
  Index3 lo = occupied.front();
  Index3 hi = occupied.front();
  for (const Index3& v : occupied) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  // Voxel (i, j, k) is the closed cube [i r, (i+1) r] x ..., so the extent ends one voxel past the largest index.
  Box3 extent;
  extent.min = lo.cast<double>() * resolution;
  extent.max = (hi.cast<double>().array() + 1.0) * resolution;
  return extent;
}

}  // namespace arena
