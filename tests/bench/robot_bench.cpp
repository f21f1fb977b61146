// Kinematics micro-benchmarks on the WAM chain (the test URDF written from DH).
#include <benchmark/benchmark.h>

#include "../robot/test_urdfs.h"
#include "core/rng.h"
#include "robot/ik.h"
#include "robot/spheres.h"

namespace pgb {
namespace {

// The WAM chain of the kinematics tests.
RobotModel wamArm() {
  return RobotModel::fromUrdfString(testing::dhArmUrdf(testing::wamDh()), "mount", "flange");
}

// Joint angles uniform in [-1, 1) rad from Rng(seed).
VecX randomConfiguration(const RobotModel& model, std::uint64_t seed) {
  Rng rng(seed);
  VecX q(model.dof());
  for (int i = 0; i < model.dof(); ++i) q[i] = rng.uniform(-1, 1);
  return q;
}

// FK plus every body sphere's world position and 3 x 7 Jacobian: what CHOMP needs
// per waypoint.
void BM_FkSpheresJacobians(benchmark::State& state) {
  const RobotModel model = wamArm();
  KinematicsData data(model);
  const auto spheres = generateBodySpheres(model, SphereOptions{});
  std::vector<Vec3> centers;
  std::vector<Eigen::Matrix3Xd> jac(spheres.size(), Eigen::Matrix3Xd(3, model.dof()));
  VecX q = randomConfiguration(model, 1);
  for (auto _ : state) {
    q[0] += 1e-9;
    forwardKinematics(model, data, q);
    sphereCenters(data, spheres, centers);
    for (size_t s = 0; s < spheres.size(); ++s)
      pointJacobian(model, data, spheres[s].frame, centers[s], jac[s]);
    benchmark::DoNotOptimize(jac.back().data());
  }
  state.counters["spheres"] = static_cast<double>(spheres.size());
}
BENCHMARK(BM_FkSpheresJacobians);

void BM_ForwardKinematics(benchmark::State& state) {
  const RobotModel model = wamArm();
  KinematicsData data(model);
  VecX q = randomConfiguration(model, 1);
  for (auto _ : state) {
    q[0] += 1e-9;
    forwardKinematics(model, data, q);
    benchmark::DoNotOptimize(data.frames.back().data());
  }
}
BENCHMARK(BM_ForwardKinematics);

// One IK solve as the push-arm planner makes them: a 5-D target (roll free), seeded at a
// configuration near the answer (reached: state.range(0) = 1) or at one from which the
// descent fails (an out-of-reach target: every iteration runs, range 0).
void BM_SolveIk(benchmark::State& state) {
  const RobotModel model = wamArm();
  KinematicsData data(model);
  Rng rng(2);
  VecX q_goal(model.dof()), q_seed(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    q_goal[i] = rng.uniform(-1, 1);
    q_seed[i] = q_goal[i] + rng.uniform(-0.2, 0.2);
  }
  forwardKinematics(model, data, q_goal);
  Iso3 target = linkPose(model, data, model.tipLink());
  if (state.range(0) == 0) target.translation() *= 5.0;
  IkOptions opt;
  opt.restarts = 0;
  opt.free_axis = Vec3::UnitZ();
  Rng unused(0);
  int iterations_ok = 0;
  for (auto _ : state) {
    const IkResult r =
        solveIk(model, data, model.tipLink(), Iso3::Identity(), target, q_seed, opt, unused);
    iterations_ok += r.success;
    benchmark::DoNotOptimize(r.q.data());
  }
  state.counters["success"] = static_cast<double>(iterations_ok) / state.iterations();
}
BENCHMARK(BM_SolveIk)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace pgb
