#include "robot/spheres.h"

#include <cmath>

#include "core/error.h"

namespace pgb {

const OptionTable<SphereOptions>& SphereOptions::fields() {
  static const OptionTable<SphereOptions> table = {
      {"tolerance_m", &SphereOptions::tolerance_m, "m", 0, 0.2, true, false,
       "largest distance a body sphere reaches outside its link's primitive"}};
  return table;
}

void SphereOptions::validate() const {
  validateFields(*this, fields(), "context.spheres");
  for (const auto& [link, spheres] : overrides)
    for (const auto& s : spheres)
      if (!(s.second > 0.0))
        throw InputError("spheres.overrides." + link + ": expected radii > 0, got " +
                         std::to_string(s.second));
}

namespace {

// Splits a box of half extents h into n[0] x n[1] x n[2] cells, each covered by the
// sphere through its corners. A sphere of radius r about a cell of half extents e
// contains the ball of radius min(e) inside the box, so it reaches at most
// r - min(e) outside: refine the longest cell axis until that is within tol.
std::vector<std::pair<Vec3, double>> coverBox(const Vec3& half, const Iso3& pose, double tol) {
  Eigen::Vector3i n(1, 1, 1);
  Vec3 e = half;
  while (e.norm() - e.minCoeff() > tol) {
    Eigen::Index axis;
    e.maxCoeff(&axis);
    n[axis] += 1;
    e = half.cwiseQuotient(n.cast<double>());
  }
  std::vector<std::pair<Vec3, double>> out;
  for (int i = 0; i < n.x(); ++i)
    for (int j = 0; j < n.y(); ++j)
      for (int k = 0; k < n.z(); ++k) {
        const Vec3 c(-half.x() + (2 * i + 1) * e.x(), -half.y() + (2 * j + 1) * e.y(),
                     -half.z() + (2 * k + 1) * e.z());
        out.emplace_back(pose * c, e.norm());
      }
  return out;
}

// Cylinder: a row of spheres along the axis, each covering a slab of half height e:
// r = sqrt(rho^2 + e^2), which reaches r - rho beyond the side; choose e so that this
// is within tol. Beyond the two flat caps the end spheres reach r - e further (a single
// row cannot be tight on both the side and the caps; the caps sit at joints, where
// neighbouring links overlap anyway).
std::vector<std::pair<Vec3, double>> coverCylinder(double rho, double height, const Iso3& pose,
                                                   double tol) {
  const double half = 0.5 * height;
  const double e_max = std::sqrt((rho + tol) * (rho + tol) - rho * rho);
  const int n = std::max(1, static_cast<int>(std::ceil(half / e_max)));
  const double e = half / n;
  std::vector<std::pair<Vec3, double>> out;
  for (int k = 0; k < n; ++k)
    out.emplace_back(pose * Vec3(0, 0, -half + (2 * k + 1) * e), std::hypot(rho, e));
  return out;
}

}  // namespace

std::vector<std::pair<Vec3, double>> coverShape(const Shape& s, double tolerance_m) {
  switch (s.type) {
    case Shape::Type::Sphere:
      return {{s.pose.translation(), s.radius}};
    case Shape::Type::Box:
      return coverBox(0.5 * s.box_size, s.pose, tolerance_m);
    case Shape::Type::Cylinder:
      return coverCylinder(s.radius, s.height, s.pose, tolerance_m);
    case Shape::Type::Mesh:
      break;  // the robot's links are primitives (robot_model.cpp reads no URDF meshes)
  }
  return {};
}

std::vector<BodySphere> generateBodySpheres(const RobotModel& model, const SphereOptions& options) {
  options.validate();
  std::vector<BodySphere> out;
  for (int i = 0; i < static_cast<int>(model.links().size()); ++i) {
    const LinkInfo& l = model.link(i);
    if (l.frame == 0 && !options.include_static) continue;
    std::vector<std::pair<Vec3, double>> local;
    const auto it = options.overrides.find(l.name);
    if (it != options.overrides.end()) {
      local = it->second;
    } else {
      for (const Shape& s : l.collision) {
        auto c = coverShape(s, options.tolerance_m);
        local.insert(local.end(), c.begin(), c.end());
      }
    }
    for (const auto& [center, radius] : local)
      out.push_back(BodySphere{i, l.frame, l.offset * center, radius});
  }
  return out;
}

void sphereCenters(const KinematicsData& data, const std::vector<BodySphere>& spheres,
                   std::vector<Vec3>& centers) {
  centers.resize(spheres.size());
  for (size_t i = 0; i < spheres.size(); ++i)
    centers[i] = data.frames[static_cast<size_t>(spheres[i].frame)] * spheres[i].center;
}

}  // namespace pgb
