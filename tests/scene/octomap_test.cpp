// world.octomap of an included planning scene: an octree written by the octomap library itself
// (binary and full forms) comes back as one box per occupied leaf, at the map's pose.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "core/error.h"
#include "scene/loader.h"
#include "scene/octomap_data.h"

namespace pgb {
namespace {

const std::string kGood = std::string(PGB_SOURCE_DIR) + "/tests/scene/good/";

// Points at least two voxels apart, so that no leaves merge: each is its own occupied leaf;
// none on a voxel boundary (octomap keys points in float).
std::vector<Vec3> scatteredPoints() {
  std::vector<Vec3> p;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j)
      p.emplace_back(0.1 * i + 0.011, 0.1 * j - 0.149, 0.05 * (i + j) + 0.007);
  return p;
}

std::vector<std::uint8_t> treeBytes(double res, bool binary) {
  octomap::OcTree tree(res);
  for (const Vec3& v : scatteredPoints())
    tree.updateNode(octomap::point3d(v.x(), v.y(), v.z()), true);
  std::ostringstream os(std::ios::binary);
  if (binary) {
    tree.writeBinaryData(os);
  } else {
    tree.writeData(os);
  }
  const std::string s = os.str();
  return std::vector<std::uint8_t>(s.begin(), s.end());
}

// A planning-scene world with the octomap, at (1, 2, 0.5) turned by 90 degrees about z.
std::string worldYaml(const std::vector<std::uint8_t>& bytes, bool binary, double res) {
  std::string data;
  for (std::uint8_t b : bytes)
    data +=
        (data.empty() ? "" : ", ") + std::to_string(static_cast<int>(static_cast<std::int8_t>(b)));
  std::ostringstream os;
  os << "world:\n  collision_objects: []\n  octomap:\n    header: {frame_id: world}\n"
     << "    origin: {position: [1, 2, 0.5], orientation: [0, 0, 0.7071068, 0.7071068]}\n"
     << "    octomap:\n      binary: " << (binary ? "true" : "false") << "\n      id: OcTree\n"
     << "      resolution: " << res << "\n      data: [" << data << "]\n";
  return os.str();
}

std::string sceneIncluding(const std::string& world_file) {
  return "task: drill\nrobot: {urdf: mobile_arm.urdf, base_link: base_link, tip_link: tool}\n"
         "world:\n  file: " +
         world_file +
         "\n  collision_objects:\n"
         "    - id: table\n      primitives: [{type: box, dimensions: [1, 1, 0.7]}]\n"
         "      primitive_poses: [{position: [3, 3, 0.35]}]\n"
         "support: table\nobject: {size: [0.2, 0.1, 0.03], mass: 0.5, start: {x: 3, y: 3}, grasp: "
         "{}}\n"
         "goal: {object_pose: {position: [2.5, 3, 1.0]}}\nconstraint: {type: plane}\n";
}

std::string writeWorld(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(Octomap, EveryOccupiedLeafIsABoxAtTheMapsPoseInBothForms) {
  const double res = 0.02;
  for (bool binary : {true, false}) {
    const std::vector<std::uint8_t> bytes = treeBytes(res, binary);
    const auto voxels = readOctomapData(bytes, binary, "OcTree", res);
    ASSERT_EQ(voxels.size(), scatteredPoints().size()) << binary;
    const std::string file = writeWorld(binary ? "pgb_octomap_b.yaml" : "pgb_octomap_f.yaml",
                                        worldYaml(bytes, binary, res));
    const Scene s = parseScene(sceneIncluding(file), "o.yaml", kGood);
    ASSERT_EQ(s.world.size(), 2u);
    EXPECT_EQ(s.world[0].id, "octomap");
    const auto& boxes = s.world[0].shapes;
    ASSERT_EQ(boxes.size(), scatteredPoints().size());
    // Each point lies in exactly one box of edge res, which is turned and placed with the map.
    const Iso3 map =
        makePose(Vec3(1, 2, 0.5), Eigen::Quaterniond(0.7071068, 0, 0, 0.7071068).normalized());
    for (const Vec3& p : scatteredPoints()) {
      int holding = 0;
      for (const Shape& b : boxes) {
        EXPECT_EQ(b.type, Shape::Type::Box);
        EXPECT_NEAR(b.box_size.x(), res, 1e-9);
        if (signedDistance(b, map * p) <= 1e-9) ++holding;
      }
      EXPECT_EQ(holding, 1) << p.transpose();
    }
  }
}

TEST(Octomap, AWrongResolutionTruncatedDataAndAnotherTreeTypeAreRefusedAtTheirKeys) {
  const std::vector<std::uint8_t> bytes = treeBytes(0.02, true);
  const auto refusal = [&](const std::string& text) {
    const std::string file = writeWorld("pgb_octomap_bad.yaml", text);
    try {
      parseScene(sceneIncluding(file), "o.yaml", kGood);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string m = refusal(worldYaml(bytes, true, 0));
  EXPECT_NE(
      m.find(":9:19: world.octomap.octomap.resolution: expected a positive voxel edge (m), got 0"),
      std::string::npos)
      << m;
  m = refusal(worldYaml(bytes, true, -0.02));
  EXPECT_NE(m.find("world.octomap.octomap.resolution: expected a positive voxel edge"),
            std::string::npos)
      << m;
  const std::vector<std::uint8_t> cut(bytes.begin(),
                                      bytes.begin() + static_cast<long>(bytes.size() / 2));
  m = refusal(worldYaml(cut, true, 0.02));
  EXPECT_NE(
      m.find(
          "world.octomap.octomap.data: expected an octree octomap reads (binary, resolution 0.02)"),
      std::string::npos)
      << m;
  std::vector<std::uint8_t> longer = bytes;
  longer.push_back(7);
  m = refusal(worldYaml(longer, true, 0.02));
  EXPECT_NE(m.find("bytes are left after the tree"), std::string::npos) << m;
  std::string other = worldYaml(bytes, true, 0.02);
  other.replace(other.find("id: OcTree"), 10, "id: ColorOcTree");
  m = refusal(other);
  EXPECT_NE(m.find("the tree type (id) must be OcTree"), std::string::npos) << m;
  std::string big = worldYaml(bytes, true, 0.02);
  big.replace(big.find("data: ["), 7, "data: [300, ");
  m = refusal(big);
  EXPECT_NE(m.find("expected a byte (an integer in [-128, 255]), got 300"), std::string::npos) << m;
}

}  // namespace
}  // namespace pgb
