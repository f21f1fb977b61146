// The bundled scenes whose clutter comes from included world files (scenes/examples/): a
// MoveIt .scene file placed by an offset, and a MotionBenchMaker-style planning scene with
// objects in frames of the robot. Both must load to the primitives of the inline scene they
// were written from, scenes/book_08.yaml, and their seed files must fit them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/mesh.h"
#include "core/rng.h"
#include "scene/loader.h"
#include "tasks/context.h"
#include "tasks/seeds.h"

namespace pgb {
namespace {

const std::string kScenes = std::string(PGB_SOURCE_DIR) + "/scenes/";

const CollisionObject* find(const Scene& s, const std::string& id) {
  for (const auto& c : s.world) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

void expectSameScene(const Scene& inline_scene, const Scene& s) {
  EXPECT_EQ(s.robot.urdf, inline_scene.robot.urdf);
  EXPECT_EQ(s.support.id, inline_scene.support.id);
  EXPECT_NEAR(s.support.top_z, inline_scene.support.top_z, 1e-12);
  EXPECT_EQ(s.constraint.size(), inline_scene.constraint.size());
  ASSERT_EQ(s.world.size(), inline_scene.world.size());
  for (const CollisionObject& want : inline_scene.world) {
    const CollisionObject* got = find(s, want.id);
    ASSERT_NE(got, nullptr) << want.id;
    ASSERT_EQ(got->shapes.size(), want.shapes.size()) << want.id;
    for (std::size_t i = 0; i < want.shapes.size(); ++i) {
      const Shape& a = got->shapes[i];
      const Shape& b = want.shapes[i];
      EXPECT_EQ(a.type, b.type) << want.id;
      EXPECT_NEAR((a.box_size - b.box_size).norm(), 0.0, 1e-12) << want.id;
      EXPECT_NEAR(a.radius, b.radius, 1e-12) << want.id;
      EXPECT_NEAR(a.height, b.height, 1e-12) << want.id;
      EXPECT_NEAR((a.pose.translation() - b.pose.translation()).norm(), 0.0, 1e-9) << want.id;
      EXPECT_NEAR((a.pose.linear() - b.pose.linear()).norm(), 0.0, 1e-9) << want.id;
    }
  }
}

TEST(IncludedWorlds, MoveItSceneFileLoadsToTheInlineScene) {
  const Scene inline_scene = loadScene(kScenes + "book_08.yaml");
  const Scene s = loadScene(kScenes + "examples/book_08_moveit.yaml");
  EXPECT_EQ(s.name, "book_08_moveit");
  expectSameScene(inline_scene, s);
  // The included objects come first, then the scene's own.
  EXPECT_EQ(s.world.front().id, "box_0");
  EXPECT_EQ(s.world.back().id, "shelf");
}

TEST(IncludedWorlds, MotionBenchMakerYamlLoadsToTheInlineScene) {
  const Scene inline_scene = loadScene(kScenes + "book_08.yaml");
  const Scene s = loadScene(kScenes + "examples/book_08_mbm.yaml");
  EXPECT_EQ(s.name, "book_08_mbm");
  expectSameScene(inline_scene, s);
}

// The clutter as triangle meshes: each object has the signed distance of book_08's primitive
// at points in and around it, the boxes' within the rounding of the file's vertices,
// the cylinders' within the 24-sided prism's sagitta r (1 - cos(pi/24)) too.
TEST(IncludedWorlds, MeshClutterHasTheDistancesOfTheInlinePrimitives) {
  const Scene inline_scene = loadScene(kScenes + "book_08.yaml");
  const Scene s = loadScene(kScenes + "examples/book_08_mesh.yaml");
  Rng rng(8);
  int meshes = 0;
  for (const CollisionObject& want : inline_scene.world) {
    const CollisionObject* got = find(s, want.id);
    ASSERT_NE(got, nullptr) << want.id;
    ASSERT_EQ(got->shapes.size(), want.shapes.size()) << want.id;
    for (std::size_t k = 0; k < want.shapes.size(); ++k) {
      const Shape& a = want.shapes[k];
      const Shape& b = got->shapes[k];
      if (b.type != Shape::Type::Mesh) continue;
      ++meshes;
      EXPECT_TRUE(b.mesh->closed) << want.id;
      // The file's vertices have 6 decimals: 1e-6 m beside the prism's sagitta.
      const double tol =
          (a.type == Shape::Type::Cylinder ? a.radius * (1 - std::cos(M_PI / 24)) : 0.0) + 2e-6;
      const double reach = a.boundingRadius() + 0.05;
      for (int n = 0; n < 300; ++n) {
        const Vec3 p = a.pose * Vec3(rng.uniform(-reach, reach), rng.uniform(-reach, reach),
                                     rng.uniform(-reach, reach));
        EXPECT_NEAR(signedDistance(b, p), signedDistance(a, p), tol) << want.id;
      }
    }
  }
  EXPECT_EQ(meshes, 4);
}

TEST(IncludedWorlds, SeedFilesFitTheScenes) {
  for (const char* name : {"book_08_moveit", "book_08_mbm", "book_08_mesh"}) {
    const TaskContext ctx(loadScene(kScenes + "examples/" + name + ".yaml"), ContextOptions{});
    EXPECT_NO_THROW(loadSeeds(kScenes + "examples/seeds/" + name + ".yaml", ctx)) << name;
  }
}

}  // namespace
}  // namespace pgb
