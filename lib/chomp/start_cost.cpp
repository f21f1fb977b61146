#include "chomp/start_cost.h"

#include <cmath>

#include "chomp/start_constraint.h"

namespace pgb {

double QuadraticStartCost::value(const Pose2& o, Eigen::Vector3d* grad) const {
  const double dx = o.x - min_.x, dy = o.y - min_.y, dth = wrapAngle(o.theta - min_.theta);
  if (grad) *grad = Eigen::Vector3d(k_xy_ * dx, k_xy_ * dy, k_th_ * dth);
  return 0.5 * k_xy_ * (dx * dx + dy * dy) + 0.5 * k_th_ * dth * dth;
}

double StartCost::valueAtStart(const RobotModel& model, const KinematicsData& data,
                               KinematicsData& /*scratch*/, int tip_link, const Iso3& grasp,
                               VecX* grad) const {
  return liftedStartCost(model, data, tip_link, grasp, *this, grad);
}

Pose2 planarProjection(const Iso3& object) {
  const Vec3 rpy = rpyFromRotation(object.linear());
  return {object.translation().x(), object.translation().y(), rpy[2]};
}

double liftedStartCost(const RobotModel& model, const KinematicsData& data, int tip_link,
                       const Iso3& grasp, const StartCost& cost, VecX* grad) {
  const int tip = tip_link >= 0 ? tip_link : model.tipLink();
  const Iso3 object = linkPose(model, data, tip) * grasp;
  const Pose2 o = planarProjection(object);
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  const double u = cost.value(o, grad ? &g : nullptr);
  if (grad) {
    const Mat6X J = frameJacobian(model, data, tip, grasp);
    // Heading rate: third row of the angle-rate map (equals omega_z on a level surface).
    const Vec3 rpy = rpyFromRotation(object.linear());
    const Eigen::RowVector3d yaw_rate = angleRateMap(rpy).row(2);
    *grad = g[0] * J.row(0).transpose() + g[1] * J.row(1).transpose() +
            g[2] * (yaw_rate * J.bottomRows<3>()).transpose();
  }
  return u;
}

}  // namespace pgb
