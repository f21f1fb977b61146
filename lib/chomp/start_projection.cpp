#include "chomp/start_projection.h"

#include <Eigen/Dense>
#include <algorithm>
#include <string>

#include "core/error.h"

namespace pgb {

namespace {
// y = (C C^T)^-1 r for the m active rows (m <= 6); a complete orthogonal decomposition
// tolerates rows made dependent by frozen joints.
// Returns C_m^T y, the least-norm joint step with C_m dq = r, for the m active rows.
VecX leastNormStep(const Mat6X& C, int m, const VecX& r) {
  const MatX Cm = C.topRows(m);
  const MatX G = Cm * Cm.transpose();
  const VecX y = G.completeOrthogonalDecomposition().solve(r);
  return Cm.transpose() * y;
}
}  // namespace

void projectStep(const RobotModel& model, const KinematicsData& data, const StartConstraint& c,
                 const VecX& g, MatX& step) {
  Vec6 h;
  Mat6X C;
  const int m = constraintRows(model, data, c, h, C);
  if (m == 0) return;
  const VecX r = C.topRows(m) * step.row(0).transpose();
  const VecX dq0 = leastNormStep(C, m, r) / g[0];
  step.noalias() -= g * dq0.transpose();
}

double correctOffset(const RobotModel& model, KinematicsData& data, const StartConstraint& c,
                     const VecX& g, MatX& xi, double tol, int max_steps, const JointMask* frozen) {
  if (frozen && model.dof() > static_cast<int>(frozen->size()))
    throw InputError("robot: " + std::to_string(model.dof()) +
                     " joints, more than the start projection handles (" +
                     std::to_string(frozen->size()) + ")");
  Vec6 h;
  Mat6X C;
  double residual = 0.0;
  for (int k = 0;; ++k) {
    forwardKinematics(model, data, xi.row(0).transpose());
    const int m = constraintRows(model, data, c, h, C);
    residual = headNorm(h, m);
    if (residual <= tol || k >= max_steps || !std::isfinite(residual)) break;
    if (frozen)
      for (int j = 0; j < model.dof(); ++j)
        if ((*frozen)[static_cast<size_t>(j)]) C.col(j).setZero();
    VecX hm(m);
    for (int i = 0; i < m; ++i) hm[i] = h[i];
    const VecX dq0 = leastNormStep(C, m, hm) / g[0];
    xi.noalias() -= g * dq0.transpose();
  }
  return residual;
}

bool correctOffsetWithinLimits(const RobotModel& model, KinematicsData& data,
                               const StartConstraint& constraint, double tol, double accept,
                               MatX& q) {
  const VecX& lo = model.lowerLimits();
  const VecX& hi = model.upperLimits();
  JointMask held{};
  correctOffset(model, data, constraint, VecX::Ones(1), q, tol, 10);
  for (int round = 0; round < 4; ++round) {
    bool inside = true;
    for (int j = 0; j < model.dof(); ++j) {
      if (q(0, j) >= lo[j] && q(0, j) <= hi[j]) continue;
      inside = false;
      q(0, j) = std::clamp(q(0, j), lo[j], hi[j]);
      if (j < static_cast<int>(held.size())) held[static_cast<size_t>(j)] = true;
    }
    forwardKinematics(model, data, q.row(0).transpose());
    const double residual = constraintResidual(model, data, constraint);
    if (inside && residual <= accept) return true;
    correctOffset(model, data, constraint, VecX::Ones(1), q, tol, 10, &held);
  }
  forwardKinematics(model, data, q.row(0).transpose());
  return model.withinLimits(q.row(0).transpose(), 0.0) &&
         constraintResidual(model, data, constraint) <= accept;
}

}  // namespace pgb
