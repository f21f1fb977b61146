#include "robot/kinematics.h"

namespace pgb {

KinematicsData::KinematicsData(const RobotModel& model)
    : q(VecX::Zero(model.dof())),
      frames(static_cast<size_t>(model.dof()) + 1, Iso3::Identity()),
      axes_world(static_cast<size_t>(model.dof()), Vec3::UnitZ()),
      origins_world(static_cast<size_t>(model.dof()), Vec3::Zero()) {}

void forwardKinematics(const RobotModel& model, KinematicsData& data, const VecX& q) {
  data.q = q;
  data.frames[0] = model.basePose();
  const auto& joints = model.joints();
  for (size_t k = 0; k < joints.size(); ++k) {
    const JointInfo& j = joints[k];
    const Iso3 T = data.frames[k] * j.origin;
    data.axes_world[k] = T.linear() * j.axis;
    data.origins_world[k] = T.translation();
    const double qk = q[static_cast<Eigen::Index>(k)];
    Iso3& next = data.frames[k + 1];
    if (j.type == JointInfo::Type::Revolute) {
      // T * (rotation about the axis): the translation is T's.
      next.linear() = T.linear() * Eigen::AngleAxisd(qk, j.axis).toRotationMatrix();
      next.translation() = T.translation();
    } else {
      next.linear() = T.linear();
      next.translation() = T.linear() * (qk * j.axis) + T.translation();
    }
  }
}

Iso3 linkPose(const RobotModel& model, const KinematicsData& data, int link) {
  const LinkInfo& l = model.link(link);
  return data.frames[static_cast<size_t>(l.frame)] * l.offset;
}

void pointJacobian(const RobotModel& model, const KinematicsData& data, int frame,
                   const Vec3& point_world, Eigen::Matrix3Xd& J) {
  const int n = model.dof();
  if (J.cols() != n) J.resize(3, n);
  J.setZero();
  const auto& joints = model.joints();
  for (int k = 0; k < frame; ++k) {
    const auto ks = static_cast<size_t>(k);
    if (joints[ks].type == JointInfo::Type::Revolute) {
      J.col(k) = data.axes_world[ks].cross(point_world - data.origins_world[ks]);
    } else {
      J.col(k) = data.axes_world[ks];
    }
  }
}

Eigen::Matrix<double, 6, Eigen::Dynamic> frameJacobian(const RobotModel& model,
                                                       const KinematicsData& data, int link,
                                                       const Iso3& offset) {
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, model.dof());
  frameJacobian(model, data, link, offset, J);
  return J;
}

void frameJacobian(const RobotModel& model, const KinematicsData& data, int link,
                   const Iso3& offset, Eigen::Matrix<double, 6, Eigen::Dynamic>& J) {
  const int n = model.dof();
  const int frame = model.link(link).frame;
  const Vec3 p = (linkPose(model, data, link) * offset).translation();
  if (J.cols() != n) J.resize(6, n);
  J.setZero();
  const auto& joints = model.joints();
  for (int k = 0; k < frame; ++k) {
    const auto ks = static_cast<size_t>(k);
    if (joints[ks].type == JointInfo::Type::Revolute) {
      J.block<3, 1>(0, k) = data.axes_world[ks].cross(p - data.origins_world[ks]);
      J.block<3, 1>(3, k) = data.axes_world[ks];
    } else {
      J.block<3, 1>(0, k) = data.axes_world[ks];
    }
  }
}

VecX gravityTorques(const RobotModel& model, const KinematicsData& data, double payload_kg,
                    const Vec3& payload_point_world, double gravity) {
  // tau = dV/dq with V = sum m g z: sum over links of J_com^T (0, 0, m g).
  VecX tau = VecX::Zero(model.dof());
  Eigen::Matrix3Xd J(3, model.dof());
  const auto add = [&](int frame, const Vec3& p, double mass) {
    if (frame == 0 || mass == 0.0) return;
    pointJacobian(model, data, frame, p, J);
    tau += J.row(2).transpose() * (mass * gravity);
  };
  for (int i = 0; i < static_cast<int>(model.links().size()); ++i) {
    const LinkInfo& l = model.link(i);
    add(l.frame, linkPose(model, data, i) * l.com, l.mass);
  }
  add(model.link(model.tipLink()).frame, payload_point_world, payload_kg);
  return tau;
}

}  // namespace pgb
