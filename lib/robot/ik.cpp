#include "robot/ik.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace pgb {

const OptionTable<IkOptions>& IkOptions::fields() {
  using O = IkOptions;
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const OptionTable<O> table = {
      {"max_iterations", &O::max_iterations, "", 1, inf, false, false, "iterations per attempt"},
      {"restarts", &O::restarts, "", 0, inf, false, false,
       "random restarts after the seeded attempt"},
      {"position_tolerance_m", &O::position_tolerance_m, "m", 0, inf, true, false,
       "success threshold on the position error"},
      {"orientation_tolerance_rad", &O::orientation_tolerance_rad, "rad", 0, inf, true, false,
       "success threshold on the rotation error"},
      {"damping", &O::damping, "", 0, inf, false, false, "damped least squares' lambda"},
      {"max_step_rad", &O::max_step_rad, "rad", 0, inf, true, false,
       "cap on a joint step per iteration"},
  };
  return table;
}

void IkOptions::validate() const { validateFields(*this, fields(), "context.ik"); }

namespace {

struct PoseError {
  Eigen::Matrix<double, 6, 1> e;  // position (m), rotation vector (rad), world frame
  double pos = 0, rot = 0;
};

// With a free axis a (world), rotation about a is projected out of the error.
PoseError poseError(const Iso3& current, const Iso3& target, const Vec3& a) {
  PoseError pe;
  pe.e.head<3>() = target.translation() - current.translation();
  pe.e.tail<3>() = rotationLog(target.linear() * current.linear().transpose());
  pe.e.tail<3>() -= a.dot(pe.e.tail<3>()) * a;
  pe.pos = pe.e.head<3>().norm();
  pe.rot = pe.e.tail<3>().norm();
  return pe;
}

// Buffers of one descent, sized once per solve so that its iterations do not allocate.
struct DescentBuffers {
  explicit DescentBuffers(int dof) : J(6, dof), dq(dof) {}
  Eigen::Matrix<double, 6, Eigen::Dynamic> J;
  VecX dq;
};

// One damped-least-squares descent from q; returns the final error.
PoseError descend(const RobotModel& model, KinematicsData& data, int link, const Iso3& offset,
                  const Iso3& target, VecX& q, const IkOptions& opt, const VecX& lo, const VecX& hi,
                  DescentBuffers& buf) {
  const Vec3 a =
      opt.free_axis.norm() > 0 ? Vec3(target.linear() * opt.free_axis.normalized()) : Vec3::Zero();
  const Mat3 P = Mat3::Identity() - a * a.transpose();
  forwardKinematics(model, data, q);
  PoseError err = poseError(linkPose(model, data, link) * offset, target, a);
  const double lambda2 = opt.damping * opt.damping;
  for (int it = 0; it < opt.max_iterations; ++it) {
    if (err.pos <= opt.position_tolerance_m && err.rot <= opt.orientation_tolerance_rad) break;
    auto& J = buf.J;
    frameJacobian(model, data, link, offset, J);
    J.bottomRows<3>() = P * J.bottomRows<3>();
    const Eigen::Matrix<double, 6, 6> JJt =
        J * J.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
    VecX& dq = buf.dq;
    dq = J.transpose() * JJt.ldlt().solve(err.e);
    const double step = dq.cwiseAbs().maxCoeff();
    if (step > opt.max_step_rad) dq *= opt.max_step_rad / step;
    q = (q + dq).cwiseMax(lo).cwiseMin(hi);
    forwardKinematics(model, data, q);
    err = poseError(linkPose(model, data, link) * offset, target, a);
  }
  return err;
}

}  // namespace

IkResult solveIk(const RobotModel& model, KinematicsData& data, int link, const Iso3& offset,
                 const Iso3& target, const VecX& q_seed, const IkOptions& options, Rng& rng) {
  const VecX lo = model.lowerLimits(), hi = model.upperLimits();
  IkResult best;
  DescentBuffers buf(model.dof());
  best.position_error_m = best.orientation_error_rad = std::numeric_limits<double>::infinity();
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    VecX q(model.dof());
    if (attempt == 0 && q_seed.size() == model.dof()) {
      q = q_seed.cwiseMax(lo).cwiseMin(hi);
    } else {
      for (int i = 0; i < model.dof(); ++i) q[i] = rng.uniform(lo[i], hi[i]);
    }
    const PoseError err = descend(model, data, link, offset, target, q, options, lo, hi, buf);
    best.attempts = attempt + 1;
    const bool ok =
        err.pos <= options.position_tolerance_m && err.rot <= options.orientation_tolerance_rad;
    if (ok || err.pos + err.rot < best.position_error_m + best.orientation_error_rad) {
      best.q = q;
      best.position_error_m = err.pos;
      best.orientation_error_rad = err.rot;
    }
    if (ok) {
      best.success = true;
      return best;
    }
  }
  return best;
}

}  // namespace pgb
