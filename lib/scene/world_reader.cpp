// Sections world and support of a scene file.
#include <cmath>
#include <map>

#include "scene/loader_parts.h"
#include "scene/yaml_geometry.h"

namespace pgb {
namespace scene_detail {

namespace {

Shape::Type readShapeType(const YamlNode& n) {
  const std::string t = n.isScalar() && n.raw().Tag() != "!" ? n.string() : "";
  if (t == "box" || t == "1") return Shape::Type::Box;
  if (t == "sphere" || t == "2") return Shape::Type::Sphere;
  if (t == "cylinder" || t == "3") return Shape::Type::Cylinder;
  n.fail("one of box, sphere, cylinder (or MoveIt's 1, 2, 3)");
}

Shape readPrimitive(const YamlNode& n, const Iso3& pose) {
  if (!n.isMap()) n.fail("a primitive {type, dimensions}");
  n.checkKeys({"type", "dimensions"});
  const Shape::Type type = readShapeType(n.get("type", "one of box, sphere, cylinder"));
  const YamlNode dims = n.get("dimensions", "a list of positive numbers");
  std::size_t count = 3;
  std::string what = "3 positive numbers [x, y, z] for a box";
  if (type == Shape::Type::Sphere) {
    count = 1;
    what = "1 positive number [radius] for a sphere";
  } else if (type == Shape::Type::Cylinder) {
    count = 2;
    what = "2 positive numbers [height, radius] for a cylinder";
  }
  if (!dims.isSequence() || dims.size() != count) dims.fail(what);
  const std::vector<double> d = dims.numbers();
  for (double x : d) {
    if (!(x > 0.0)) dims.fail(what);
  }
  switch (type) {
    case Shape::Type::Box:
      return Shape::box(Vec3(d[0], d[1], d[2]), pose);
    case Shape::Type::Sphere:
      return Shape::sphere(d[0], pose);
    case Shape::Type::Cylinder:
      return Shape::cylinder(d[1], d[0], pose);
  }
  return Shape();
}

void checkHeader(const YamlNode& h) {
  if (!h.isMap()) h.fail("a map {frame_id}");
  h.checkKeys({"frame_id"});
  if (auto f = h.find("frame_id")) {
    const std::string id = f->isScalar() ? f->string() : "?";
    if (id != "world" && !id.empty()) f->fail("world or an empty frame_id");
  }
}

void checkOperation(const YamlNode& op) {
  const std::string v = op.isScalar() ? op.string() : "";
  const bool plain = op.tag() != "!";
  if (v != "add" && !(v == "0" && plain)) op.fail("add (or MoveIt's 0)");
}

CollisionObject readCollisionObject(const YamlNode& n) {
  if (!n.isMap()) n.fail("a collision object {id, primitives, primitive_poses, ...}");
  n.checkKeys({"id", "header", "operation", "pose", "primitives", "primitive_poses"});
  CollisionObject obj;
  const YamlNode id = n.get("id", "a string");
  obj.id = id.string();
  if (obj.id.empty()) id.fail("a non-empty id");
  if (auto h = n.find("header")) checkHeader(*h);
  if (auto op = n.find("operation")) checkOperation(*op);
  Iso3 pose = Iso3::Identity();
  if (auto p = n.find("pose")) pose = readPose(*p);
  const YamlNode prims = n.get("primitives", "a list of primitives");
  if (!prims.isSequence() || prims.size() == 0) prims.fail("a list of 1 or more primitives");
  const YamlNode poses = n.get("primitive_poses", "a list of poses");
  if (!poses.isSequence() || poses.size() != prims.size()) {
    const std::size_t k = prims.size();
    poses.fail("a list of " + std::to_string(k) + (k == 1 ? " pose" : " poses") +
               ", one per primitive");
  }
  for (std::size_t i = 0; i < prims.size(); ++i) {
    const Iso3 world_pose = pose * readPose(poses.at(i));
    obj.shapes.push_back(readPrimitive(prims.at(i), world_pose));
  }
  return obj;
}

}  // namespace

std::vector<CollisionObject> readWorld(const YamlNode& world) {
  if (!world.isMap()) world.fail("a map {collision_objects}");
  world.checkKeys({"collision_objects"});
  const YamlNode list = world.get("collision_objects", "a list of collision objects");
  if (!list.isSequence()) list.fail("a list of collision objects");
  std::vector<CollisionObject> out;
  std::map<std::string, std::string> first_use;  // id -> key path of its object
  for (const YamlNode& item : list.items()) {
    out.push_back(readCollisionObject(item));
    const std::string& id = out.back().id;
    auto [it, inserted] = first_use.emplace(id, item.path());
    if (!inserted) item.get("id").fail("a unique id", "already the id of " + it->second);
  }
  return out;
}

SupportSpec readSupport(const YamlNode& n, const std::vector<CollisionObject>& world) {
  std::string ids;
  for (const auto& c : world) ids += (ids.empty() ? "" : ", ") + c.id;
  if (!n.isScalar()) n.fail("the id of a collision object");
  SupportSpec s;
  s.id = n.string();
  const CollisionObject* obj = nullptr;
  for (const auto& c : world) {
    if (c.id == s.id) obj = &c;
  }
  if (obj == nullptr) n.fail("the id of a collision object", "ids: " + ids);
  if (obj->shapes.size() != 1 || obj->shapes[0].type != Shape::Type::Box) {
    const std::string has = obj->shapes.size() == 1
                                ? std::string("a ") + toString(obj->shapes[0].type)
                                : std::to_string(obj->shapes.size()) + " primitives";
    n.fail("the id of a collision object made of one box", "it has " + has);
  }
  const Shape& box = obj->shapes[0];
  const Mat3 R = box.pose.linear();
  bool aligned = false;
  for (int k = 0; k < 4 && !aligned; ++k) {
    const Mat3 Rz = Eigen::AngleAxisd(k * M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
    aligned = (R - Rz).cwiseAbs().maxCoeff() <= 1e-6;
  }
  if (!aligned) {
    const Vec3 rpy = rpyFromRotation(R);
    n.fail("the id of a box rotated only about z by a multiple of 90 degrees",
           "its roll, pitch, yaw are " + formatNumbers({rpy.x(), rpy.y(), rpy.z()}) + " rad");
  }
  const Vec3 half = R.cwiseAbs() * (0.5 * box.box_size);
  const Vec3 c = box.pose.translation();
  s.top_z = c.z() + half.z();
  s.min = c.head<2>() - half.head<2>();
  s.max = c.head<2>() + half.head<2>();
  return s;
}

}  // namespace scene_detail
}  // namespace pgb
