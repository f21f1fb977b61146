#include "baselines/ompl_baselines.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>

#include "core/clock.h"
#include "core/error.h"
#include "core/rng.h"
#include "robot/kinematics.h"

namespace pgb::bench {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
constexpr double kCheckRefinement = 0.25;

double* values(ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }
const double* values(const ob::State* s) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values;
}

// 32 bits of a derived seed, for ompl::RNG::setLocalSeed.
std::uint_fast32_t seed32(std::uint64_t seed, const char* key) {
  return static_cast<std::uint_fast32_t>(deriveSeed(seed, key) & 0xffffffffULL);
}

// Uniform, near and Gaussian draws in the joint box from the project's generator.
class ProjectSampler : public ob::StateSampler {
 public:
  ProjectSampler(const ob::StateSpace* space, std::uint64_t seed, const VecX& lo, const VecX& hi)
      : ob::StateSampler(space), draw_(seed), lo_(lo), hi_(hi) {}
  void sampleUniform(ob::State* s) override {
    double* v = values(s);
    for (Eigen::Index i = 0; i < lo_.size(); ++i) v[i] = draw_.uniform(lo_[i], hi_[i]);
  }
  void sampleUniformNear(ob::State* s, const ob::State* near, double d) override {
    double* v = values(s);
    const double* n = values(near);
    for (Eigen::Index i = 0; i < lo_.size(); ++i)
      v[i] = std::clamp(n[i] + draw_.uniform(-d, d), lo_[i], hi_[i]);
  }
  void sampleGaussian(ob::State* s, const ob::State* mean, double sd) override {
    double* v = values(s);
    const double* m = values(mean);
    for (Eigen::Index i = 0; i < lo_.size(); ++i)
      v[i] = std::clamp(m[i] + sd * draw_.normal(), lo_[i], hi_[i]);
  }

 private:
  Rng draw_;
  VecX lo_, hi_;
};

// The project's exact checker (robot, held object, world, self) and the joint box.
class ExactValidity : public ob::StateValidityChecker {
 public:
  ExactValidity(const ob::SpaceInformationPtr& si, const TaskContext& ctx)
      : ob::StateValidityChecker(si), ctx_(ctx), data_(ctx.model()), q_(ctx.model().dof()) {}
  bool isValid(const ob::State* s) const override {
    if (!si_->satisfiesBounds(s)) return false;
    const double* v = values(s);
    for (Eigen::Index i = 0; i < q_.size(); ++i) q_[i] = v[i];
    return !ctx_.checker().check(q_, data_).collision;
  }

 private:
  const TaskContext& ctx_;
  mutable KinematicsData data_;  // one planning thread per call
  mutable VecX q_;
};

