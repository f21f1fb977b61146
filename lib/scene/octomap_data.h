// The occupied voxels of an octomap_msgs/Octomap message's data, read by the octomap library.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace pgb {

/// One occupied leaf of the tree: its centre (the map's frame) and edge (m).
struct OccupiedVoxel {
  Vec3 centre = Vec3::Zero();
  double size = 0.0;
};

/// What readOctomapData() refuses.
struct InvalidOctomap : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// At most this many occupied leaves are read from one map.
inline constexpr std::size_t kMaxOctomapVoxels = 1u << 22;

/// The occupied leaves of `data`, an octree in octomap's binary stream form (`binary` true:
/// OcTree::writeBinaryData, 2 bits a child) or its full form (`binary` false:
/// AbstractOcTree::writeData of the tree type `id`, which must be "OcTree"), at `resolution`
/// (m, > 0). Throws InvalidOctomap for data that ends early or nests below the tree's depth,
/// bytes left over, a
/// resolution that is not positive and finite, another tree type, or more than
/// kMaxOctomapVoxels occupied leaves.
std::vector<OccupiedVoxel> readOctomapData(const std::vector<std::uint8_t>& data, bool binary,
                                           const std::string& id, double resolution);

}  // namespace pgb
