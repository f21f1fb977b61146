// Kinematics micro-benchmarks on the WAM chain (the test URDF written from DH).
#include <benchmark/benchmark.h>

#include "../robot/test_urdfs.h"
#include "core/rng.h"
#include "robot/spheres.h"

namespace pgb {
namespace {

// FK plus every body sphere's world position and 3 x 7 Jacobian: what CHOMP needs
// per waypoint.
void BM_FkSpheresJacobians(benchmark::State& state) {
  const RobotModel model =
      RobotModel::fromUrdfString(testing::dhArmUrdf(testing::wamDh()), "mount", "flange");
  KinematicsData data(model);
  const auto spheres = generateBodySpheres(model, SphereOptions{});
  std::vector<Vec3> centers;
  std::vector<Eigen::Matrix3Xd> jac(spheres.size(), Eigen::Matrix3Xd(3, model.dof()));
  Rng rng(1);
  VecX q(model.dof());
  for (int i = 0; i < model.dof(); ++i) q[i] = rng.uniform(-1, 1);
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

}  // namespace
}  // namespace pgb