class SeededRrtConnect : public og::RRTConnect {
 public:
  SeededRrtConnect(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

class SeededRrtStar : public og::RRTstar {
 public:
  SeededRrtStar(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : RRTstar(si) {
    rng_.setLocalSeed(seed);
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed)
      : PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

void quietOmpl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
}

// n states along the path by arc length (L2), the path's first and last states kept exactly.
MatX resampleByLength(const MatX& p, int n) {
  std::vector<double> s(static_cast<size_t>(p.rows()), 0.0);
  for (Eigen::Index i = 1; i < p.rows(); ++i)
    s[static_cast<size_t>(i)] = s[static_cast<size_t>(i - 1)] + (p.row(i) - p.row(i - 1)).norm();
  const double total = s.back();
  MatX out(n, p.cols());
  Eigen::Index seg = 0;
  for (int k = 0; k < n; ++k) {
    if (k == 0 || k == n - 1) {
      out.row(k) = p.row(k == 0 ? 0 : p.rows() - 1);
      continue;
    }
    const double target = total * k / (n - 1);
    while (seg + 2 < p.rows() && s[static_cast<size_t>(seg + 1)] < target) ++seg;
    const double len = s[static_cast<size_t>(seg + 1)] - s[static_cast<size_t>(seg)];
    const double f =
        len > 0 ? std::clamp((target - s[static_cast<size_t>(seg)]) / len, 0.0, 1.0) : 0.0;
    out.row(k) = (1.0 - f) * p.row(seg) + f * p.row(seg + 1);
  }
  return out;
}

}  // namespace

namespace {

ob::ScopedState<> toState(const ob::StateSpacePtr& space, const VecX& q) {
  ob::ScopedState<> st(space);
  for (int i = 0; i < q.size(); ++i) st[static_cast<unsigned>(i)] = q[i];
  return st;
}

MatX toMat(const og::PathGeometric& g, int dof) {
  MatX m(static_cast<Eigen::Index>(g.getStateCount()), dof);
  for (std::size_t k = 0; k < g.getStateCount(); ++k) {
    const double* v = values(g.getState(k));
    for (int i = 0; i < dof; ++i) m(static_cast<Eigen::Index>(k), i) = v[i];
  }
  return m;
}

// The joint space within the limits, its sampler seeded per allocation, and the exact
// collision check at a quarter of the validation's step (the validation checks other points
// along the resampled segments, and near the start the hand passes the table closely).
ob::SpaceInformationPtr spaceInformation(const TaskContext& ctx, double check_step_rad,
                                         std::uint64_t seed) {
  const RobotModel& model = ctx.model();
  const int dof = model.dof();
  const VecX lo = model.lowerLimits(), hi = model.upperLimits();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dof));
  ob::RealVectorBounds bounds(static_cast<unsigned>(dof));
  for (int i = 0; i < dof; ++i) {
    bounds.setLow(static_cast<unsigned>(i), lo[i]);
    bounds.setHigh(static_cast<unsigned>(i), hi[i]);
  }
  space->setBounds(bounds);
  auto allocated = std::make_shared<int>(0);
  space->setStateSamplerAllocator([seed, allocated, lo, hi](const ob::StateSpace* s) {
    const std::string key = "sampler/" + std::to_string((*allocated)++);
    return std::make_shared<ProjectSampler>(s, deriveSeed(seed, key), lo, hi);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ExactValidity>(si, ctx));
  si->setStateValidityCheckingResolution(
      std::min(1.0, kCheckRefinement * check_step_rad / space->getMaximumExtent()));
  si->setup();
  return si;
}

// The planner on the problem, seeded; *max_iterations its iteration budget.
ob::PlannerPtr makePlanner(OmplPlanner planner, const ob::SpaceInformationPtr& si,
                           const ob::ProblemDefinitionPtr& pdef, const OmplOptions& options,
                           std::uint64_t seed, int* max_iterations) {
  ob::PlannerPtr p;
  *max_iterations = options.max_iterations;
  const auto configure = [&](auto rrt) {
    if (options.range_rad > 0) rrt->setRange(options.range_rad);
    rrt->setProblemDefinition(pdef);
    rrt->template setNearestNeighbors<ompl::NearestNeighborsLinear>();
    p = rrt;
  };
  if (planner == OmplPlanner::RrtConnect) {
    configure(std::make_shared<SeededRrtConnect>(si, seed32(seed, "planner")));
  } else {
    configure(std::make_shared<SeededRrtStar>(si, seed32(seed, "planner")));
    *max_iterations = options.rrtstar_iterations;
  }
  p->setup();
  return p;
}

// The found path simplified (when asked) and made n_points waypoints: interpolated when it has
// no more states, else resampled by length, every resampled segment checked. Fills out's
// trajectory, or its message when resampling cut into a collision.
void finishPath(og::PathGeometric& path, const ob::SpaceInformationPtr& si,
                const OmplOptions& options, int n_points, std::uint64_t seed, OmplPlanResult& out) {
  const int dof = static_cast<int>(si->getStateDimension());
  const auto t1 = Clock::now();
  if (options.simplify) {
    SeededSimplifier simplifier(si, seed32(seed, "simplifier"));
    simplifier.simplifyMax(path);
  }
  out.simplified_states = static_cast<int>(path.getStateCount());
  if (static_cast<int>(path.getStateCount()) <= n_points) {
    path.interpolate(static_cast<unsigned>(n_points));  // keeps every vertex
    out.trajectory = toMat(path, dof);
  } else {
    out.trajectory = resampleByLength(toMat(path, dof), n_points);
    const ob::StateSpacePtr& space = si->getStateSpace();
    for (Eigen::Index k = 0; k + 1 < out.trajectory.rows(); ++k) {
      const ob::ScopedState<> a = toState(space, out.trajectory.row(k).transpose());
      const ob::ScopedState<> b = toState(space, out.trajectory.row(k + 1).transpose());
      if (!si->checkMotion(a.get(), b.get())) {
        out.message = "resampling the simplified path (" + std::to_string(out.simplified_states) +
                      " states) to " + std::to_string(n_points) + " waypoints cut into a collision";
        out.trajectory = MatX();
        break;
      }
    }
  }
  out.simplify_s = since(t1);
}

}  // namespace

OmplPlanResult planOmpl(const TaskContext& ctx, const std::vector<VecX>& starts, const VecX& goal,
                        OmplPlanner planner, const OmplOptions& options, int n_points,
                        double check_step_rad, double time_limit_s, std::uint64_t seed) {
  quietOmpl();
  OmplPlanResult out;
  const RobotModel& model = ctx.model();
  if (!model.lowerLimits().allFinite() || !model.upperLimits().allFinite())
    throw InputError("OMPL baselines: every joint needs finite limits");
  if (starts.empty()) throw InputError("OMPL baselines: no start state");
  if (n_points < 2) throw InputError("OMPL baselines: n_points must be >= 2");
  const ob::SpaceInformationPtr si = spaceInformation(ctx, check_step_rad, seed);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  for (const VecX& q : starts) pdef->addStartState(toState(si->getStateSpace(), q));
  pdef->setGoalState(toState(si->getStateSpace(), goal));
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  int max_iterations = 0;
  const ob::PlannerPtr p = makePlanner(planner, si, pdef, options, seed, &max_iterations);

  const double limit = std::min(options.time_limit_s, time_limit_s);
  const auto t0 = Clock::now();
  bool timed_out = false;
  int calls = 0;
  const ob::PlannerTerminationCondition ptc([&] {
    if (++calls > max_iterations) return true;
    if (since(t0) > limit) timed_out = true;
    return timed_out;
  });
  const ob::PlannerStatus status = p->solve(ptc);
  out.plan_s = since(t0);
  out.iterations = std::min(calls, max_iterations);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
    out.timeout = timed_out;
    out.invalid_start = status == ob::PlannerStatus::INVALID_START;
    out.message = std::string(planner == OmplPlanner::RrtConnect ? "RRT-Connect" : "RRT*") +
                  " found no path (" + status.asString() + ") in " +
                  std::to_string(out.iterations) + " iterations" +
                  (timed_out ? " (time limit " + formatNumber(limit) + " s)" : "");
    return out;
  }
  og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
  out.raw_states = static_cast<int>(path.getStateCount());
  finishPath(path, si, options, n_points, seed, out);
  if (out.trajectory.rows() == 0) return out;
  // The path's first state is one of the starts, copied exactly.
  for (std::size_t i = 0; i < starts.size() && out.start_index < 0; ++i)
    if (out.trajectory.row(0).transpose() == starts[i]) out.start_index = static_cast<int>(i);
  if (out.start_index < 0) {
    out.message = "the path does not begin at a start state";
    out.trajectory = MatX();
    return out;
  }
  out.found = true;
  return out;
}

}  // namespace pgb::bench
