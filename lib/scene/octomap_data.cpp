#include "scene/octomap_data.h"

#include <octomap/OcTree.h>

#include <cmath>
#include <memory>
#include <sstream>

namespace pgb {

namespace {

// octomap's readers recurse once per inner node with no bound on the depth and read on past
// the end of the stream, so the data's structure is walked here first (the recursion bounded
// by the tree's depth): it must hold exactly one tree, no node below the deepest level having
// children. The walks follow OccupancyOcTreeBase::readBinaryNode (two bytes a node, two bits a
// child: 11 for a child with children) and OcTreeBaseImpl::readNodesRecurs (a float, then a
// byte with one bit a child).
constexpr int kTreeDepth = 16;

bool walkBinary(const std::vector<std::uint8_t>& d, std::size_t& pos, int depth) {
  if (d.size() - pos < 2) return false;
  const std::uint8_t bits[2] = {d[pos], d[pos + 1]};
  pos += 2;
  for (int i = 0; i < 8; ++i) {
    const int b = bits[i / 4] >> (2 * (i % 4));
    if ((b & 3) != 3) continue;  // no child, a free or an occupied leaf
    if (depth + 1 >= kTreeDepth || !walkBinary(d, pos, depth + 1)) return false;
  }
  return true;
}

bool walkFull(const std::vector<std::uint8_t>& d, std::size_t& pos, int depth) {
  if (d.size() - pos < 5) return false;
  const std::uint8_t children = d[pos + 4];
  pos += 5;
  if (children != 0 && depth >= kTreeDepth) return false;
  for (int i = 0; i < 8; ++i) {
    if (((children >> i) & 1) != 0 && !walkFull(d, pos, depth + 1)) return false;
  }
  return true;
}

}  // namespace

std::vector<OccupiedVoxel> readOctomapData(const std::vector<std::uint8_t>& data, bool binary,
                                           const std::string& id, double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw InvalidOctomap("the resolution must be a positive number of metres");
  }
  if (id != "OcTree") {
    throw InvalidOctomap("the tree type (id) must be OcTree, got \"" + id + "\"");
  }
  if (data.empty()) throw InvalidOctomap("the data is empty");
  std::size_t end = 0;
  if (!(binary ? walkBinary(data, end, 0) : walkFull(data, end, 0))) {
    throw InvalidOctomap("the data ends before the tree does, or a node below depth " +
                         std::to_string(kTreeDepth) + " has children");
  }
  if (end != data.size()) {
    throw InvalidOctomap("bytes are left after the tree (" + std::to_string(data.size() - end) +
                         " of " + std::to_string(data.size()) + ")");
  }
  std::istringstream in(std::string(data.begin(), data.end()), std::ios::binary);
  octomap::OcTree tree(resolution);
  if (binary) {
    tree.readBinaryData(in);
  } else {
    tree.readData(in);
  }
  if (!in) throw InvalidOctomap("octomap could not read the tree");
  std::vector<OccupiedVoxel> out;
  for (auto it = tree.begin_leafs(), last = tree.end_leafs(); it != last; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    if (out.size() == kMaxOctomapVoxels) {
      throw InvalidOctomap("more than " + std::to_string(kMaxOctomapVoxels) + " occupied leaves");
    }
    const octomap::point3d c = it.getCoordinate();
    out.push_back({Vec3(c.x(), c.y(), c.z()), it.getSize()});
  }
  return out;
}

}  // namespace pgb
