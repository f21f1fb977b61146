// The per-waypoint work (kinematics, obstacle, self-collision and smoothness terms) must not
// allocate: counted with a replaced global operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "chomp_fixture.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Every form of new and delete that malloc / free back is replaced, so that no memory from
// one allocator is given back to another (the library's std::stable_sort, for one, takes
// its buffer with the nothrow form). The over-aligned forms are left as they are, in pairs.
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace pgb {
namespace {

TEST(ChompWorkspace, CostAndGradientEvaluationDoesNotAllocate) {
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
  ws.evaluate(xi, &ws.grad);
  const long before = g_allocations.load();
  const ChompCosts c = ws.evaluate(xi, &ws.grad);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(c.obstacle, 0.0);
}

}  // namespace
}  // namespace pgb
