#include "world/distance_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/meshes.h"
#include "core/error.h"
#include "core/mesh.h"
#include "core/rng.h"
#include "fcl_reference.h"

namespace pgb {
namespace {

// A table, a yawed box on it, a tilted cylinder, a sphere, and a box that
// overlaps the table (min over shapes inside a union).
std::vector<CollisionObject> multiPrimitiveScene() {
  std::vector<CollisionObject> w(3);
  w[0].id = "table";
  w[0].shapes.push_back(Shape::box(Vec3(1.0, 1.6, 0.74), makePose(0, 0, 0.37)));
  w[1].id = "clutter";
  w[1].shapes.push_back(Shape::box(Vec3(0.2, 0.1, 0.3), makePose(0.1, 0.2, 0.89, 0, 0, 0.6)));
  w[1].shapes.push_back(Shape::cylinder(0.05, 0.3, makePose(-0.2, -0.3, 0.9, 0.4, 0.3, 0)));
  w[1].shapes.push_back(Shape::sphere(0.08, makePose(0.3, -0.5, 0.82)));
  w[2].id = "overlap";
  w[2].shapes.push_back(Shape::box(Vec3(0.3, 0.3, 0.3), makePose(0.5, 0.8, 0.74, 0.2, 0, 0.3)));
  return w;
}

Vec3 randomPointIn(Rng& rng, const Eigen::AlignedBox3d& b) {
  return Vec3(b.min().x() + rng.uniform() * b.sizes().x(),
              b.min().y() + rng.uniform() * b.sizes().y(),
              b.min().z() + rng.uniform() * b.sizes().z());
}

double fclSceneDistance(const std::vector<CollisionObject>& w, const Vec3& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& o : w)
    for (const auto& s : o.shapes) d = std::min(d, testing::fclSignedDistance(s, p));
  return d;
}

// Exact gradient by central differences of the closed-form distance.
Vec3 exactGradient(const DistanceField& f, const Vec3& p) {
  Vec3 g;
  for (int a = 0; a < 3; ++a) {
    Vec3 e = Vec3::Zero();
    e[a] = 1e-6;
    g[a] = (f.exactDistance(p + e) - f.exactDistance(p - e)) / 2e-6;
  }
  return g;
}

// True when the exact gradient agrees at the 8 corners of a voxel-sized cube about
// p, i.e. no medial ridge (between two shapes or inside one) passes nearby.
bool smoothAround(const DistanceField& f, const Vec3& p) {
  const Vec3 g0 = exactGradient(f, p);
  for (int c = 0; c < 8; ++c) {
    const Vec3 off(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
    if (exactGradient(f, p + off * f.resolution()).dot(g0) <= 0.999) return false;
  }
  return true;
}

TEST(SdfOptions, DefaultsValidate) { EXPECT_NO_THROW(SdfOptions().validate()); }

TEST(SdfOptions, BadFieldsAreNamed) {
  auto message = [](const SdfOptions& o) {
    try {
      o.validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SdfOptions o;
  o.resolution_m = 0.001;
  EXPECT_NE(message(o).find("resolution_m"), std::string::npos) << message(o);
  o.resolution_m = std::nan("");
  EXPECT_NE(message(o).find("resolution_m"), std::string::npos);
  o = SdfOptions();
  o.padding_m = -0.1;
  EXPECT_NE(message(o).find("padding_m"), std::string::npos);
  o = SdfOptions();
  o.bounds =
      Eigen::AlignedBox3d(Vec3(0, 0, 0), Vec3(1, 1, std::numeric_limits<double>::infinity()));
  EXPECT_NE(message(o).find("bounds"), std::string::npos);
}

TEST(DistanceField, ReferenceAgreesWithCoreSignedDistance) {
  // Guards the reference itself: FCL and the closed forms agree inside and out.
  const auto w = multiPrimitiveScene();
  Rng rng(11);
  const Eigen::AlignedBox3d box(Vec3(-0.8, -1.1, -0.2), Vec3(0.8, 1.1, 1.3));
  for (int n = 0; n < 2000; ++n) {
    const Vec3 p = randomPointIn(rng, box);
    for (const auto& o : w)
      for (const auto& s : o.shapes)
        ASSERT_NEAR(testing::fclSignedDistance(s, p), signedDistance(s, p), 1e-6)
            << toString(s.type) << " at " << p.transpose();
  }
}

TEST(DistanceField, MatchesFclSignedDistanceWithinHalfVoxelDiagonal) {
  const auto w = multiPrimitiveScene();
  SdfOptions opt;
  opt.resolution_m = 0.02;
  const DistanceField f = DistanceField::build(w, opt);
  const double tol = 0.5 * std::sqrt(3.0) * opt.resolution_m;
  Rng rng(5);
  int inside = 0, near_surface = 0;
  double worst = 0.0;
  for (int n = 0; n < 3000; ++n) {
    // Half the points uniform in the grid, half close to the scene's clutter.
    const Vec3 p =
        n % 2 ? randomPointIn(rng, f.bounds())
              : randomPointIn(rng, Eigen::AlignedBox3d(Vec3(-0.6, -0.9, 0.6), Vec3(0.7, 1.0, 1.1)));
    const double ref = fclSceneDistance(w, p);
    const double err = std::abs(f.distance(p) - ref);
    worst = std::max(worst, err);
    ASSERT_LE(err, tol) << "at " << p.transpose() << " ref " << ref;
    inside += ref < 0;
    near_surface += std::abs(ref) < 0.05;
  }
  // The sample must exercise both signs and the region near surfaces.
  EXPECT_GT(inside, 300);
  EXPECT_GT(near_surface, 300);
  RecordProperty("worst_error_m", std::to_string(worst));
}

TEST(DistanceField, VoxelCentresAreExact) {
  const auto w = multiPrimitiveScene();
  const DistanceField f = DistanceField::build(w, SdfOptions());
  Rng rng(8);
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Vector3i v(rng.below(f.size().x()), rng.below(f.size().y()),
                            rng.below(f.size().z()));
    const Vec3 p = f.bounds().min() + v.cast<double>() * f.resolution();
    // Float storage: relative precision ~6e-8 of a few metres.
    ASSERT_NEAR(f.distance(p), f.exactDistance(p), 1e-6) << v.transpose();
  }
}

// A cluttered world (400 small boxes, spheres and cylinders): the build culls shapes over
// ever smaller regions of the grid, and every voxel must still hold the minimum over all of
// them (here 6000 voxels drawn at random, against a plain minimum over every shape).
TEST(DistanceField, VoxelsHoldTheMinimumOverEveryShapeInClutter) {
  Rng rng(23);
  std::vector<CollisionObject> w;
  for (int i = 0; i < 400; ++i) {
    const Iso3 pose = makePose(rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8), rng.uniform(0, 0.6),
                               rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-3, 3));
    const double a = rng.uniform(0.01, 0.08);
    Shape s = i % 3 == 0   ? Shape::box(Vec3(a, 2 * a, 0.5 * a), pose)
              : i % 3 == 1 ? Shape::sphere(a, pose)
                           : Shape::cylinder(a, 3 * a, pose);
    w.push_back({"s" + std::to_string(i), {s}});
  }
  SdfOptions o;
  o.resolution_m = 0.02;
  const DistanceField f = DistanceField::build(w, o);
  int inside = 0;
  for (int n = 0; n < 6000; ++n) {
    const Eigen::Vector3i v(rng.below(f.size().x()), rng.below(f.size().y()),
                            rng.below(f.size().z()));
    const Vec3 p = f.bounds().min() + v.cast<double>() * f.resolution();
    double plain = std::numeric_limits<double>::infinity();
    for (const auto& obj : w)
      for (const auto& s : obj.shapes) plain = std::min(plain, signedDistance(s, p));
    inside += plain < 0.0;
    // Float storage of the same minimum (the build's own shape distances may round
    // differently from signedDistance in the last bits).
    ASSERT_NEAR(f.distance(p), plain, 1e-6) << v.transpose();
  }
  EXPECT_GT(inside, 5);
}

// The field of two groups of shapes from their own fields on one grid: the same voxels, bit
// for bit, as building it from all the shapes; fields on different grids are refused.
TEST(DistanceField, MinimumOfTwoFieldsIsTheFieldOfAllTheirShapes) {
  const auto w = multiPrimitiveScene();
  ASSERT_GE(w.size(), 2u);
  const std::vector<CollisionObject> first(w.begin(), w.begin() + 1), rest(w.begin() + 1, w.end());
  SdfOptions grid;
  grid.bounds = DistanceField::gridBounds(w, SdfOptions());
  const DistanceField all = DistanceField::build(w, SdfOptions());
  ASSERT_EQ(all.bounds().min(), grid.bounds.min());
  ASSERT_EQ(all.bounds().max(), grid.bounds.max());
  const DistanceField merged =
      DistanceField::minimum(DistanceField::build(first, grid), DistanceField::build(rest, grid));
  ASSERT_EQ(merged.size(), all.size());
  for (int k = 0; k < all.size().z(); ++k)
    for (int j = 0; j < all.size().y(); ++j)
      for (int i = 0; i < all.size().x(); ++i) {
        const Vec3 p = all.bounds().min() + Vec3(i, j, k) * all.resolution();
        ASSERT_EQ(merged.distance(p), all.distance(p)) << i << " " << j << " " << k;
      }
  Rng rng(4);
  for (int n = 0; n < 200; ++n) {  // off the grid too: the exact path over both groups
    const Vec3 p = Vec3(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    ASSERT_EQ(merged.exactDistance(p), all.exactDistance(p)) << p.transpose();
  }
  EXPECT_THROW(DistanceField::minimum(all, DistanceField::build(first, SdfOptions())),
               std::logic_error);
}

TEST(DistanceField, GradientIsDerivativeOfInterpolant) {
  const auto w = multiPrimitiveScene();
  const DistanceField f = DistanceField::build(w, SdfOptions());
  const double h = 1e-6;
  Rng rng(3);
  int checked = 0;
  while (checked < 1000) {
    const Vec3 p = randomPointIn(rng, f.bounds());
    // Stay away from cell faces, where the interpolant's derivative jumps.
    const Vec3 g = (p - f.bounds().min()) / f.resolution();
    const Vec3 frac = g - g.array().floor().matrix();
    if ((frac.array() < 0.01).any() || (frac.array() > 0.99).any()) continue;
    Vec3 grad;
    f.distance(p, &grad);
    for (int a = 0; a < 3; ++a) {
      Vec3 e = Vec3::Zero();
      e[a] = h;
      const double fd = (f.distance(p + e) - f.distance(p - e)) / (2 * h);
      ASSERT_NEAR(grad[a], fd, 1e-5) << "axis " << a << " at " << p.transpose();
    }
    ++checked;
  }
}

TEST(DistanceField, GradientFollowsExactDirectionAwayFromSurfaces) {
  const auto w = multiPrimitiveScene();
  const DistanceField f = DistanceField::build(w, SdfOptions());
  Rng rng(4);
  int checked = 0;
  for (int n = 0; n < 200000 && checked < 1000; ++n) {
    const Vec3 p = randomPointIn(rng, f.bounds());
    if (f.exactDistance(p) < 3 * f.resolution()) continue;
    // Only where the exact field is smooth over the whole cell.
    if (!smoothAround(f, p)) continue;
    const Vec3 g0 = exactGradient(f, p);
    Vec3 grad;
    f.distance(p, &grad);
    ASSERT_GT(grad.normalized().dot(g0.normalized()), 0.99) << "at " << p.transpose();
    ASSERT_NEAR(grad.norm(), 1.0, 0.05) << "at " << p.transpose();
    ++checked;
  }
  EXPECT_EQ(checked, 1000);
}

TEST(DistanceField, FallbackIsContinuousAcrossTheGridBoundary) {
  const auto w = multiPrimitiveScene();
  const DistanceField f = DistanceField::build(w, SdfOptions());
  const double eps = 1e-9;
  int smooth_points = 0;
  Rng rng(6);
  for (int n = 0; n < 1000; ++n) {
    // A point on a random face of the grid, probed just inside and just outside.
    Vec3 p = randomPointIn(rng, f.bounds());
    const int axis = static_cast<int>(rng.below(3));
    const bool upper = rng.uniform() < 0.5;
    p[axis] = upper ? f.bounds().max()[axis] : f.bounds().min()[axis];
    Vec3 out = Vec3::Zero();
    out[axis] = upper ? 1.0 : -1.0;
    Vec3 g_in, g_out;
    const double in = f.distance(p - eps * out, &g_in);
    const double outside = f.distance(p + eps * out, &g_out);
    // The grid is exact at its voxel centres and at least the 0.3 m padding away
    // from surfaces, so the only jump is the interpolation error there. Where the
    // field is smooth that error is second order (~res^2 / distance); on a ridge
    // between two shapes it is first order, bounded by a quarter voxel.
    if (smoothAround(f, p)) {
      ASSERT_NEAR(in, outside, 0.02 * f.resolution()) << p.transpose();
      ASSERT_GT(g_in.normalized().dot(g_out.normalized()), 0.99) << p.transpose();
      ++smooth_points;
    } else {
      ASSERT_NEAR(in, outside, 0.25 * f.resolution()) << p.transpose();
    }
    EXPECT_EQ(outside, f.exactDistance(p + eps * out));
  }
  EXPECT_GT(smooth_points, 200);
  // Far outside the grid (below the table) the exact distance still answers.
  Vec3 g;
  EXPECT_NEAR(f.distance(Vec3(0.1, 0.2, -10), &g), 10.0, 1e-9);
  EXPECT_NEAR(g.z(), -1.0, 1e-6);
}

// The box culling of exactDistance() must leave the minimum exactly as the plain min over
// every shape's signed distance; the box bound must never exceed it; and distanceBelow()
// must answer as distance() wherever the distance is below its cutoff.
TEST(DistanceField, BoxCullingKeepsTheExactMinimum) {
  const auto w = multiPrimitiveScene();
  const DistanceField f = DistanceField::build(w, SdfOptions());
  Eigen::AlignedBox3d wide = f.bounds();
  wide.min().array() -= 1.0;
  wide.max().array() += 1.0;
  Rng rng(11);
  int outside = 0, cut = 0;
  for (int n = 0; n < 20000; ++n) {
    const Vec3 p = randomPointIn(rng, wide);
    double plain = std::numeric_limits<double>::infinity();
    for (const auto& o : w)
      for (const auto& s : o.shapes) plain = std::min(plain, signedDistance(s, p));
    const double exact = f.exactDistance(p);
    ASSERT_EQ(exact, plain) << p.transpose();
    ASSERT_LE(f.boxLowerBound(p), exact) << p.transpose();
    const double cutoff = 0.1 + 0.3 * rng.uniform();
    Vec3 g_full, g_below;
    const double full = f.distance(p, &g_full);
    const double below = f.distanceBelow(p, cutoff, &g_below);
    if (f.bounds().contains(p)) {
      ASSERT_EQ(below, full);
      ASSERT_EQ(g_below, g_full);
      continue;
    }
    ++outside;
    ASSERT_EQ(full, exact);
    if (below == full) {
      ASSERT_EQ(g_below, g_full);
    } else {
      ++cut;
      ASSERT_GE(below, cutoff) << p.transpose();
      ASSERT_LE(below, exact) << p.transpose();
      ASSERT_EQ(g_below, Vec3::Zero());
    }
  }
  EXPECT_GT(outside, 1000);
  EXPECT_GT(cut, 500);
}

TEST(DistanceField, EmptySceneIsFarEverywhere) {
  const DistanceField f = DistanceField::build({}, SdfOptions());
  Vec3 g;
  EXPECT_TRUE(std::isinf(f.distance(Vec3(0, 0, 0), &g)));
  EXPECT_EQ(g, Vec3::Zero());
}

// A mesh cube and a box of the same size and pose: the same field (the voxels hold exact
// distances either way, so the values agree to float rounding, far inside the voxel error),
// inside and outside, beside another object; and an open mesh is the shell of the
// documented thickness about its triangles.
TEST(DistanceField, AMeshCubeHasTheFieldOfABoxOfItsSize) {
  const Vec3 size(0.3, 0.2, 0.25);
  const Iso3 pose = makePose(0.1, -0.2, 0.9, 0.3, -0.2, 0.7);
  std::vector<CollisionObject> boxes = multiPrimitiveScene(), meshes = boxes;
  boxes.push_back({"cube", {Shape::box(size, pose)}});
  meshes.push_back({"cube", {Shape::fromMesh(test_meshes::cube(size), pose)}});
  const DistanceField fb = DistanceField::build(boxes, SdfOptions());
  const DistanceField fm = DistanceField::build(meshes, SdfOptions());
  ASSERT_EQ(fb.size(), fm.size());
  ASSERT_LT((fb.bounds().min() - fm.bounds().min()).norm(), 1e-12);
  Rng rng(31);
  int inside = 0;
  const Eigen::AlignedBox3d near(pose.translation() - Vec3::Constant(0.3),
                                 pose.translation() + Vec3::Constant(0.3));
  for (int n = 0; n < 4000; ++n) {
    const Vec3 p = randomPointIn(rng, n % 2 ? near : fb.bounds());
    Vec3 gb, gm;
    const double db = fb.distance(p, &gb), dm = fm.distance(p, &gm);
    ASSERT_NEAR(db, dm, 1e-6) << p.transpose();
    ASSERT_LT((gb - gm).norm(), 1e-4) << p.transpose();
    EXPECT_NEAR(fm.exactDistance(p), fb.exactDistance(p), 1e-9) << p.transpose();
    if (signedDistance(Shape::box(size, pose), p) < 0) ++inside;
  }
  EXPECT_GT(inside, 100);

  const auto closed = test_meshes::cube(size);
  std::vector<std::array<int, 3>> open(closed->triangles.begin(), closed->triangles.end() - 2);
  const Shape shell = Shape::fromMesh(TriangleMesh::make(closed->vertices, open), pose);
  const DistanceField fs = DistanceField::build({{"shell", {shell}}}, SdfOptions());
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Vector3i v(rng.below(fs.size().x()), rng.below(fs.size().y()),
                            rng.below(fs.size().z()));
    const Vec3 p = fs.bounds().min() + v.cast<double>() * fs.resolution();
    const double expected =
        unsignedDistance(*shell.mesh, pose.inverse() * p) - 0.5 * kOpenMeshThickness;
    ASSERT_NEAR(fs.distance(p), expected, 1e-6) << v.transpose();
  }
}

TEST(DistanceField, ExplicitBoundsAreCovered) {
  SdfOptions opt;
  opt.bounds = Eigen::AlignedBox3d(Vec3(-0.5, -0.5, 0.0), Vec3(0.5, 0.5, 1.0));
  const DistanceField f = DistanceField::build(multiPrimitiveScene(), opt);
  EXPECT_TRUE(f.bounds().contains(opt.bounds));
  EXPECT_LT((f.bounds().min() - opt.bounds.min()).norm(), 1e-12);
  EXPECT_EQ(f.size(), Eigen::Vector3i(51, 51, 51));
}

}  // namespace
}  // namespace pgb
