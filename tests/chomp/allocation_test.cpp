// The per-waypoint work of a cost and gradient evaluation (kinematics, obstacle,
// self-collision and smoothness terms) must not allocate: every malloc of the process is
// counted.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "chomp_fixture.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Every heap allocation of the process is counted: Eigen takes its dynamic matrices from
// malloc directly (the platform's malloc is 16-byte aligned), the library's containers from
// operator new, which takes them from malloc. malloc, calloc, realloc and free are replaced by
// counting wrappers around glibc's own (glibc: "Replacing malloc"); the other allocation
// functions stay glibc's, whose blocks free() gives back to the same allocator. The
// sanitizers replace malloc themselves: there the tests are skipped (PGB_COUNTS_MALLOC 0).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define PGB_COUNTS_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || \
    __has_feature(thread_sanitizer)
#define PGB_COUNTS_MALLOC 0
#endif
#endif
#ifndef PGB_COUNTS_MALLOC
#define PGB_COUNTS_MALLOC 1
#endif

#if PGB_COUNTS_MALLOC
extern "C" {
void* __libc_malloc(std::size_t n);
void* __libc_calloc(std::size_t count, std::size_t n);
void* __libc_realloc(void* p, std::size_t n);
void __libc_free(void* p);

void* malloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t count, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, n);
}
void* realloc(void* p, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
}
#endif

namespace pgb {
namespace {

TEST(ChompWorkspace, CostAndGradientEvaluationDoesNotAllocate) {
  if (!PGB_COUNTS_MALLOC) GTEST_SKIP() << "the sanitizers replace malloc";
  const RobotModel model = testing::chompArm();
  const auto spheres = testing::armSpheres(model);
  const DistanceField sdf =
      testing::fieldOf({testing::boxObject("box", Vec3(0.3, 0.3, 0.3), Vec3(0.45, 0.0, 0.75))});
  ChompProblem p;
  p.model = &model;
  p.spheres = &spheres;
  p.sdf = &sdf;
  VecX a(7), b(7);
  a << 0.0, -0.2, 0.0, 0.3, 0.0, 0.2, 0.0;
  b << 0.0, 0.9, 0.3, 0.9, 0.2, 0.6, 0.1;
  p.goal = b;
  p.object = CarriedObject{Vec3(0.2, 0.15, 0.04), makePose(0, 0, 0.1), -1, {}};
  const ChompOptions o;
  ChompWorkspace ws(p, o);
  const MatX xi = testing::curvedTrajectory(a, b, o.n_points, 0.2);
  {  // the count sees an Eigen matrix and a container (else the test could not fail)
    const long start = g_allocations.load();
    MatX m(10, 10);
    std::vector<int> v(10);
    EXPECT_EQ(g_allocations.load() - start, 2);
  }
  ws.evaluate(xi, &ws.grad);
  const long before = g_allocations.load();
  const ChompCosts c = ws.evaluate(xi, &ws.grad);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(c.obstacle, 0.0);
}

// A whole iteration of constrained CHOMP (the start free on a level surface, the object
// carried): the search direction, the line search with its trial evaluations and the
// projection onto the surface (eqs. 11b-c) and into the joint limits.
TEST(ChompWorkspace, AConstrainedIterationDoesNotAllocate) {
  if (!PGB_COUNTS_MALLOC) GTEST_SKIP() << "the sanitizers replace malloc";
  const RobotModel model = testing::chompArm();
  const auto spheres = testing::armSpheres(model);
  const DistanceField sdf =
      testing::fieldOf({testing::boxObject("box", Vec3(0.3, 0.3, 0.3), Vec3(0.45, 0.0, 0.75))});
  VecX a(7), b(7);
  a << 0.3, 0.7, -0.2, 1.4, 0.1, 0.6, 0.2;
  b << -0.4, 0.2, 0.3, 0.8, -0.3, 0.4, -0.2;
  KinematicsData d(model);
  forwardKinematics(model, d, a);
  const Iso3 tip = linkPose(model, d, model.tipLink());
  Iso3 level = Iso3::Identity();
  level.translation() = tip.translation();
  StartConstraint constraint;
  constraint.grasp = tip.inverse() * level;
  constraint.frame = makePose(0, 0, tip.translation().z());
  constraint.select = {false, false, true, true, true, false};  // z, roll and pitch fixed
  ChompProblem p;
  p.model = &model;
  p.spheres = &spheres;
  p.sdf = &sdf;
  p.goal = b;
  p.constraint = constraint;
  p.object = CarriedObject{Vec3(0.2, 0.15, 0.04), constraint.grasp, -1, {}};
  const ChompOptions o;
  ChompWorkspace ws(p, o);
  MatX xi = testing::curvedTrajectory(a, b, o.n_points, 0.2);
  ChompCosts costs = prepareIterations(ws, xi);
  chompIteration(ws, xi, costs);  // the first iteration may size what it keeps
  const long before = g_allocations.load();
  const IterationOutcome out = chompIteration(ws, xi, costs);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(out.accepted);
  EXPECT_TRUE(std::isfinite(costs.total()));
}

}  // namespace
}  // namespace pgb
