#include "scene/yaml_geometry.h"

#include <cmath>
#include <string>
#include <vector>

namespace pgb {

namespace {

// Components named `names`, from a list of that length or a map with exactly those keys.
std::vector<double> components(const YamlNode& n, const std::vector<std::string>& names,
                               const std::string& what) {
  if (n.isSequence()) {
    if (n.size() != names.size()) n.fail(what);
    return n.numbers(names.size());
  }
  if (!n.isMap()) n.fail(what);
  n.checkKeys(names);
  std::vector<double> out;
  for (const auto& name : names) out.push_back(n.getNumber(name));
  return out;
}

}  // namespace

Eigen::Vector2d readVec2(const YamlNode& n) {
  const auto v = components(n, {"x", "y"}, "a 2-vector [x, y]");
  return Eigen::Vector2d(v[0], v[1]);
}

Vec3 readVec3(const YamlNode& n) {
  const auto v = components(n, {"x", "y", "z"}, "a 3-vector [x, y, z]");
  return Vec3(v[0], v[1], v[2]);
}

Eigen::Quaterniond readQuaternion(const YamlNode& n) {
  const auto v = components(n, {"x", "y", "z", "w"}, "a quaternion [x, y, z, w]");
  Eigen::Quaterniond q(v[3], v[0], v[1], v[2]);  // Eigen's constructor takes w first
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
    n.fail("a unit quaternion [x, y, z, w] (|norm - 1| <= 0.02)", "norm " + formatNumber(norm));
  }
  q.normalize();
  return q;
}

Iso3 readPose(const YamlNode& n) {
  if (!n.isMap()) n.fail("a pose {position: [x, y, z], orientation: [x, y, z, w]}");
  n.checkKeys({"position", "orientation"});
  const auto p = n.find("position");
  const auto o = n.find("orientation");
  return makePose(p ? readVec3(*p) : Vec3::Zero(),
                  o ? readQuaternion(*o) : Eigen::Quaterniond::Identity());
}

}  // namespace pgb
