// URDF strings written for the robot tests from first principles.
#pragma once

#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "core/geometry.h"

namespace pgb::testing {

struct DhRow {
  double a, alpha, d;
};

/// Barrett WAM standard DH parameters (a, alpha, d).
inline std::array<DhRow, 7> wamDh() {
  return {{{0, -M_PI / 2, 0},
           {0, M_PI / 2, 0},
           {0.045, -M_PI / 2, 0.55},
           {-0.045, M_PI / 2, 0},
           {0, -M_PI / 2, 0.3},
           {0, M_PI / 2, 0},
           {0, 0, 0.06}}};
}

/// Product of standard DH transforms Rz(q) Tz(d) Tx(a) Rx(alpha).
inline Iso3 dhForward(const std::array<DhRow, 7>& dh, const VecX& q) {
  Iso3 T = Iso3::Identity();
  for (int i = 0; i < 7; ++i) {
    const auto& r = dh[static_cast<size_t>(i)];
    Iso3 A = Iso3::Identity();
    A.rotate(Eigen::AngleAxisd(q[i], Vec3::UnitZ()));
    A.translate(Vec3(r.a, 0, r.d));
    A.rotate(Eigen::AngleAxisd(r.alpha, Vec3::UnitX()));
    T = T * A;
  }
  return T;
}

/// A 7-DOF arm in URDF from DH rows: link i's frame is DH frame i-1 rotated by q_i,
/// so joint i's origin is the rest of DH row i-1; a fixed "flange" link is DH frame 7.
/// The arm hangs from a "mount" link that sits at `mount_xyz` below a root "world_link".
inline std::string dhArmUrdf(const std::array<DhRow, 7>& dh,
                             const std::string& mount_xyz = "0 0 0") {
  std::ostringstream u;
  u.precision(17);
  u << "<robot name=\"dh_arm\">\n<link name=\"world_link\"/>\n"
    << "<link name=\"mount\"><collision><geometry><box size=\"0.2 0.2 0.2\"/></geometry>"
       "</collision></link>\n"
    << "<joint name=\"mount_fixed\" type=\"fixed\"><parent link=\"world_link\"/>"
       "<child link=\"mount\"/><origin xyz=\""
    << mount_xyz << "\" rpy=\"0 0 0\"/></joint>\n";
  std::string parent = "mount";
  for (int i = 0; i < 7; ++i) {
    const std::string name = "link" + std::to_string(i + 1);
    u << "<link name=\"" << name << "\"><inertial><origin xyz=\"0.01 0.02 0.05\"/><mass value=\""
      << 1.0 + i << "\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" "
      << "izz=\"0.01\"/></inertial><collision><origin xyz=\"0 0 0.05\"/><geometry><cylinder "
         "radius=\"0.04\" length=\"0.1\"/></geometry></collision></link>\n";
    u << "<joint name=\"j" << i + 1 << "\" type=\"revolute\"><parent link=\"" << parent
      << "\"/><child link=\"" << name << "\"/>";
    if (i > 0) {
      const auto& r = dh[static_cast<size_t>(i - 1)];
      u << "<origin xyz=\"" << r.a << " 0 " << r.d << "\" rpy=\"" << r.alpha << " 0 0\"/>";
    }
    u << "<axis xyz=\"0 0 1\"/><limit lower=\"-2.5\" upper=\"2.5\" effort=\"30\" "
         "velocity=\"2\"/></joint>\n";
    parent = name;
  }
  const auto& r = dh[6];
  u << "<link name=\"flange\"/><joint name=\"flange_fixed\" type=\"fixed\"><parent link=\""
    << parent << "\"/><child link=\"flange\"/><origin xyz=\"" << r.a << " 0 " << r.d << "\" rpy=\""
    << r.alpha << " 0 0\"/></joint>\n";
  u << "<link name=\"finger\"><inertial><mass value=\"0.5\"/><inertia ixx=\"0.01\" ixy=\"0\" "
       "ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial><collision><origin "
       "xyz=\"0 0 0.03\"/><geometry><box size=\"0.02 0.03 0.06\"/></geometry></collision>"
       "</link>\n<joint name=\"finger_joint\" type=\"revolute\"><parent link=\"flange\"/>"
       "<child link=\"finger\"/><origin xyz=\"0 0.02 0.01\" rpy=\"0.3 0 0\"/>"
       "<axis xyz=\"1 0 0\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"
       "</joint>\n</robot>\n";
  return u.str();
}

}  // namespace pgb::testing
