#include "chomp/start_constraint.h"

#include <cmath>

namespace pgb {

Vec6 pose6(const Iso3& T) {
  Vec6 p;
  p.head<3>() = T.translation();
  p.tail<3>() = rpyFromRotation(T.linear());
  return p;
}

Mat3 angleRateMap(const Vec3& rpy) {
  // omega = E rates with E = [Rz Ry e_x, Rz e_y, e_z] for R = Rz(yaw) Ry(pitch) Rx(roll).
  const double cp = std::cos(rpy[1]), sp = std::sin(rpy[1]);
  const double cy = std::cos(rpy[2]), sy = std::sin(rpy[2]);
  Mat3 Einv;
  Einv << cy / cp, sy / cp, 0.0,  //
      -sy, cy, 0.0,               //
      cy * sp / cp, sy * sp / cp, 1.0;
  return Einv;
}

Vec6 constraintPose(const RobotModel& model, const KinematicsData& data, const StartConstraint& c,
                    Mat6X* jacobian) {
  const int tip = c.tip_link >= 0 ? c.tip_link : model.tipLink();
  const Iso3 object = linkPose(model, data, tip) * c.grasp;
  const Vec6 p = pose6(c.frame.inverse() * object);
  if (jacobian) {
    // Object-frame Jacobian in the world, rotated into T_c, angles by the rate map.
    thread_local Mat6X J;  // one thread's scratch: no allocation once sized
    frameJacobian(model, data, tip, c.grasp, J);
    const Mat3 Rc = c.frame.linear().transpose();
    jacobian->resize(6, model.dof());
    jacobian->topRows<3>().noalias() = Rc * J.topRows<3>();
    jacobian->bottomRows<3>().noalias() = angleRateMap(p.tail<3>()) * Rc * J.bottomRows<3>();
  }
  return p;
}

namespace {
// Index of free coordinate k (x, y, yaw) in pose6.
constexpr int kFreeIndex[3] = {0, 1, 5};
}  // namespace

int constraintRows(const RobotModel& model, const KinematicsData& data, const StartConstraint& c,
                   Vec6& h, Mat6X& C) {
  thread_local Mat6X J;  // one thread's scratch: no allocation once sized
  const Vec6 p = constraintPose(model, data, c, &J);
  C.resize(6, model.dof());
  int m = 0;
  for (int i = 0; i < 6; ++i)
    if (c.select[static_cast<size_t>(i)]) {
      h[m] = p[i];
      C.row(m++) = J.row(i);
    }
  for (int k = 0; k < 3; ++k) {
    const int i = kFreeIndex[k];
    if (c.select[static_cast<size_t>(i)] || !(c.free_min[k] < c.free_max[k])) continue;
    if (p[i] < c.free_min[k] || p[i] > c.free_max[k]) {
      h[m] = p[i] - (p[i] < c.free_min[k] ? c.free_min[k] : c.free_max[k]);
      C.row(m++) = J.row(i);
    }
  }
  return m;
}

double constraintResidual(const RobotModel& model, const KinematicsData& data,
                          const StartConstraint& c) {
  Vec6 h;
  thread_local Mat6X C;  // one thread's scratch: no allocation once sized
  const int m = constraintRows(model, data, c, h, C);
  return headNorm(h, m);
}

}  // namespace pgb
