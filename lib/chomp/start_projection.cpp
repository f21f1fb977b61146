#include "chomp/start_projection.h"

#include <Eigen/Dense>
#include <algorithm>
#include <string>
#include <tuple>

#include "core/error.h"

namespace pgb {

namespace {

// The m <= 6 active rows' quantities and the chain's joints, of fixed capacity (correctOffset
// refuses a chain longer than a JointMask), and one thread's Jacobian scratch: a projection
// allocates nothing once its thread has sized the scratch for the chain.
constexpr int kMaxJoints = static_cast<int>(std::tuple_size<JointMask>::value);
using RowVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 6, 1>;
using RowsMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;
using ActiveRows =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;

struct ProjectionScratch {
  Mat6X C;
  ActiveRows Cm;
  RowsMatrix G;
  Eigen::CompleteOrthogonalDecomposition<RowsMatrix> cod;
  RowVector y;
  JointVector dq;
  VecX q0;  ///< waypoint 0, for the kinematics
};

ProjectionScratch& scratch() {
  thread_local ProjectionScratch s;
  return s;
}

void requireJoints(const RobotModel& model) {
  if (model.dof() > kMaxJoints)
    throw InputError("robot: " + std::to_string(model.dof()) +
                     " joints, more than the start projection handles (" +
                     std::to_string(kMaxJoints) + ")");
}

// y = (C C^T)^-1 r for the m active rows (m <= 6); a complete orthogonal decomposition
// tolerates rows made dependent by frozen joints. Leaves C_m^T y, the least-norm joint step
// with C_m dq = r, in s.dq.
void leastNormStep(ProjectionScratch& s, int m, const RowVector& r) {
  s.Cm = s.C.topRows(m);
  s.G.noalias() = s.Cm * s.Cm.transpose();
  s.cod.compute(s.G);
  s.y = s.cod.solve(r);
  s.dq.noalias() = s.Cm.transpose() * s.y;
}

}  // namespace

void projectStep(const RobotModel& model, const KinematicsData& data, const StartConstraint& c,
                 const VecX& g, MatX& step) {
  requireJoints(model);
  ProjectionScratch& s = scratch();
  Vec6 h;
  const int m = constraintRows(model, data, c, h, s.C);
  if (m == 0) return;
  const RowVector r = s.C.topRows(m) * step.row(0).transpose();
  leastNormStep(s, m, r);
  s.dq /= g[0];
  step.noalias() -= g * s.dq.transpose();
}

double correctOffset(const RobotModel& model, KinematicsData& data, const StartConstraint& c,
                     const VecX& g, MatX& xi, double tol, int max_steps, const JointMask* frozen) {
  requireJoints(model);
  ProjectionScratch& s = scratch();
  Vec6 h;
  double residual = 0.0;
  for (int k = 0;; ++k) {
    s.q0 = xi.row(0).transpose();
    forwardKinematics(model, data, s.q0);
    const int m = constraintRows(model, data, c, h, s.C);
    residual = headNorm(h, m);
    if (residual <= tol || k >= max_steps || !std::isfinite(residual)) break;
    if (frozen)
      for (int j = 0; j < model.dof(); ++j)
        if ((*frozen)[static_cast<size_t>(j)]) s.C.col(j).setZero();
    const RowVector hm = h.head(m);
    leastNormStep(s, m, hm);
    s.dq /= g[0];
    xi.noalias() -= g * s.dq.transpose();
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
