// Distance field and collision checker timings on a book-like scene: a table
// (1.0 x 1.6 x 0.74 m), a shelf of five boxes and four obstacles.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include "core/mesh.h"
#include "core/rng.h"
#include "world/collision_checker.h"
#include "world/distance_field.h"

namespace {

using pgb::CollisionObject;
using pgb::makePose;
using pgb::Shape;
using pgb::Vec3;

std::vector<CollisionObject> bookScene() {
  std::vector<CollisionObject> w;
  w.push_back({"table", {Shape::box(Vec3(1.0, 1.6, 0.74), makePose(0.9, 0, 0.37))}});
  // Shelf beside the table: two sides, back, bottom and top boards.
  CollisionObject shelf{"shelf", {}};
  shelf.shapes.push_back(Shape::box(Vec3(0.3, 0.02, 0.4), makePose(0.6, 1.0, 1.0)));
  shelf.shapes.push_back(Shape::box(Vec3(0.3, 0.02, 0.4), makePose(0.6, 1.5, 1.0)));
  shelf.shapes.push_back(Shape::box(Vec3(0.02, 0.5, 0.4), makePose(0.75, 1.25, 1.0)));
  shelf.shapes.push_back(Shape::box(Vec3(0.3, 0.5, 0.02), makePose(0.6, 1.25, 0.8)));
  shelf.shapes.push_back(Shape::box(Vec3(0.3, 0.5, 0.02), makePose(0.6, 1.25, 1.2)));
  w.push_back(shelf);
  w.push_back({"obstacle_0", {Shape::box(Vec3(0.1, 0.1, 0.25), makePose(0.7, -0.3, 0.865))}});
  w.push_back({"obstacle_1", {Shape::cylinder(0.04, 0.2, makePose(0.9, 0.2, 0.84))}});
  w.push_back(
      {"obstacle_2", {Shape::box(Vec3(0.15, 0.08, 0.2), makePose(1.1, -0.5, 0.84, 0, 0, 0.5))}});
  w.push_back({"obstacle_3", {Shape::sphere(0.06, makePose(0.6, 0.4, 0.8))}});
  return w;
}

void BM_SdfBuild(benchmark::State& state) {
  const auto w = bookScene();
  pgb::SdfOptions opt;
  opt.resolution_m = 0.02;
  for (auto _ : state) benchmark::DoNotOptimize(pgb::DistanceField::build(w, opt));
  const auto f = pgb::DistanceField::build(w, opt);
  state.counters["voxels"] = f.size().prod();
}
BENCHMARK(BM_SdfBuild)->Unit(benchmark::kMillisecond);

// A large world: state.range(0) boxes of 2-6 cm scattered over a 3 x 3 x 1.5 m region (a
// cluttered room's worth of small objects, as a large MoveIt .scene holds), at 2 cm.
void BM_SdfBuildClutter(benchmark::State& state) {
  pgb::Rng rng(5);
  std::vector<CollisionObject> w;
  for (int i = 0; i < state.range(0); ++i) {
    const double a = rng.uniform(0.02, 0.06);
    w.push_back(
        {"b" + std::to_string(i),
         {Shape::box(Vec3(a, a, a), makePose(rng.uniform(0, 3), rng.uniform(0, 3),
                                             rng.uniform(0, 1.5), 0, 0, rng.uniform(-3, 3)))}});
  }
  pgb::SdfOptions opt;
  opt.resolution_m = 0.02;
  for (auto _ : state) benchmark::DoNotOptimize(pgb::DistanceField::build(w, opt));
  state.counters["voxels"] = pgb::DistanceField::build(w, opt).size().prod();
}
BENCHMARK(BM_SdfBuildClutter)
    ->Name("BM_SdfBuild/boxes")
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// A closed mesh of about 100 000 triangles: a UV sphere of radius 0.3 m (224 rings of 224
// vertices between the poles), as a scanned object's mesh, at 2 cm.
void BM_SdfBuildMesh(benchmark::State& state) {
  const int n = 224;
  std::vector<Vec3> v = {Vec3(0, 0, 0.3), Vec3(0, 0, -0.3)};
  for (int k = 1; k < n; ++k)
    for (int j = 0; j < n; ++j) {
      const double th = M_PI * k / n, ph = 2 * M_PI * j / n;
      v.emplace_back(0.3 * std::sin(th) * std::cos(ph), 0.3 * std::sin(th) * std::sin(ph),
                     0.3 * std::cos(th));
    }
  const auto ring = [&](int k, int j) { return 2 + (k - 1) * n + (j % n); };
  std::vector<std::array<int, 3>> t;
  for (int j = 0; j < n; ++j) {
    t.push_back({0, ring(1, j), ring(1, j + 1)});
    t.push_back({1, ring(n - 1, j + 1), ring(n - 1, j)});
    for (int k = 1; k + 1 < n; ++k) {
      t.push_back({ring(k, j), ring(k + 1, j), ring(k + 1, j + 1)});
      t.push_back({ring(k, j), ring(k + 1, j + 1), ring(k, j + 1)});
    }
  }
  const std::vector<CollisionObject> w = {
      {"sphere", {Shape::fromMesh(pgb::TriangleMesh::make(v, t), makePose(1.5, 1.5, 0.75))}}};
  pgb::SdfOptions opt;
  opt.resolution_m = 0.02;
  for (auto _ : state) benchmark::DoNotOptimize(pgb::DistanceField::build(w, opt));
  state.counters["triangles"] = static_cast<double>(t.size());
  state.counters["voxels"] = pgb::DistanceField::build(w, opt).size().prod();
}
BENCHMARK(BM_SdfBuildMesh)->Name("BM_SdfBuild/mesh")->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_SdfLookup(benchmark::State& state) {
  const auto f = pgb::DistanceField::build(bookScene(), pgb::SdfOptions());
  pgb::Rng rng(1);
  std::vector<Vec3> points(4096);
  const auto& b = f.bounds();
  for (auto& p : points)
    p = b.min() + Vec3(rng.uniform(), rng.uniform(), rng.uniform()).cwiseProduct(b.sizes());
  size_t i = 0;
  Vec3 g;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.distance(points[i], &g));
    benchmark::DoNotOptimize(g);
    i = (i + 1) & (points.size() - 1);
  }
}
BENCHMARK(BM_SdfLookup);

// HERB's right WAM (scenes/robots/herb.urdf; torso, base and left arm static) in
// one collision-free configuration reaching over the book scene's table: the
// collision-only check visits every pair, as validation does for free trajectories.
void fclCheck(benchmark::State& state, bool distance) {
  auto model = pgb::RobotModel::fromUrdfFile(PGB_SOURCE_DIR "/scenes/robots/herb.urdf",
                                             "right_wam_base", "right_wam_flange");
  model.setBasePose(makePose(0.15, -0.22, 1.08));  // herb_base at the world origin
  const pgb::CollisionChecker checker(model, bookScene());
  pgb::KinematicsData data(model);
  pgb::VecX q(7);
  q << 0.0, 0.9, 0.0, 1.3, 0.0, 0.6, 0.0;
  const auto r = checker.check(q, data, true);
  state.counters["collision"] = r.collision;
  state.counters["clearance_m"] = r.min_clearance_m;
  for (auto _ : state) benchmark::DoNotOptimize(checker.check(q, data, distance));
}
void BM_FclCheck(benchmark::State& state) { fclCheck(state, false); }
void BM_FclCheckDistance(benchmark::State& state) { fclCheck(state, true); }
BENCHMARK(BM_FclCheck)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FclCheckDistance)->Unit(benchmark::kMicrosecond);

}  // namespace
