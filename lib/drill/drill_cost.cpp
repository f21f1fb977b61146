#include "drill/drill_cost.h"

#include <cmath>

#include "core/error.h"
#include "scene/yaml_reader.h"

namespace pgb {

namespace {
void require(bool ok, const std::string& field, double v, const std::string& rule) {
  if (!ok) throw InputError("drill." + field + ": expected " + rule + ", got " + formatNumber(v));
}

int holdingLink(const RobotModel& model, const DrillCostParams& p) {
  return p.tip_link >= 0 ? p.tip_link : model.tipLink();
}

Vec3 comWorld(const RobotModel& model, const KinematicsData& data, const DrillCostParams& p) {
  return linkPose(model, data, holdingLink(model, p)) * p.com_in_tip;
}
}  // namespace

void DrillCostParams::validate() const {
  require(std::isfinite(beta_f) && beta_f >= 0, "beta_f", beta_f, "a number >= 0");
  require(std::isfinite(beta_d) && beta_d >= 0, "beta_d", beta_d, "a number >= 0");
  require(std::isfinite(mass_kg) && mass_kg > 0, "mass_kg", mass_kg, "a number > 0");
  require(std::isfinite(gravity) && gravity > 0, "gravity", gravity, "a number > 0");
  require(std::isfinite(distance_smoothing_m) && distance_smoothing_m > 0, "distance_smoothing_m",
          distance_smoothing_m, "a number > 0");
  require(std::isfinite(fd_step_rad) && fd_step_rad > 0 && fd_step_rad < 0.1, "fd_step_rad",
          fd_step_rad, "a number in (0, 0.1)");
}

double drillDistanceCost(const Pose2& o, const Pose2& start, double smoothing_m,
                         Eigen::Vector2d* grad_xy) {
  const Eigen::Vector2d d(o.x - start.x, o.y - start.y);
  const double r = std::sqrt(d.squaredNorm() + smoothing_m * smoothing_m);
  if (grad_xy) *grad_xy = d / r;
  return r - smoothing_m;
}

double drillTorqueCost(const RobotModel& model, const KinematicsData& data,
                       const DrillCostParams& p) {
  const int link = holdingLink(model, p);
  Eigen::Matrix3Xd J(3, model.dof());
  pointJacobian(model, data, model.link(link).frame, comWorld(model, data, p), J);
  const Vec3 F(0.0, 0.0, -p.mass_kg * p.gravity);
  const VecX tau = J.transpose() * F;  // joint torques from the drill's weight
  return tau.squaredNorm();            // F^T J J^T F
}

VecX drillTorqueCostGradient(const RobotModel& model, KinematicsData& scratch, const VecX& q,
                             const DrillCostParams& p, double h) {
  VecX g(q.size());
  VecX qh = q;
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    qh[j] = q[j] + h;
    forwardKinematics(model, scratch, qh);
    const double a = drillTorqueCost(model, scratch, p);
    qh[j] = q[j] - h;
    forwardKinematics(model, scratch, qh);
    const double b = drillTorqueCost(model, scratch, p);
    qh[j] = q[j];
    g[j] = (a - b) / (2.0 * h);
  }
  return g;
}

DrillStartCost::DrillStartCost(const DrillCostParams& params) : p_(params) { p_.validate(); }

double DrillStartCost::value(const Pose2& o, Eigen::Vector3d* grad) const {
  Eigen::Vector2d g;
  const double u = drillDistanceCost(o, p_.start, p_.distance_smoothing_m, grad ? &g : nullptr);
  if (grad) *grad = Eigen::Vector3d(p_.beta_d * g.x(), p_.beta_d * g.y(), 0.0);
  return p_.beta_d * u;
}

double DrillStartCost::valueAtStart(const RobotModel& model, const KinematicsData& data,
                                    KinematicsData& scratch, int tip_link, const Iso3& grasp,
                                    VecX* grad) const {
  // beta_d u_d lifted through J^T (the planar part); beta_f u_f of q_0 itself.
  double u = liftedStartCost(model, data, tip_link, grasp, *this, grad);
  if (p_.beta_f > 0.0) {
    u += p_.beta_f * drillTorqueCost(model, data, p_);
    if (grad)
      *grad += p_.beta_f * drillTorqueCostGradient(model, scratch, data.q, p_, p_.fd_step_rad);
  }
  return u;
}

DrillCostParts DrillStartCost::parts(const RobotModel& model, const KinematicsData& data,
                                     const Iso3& grasp) const {
  DrillCostParts out;
  const Pose2 o = planarProjection(linkPose(model, data, holdingLink(model, p_)) * grasp);
  out.u_d = drillDistanceCost(o, p_.start, p_.distance_smoothing_m, nullptr);
  out.u_f = drillTorqueCost(model, data, p_);
  out.total = p_.beta_f * out.u_f + p_.beta_d * out.u_d;
  return out;
}

VecX liftTorques(const RobotModel& model, const KinematicsData& data, const DrillCostParams& p) {
  // gravityTorques attaches the payload to the model's tip frame.
  if (holdingLink(model, p) != model.tipLink() &&
      model.link(holdingLink(model, p)).frame != model.link(model.tipLink()).frame)
    throw InputError("drill.tip_link: the drill must be held by a link moving with the tip");
  return gravityTorques(model, data, p.mass_kg, comWorld(model, data, p), p.gravity);
}

TorqueCheck checkLiftTorques(const RobotModel& model, KinematicsData& scratch, const MatX& traj,
                             const DrillCostParams& p, double limit_fraction) {
  TorqueCheck out;
  const VecX effort = model.effortLimits();
  for (Eigen::Index t = 0; t < traj.rows(); ++t) {
    forwardKinematics(model, scratch, traj.row(t).transpose());
    const VecX tau = liftTorques(model, scratch, p);
    for (Eigen::Index j = 0; j < tau.size(); ++j) {
      if (!(effort[j] > 0.0)) continue;
      const double limit = limit_fraction * effort[j];
      const double ratio = std::abs(tau[j]) / limit;
      if (ratio > out.max_ratio || out.waypoint < 0) {
        out.max_ratio = ratio;
        out.waypoint = static_cast<int>(t);
        out.joint = static_cast<int>(j);
        out.torque = tau[j];
        out.limit = limit;
      }
    }
  }
  out.feasible = out.max_ratio <= 1.0;
  return out;
}

}  // namespace pgb
