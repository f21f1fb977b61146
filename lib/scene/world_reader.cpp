// Sections world and support of a scene file, and the world files a scene includes.
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "core/input_file.h"
#include "core/rng.h"
#include "scene/loader_parts.h"
#include "scene/mesh_file.h"
#include "scene/moveit_scene.h"
#include "scene/octomap_data.h"
#include "scene/yaml_geometry.h"

namespace pgb {
namespace scene_detail {

namespace fs = std::filesystem;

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
    case Shape::Type::Mesh:
      break;  // not a primitive type (readShapeType)
  }
  return Shape();
}

// Where a world file's mesh resources are looked for: relative paths against the directory of
// the file that names them, package:// URIs on world.package_path.
struct MeshPaths {
  std::string base_dir;
  const std::vector<std::string>* package_path = nullptr;
  std::vector<std::uint64_t>* hashes = nullptr;  ///< stableHash of each mesh file read
};

// A vertex index of a triangle: a decimal integer in [0, vertices).
int readIndex(const YamlNode& n, std::size_t vertices) {
  const std::string what = "a vertex index in [0, " + std::to_string(vertices) + ")";
  if (!n.isScalar()) n.fail(what);
  const std::uint64_t v = n.unsignedInteger();
  if (v >= vertices) n.fail(what);
  return static_cast<int>(v);
}

// shape_msgs/Mesh: {vertices: [{x, y, z} | [x, y, z]], triangles: [{vertex_indices: [i, j, k]}
// | [i, j, k]]}, or robowflex's file form {resource: URI, dimensions: [sx, sy, sz]} (the scale,
// 1 when absent).
Shape readMesh(const YamlNode& n, const Iso3& pose, const MeshPaths& paths) {
  if (!n.isMap()) n.fail("a mesh {vertices, triangles} or {resource, dimensions}");
  if (n.has("resource")) {
    n.checkKeys({"resource", "dimensions"});
    const YamlNode r = n.get("resource");
    const std::string uri = r.isScalar() ? r.string() : "";
    if (uri.empty()) r.fail("a mesh file: a path, file:// or package:// URI");
    Vec3 scale = Vec3::Ones();
    if (auto d = n.find("dimensions")) {
      scale = readVec3(*d);
      if (!(scale.minCoeff() > 0.0)) d->fail("3 positive scale factors [sx, sy, sz]");
    }
    std::string why;
    const std::string file = resolveMeshResource(uri, paths.base_dir, *paths.package_path, &why);
    if (file.empty()) r.fail("a readable mesh file", why);
    try {
      std::uint64_t hash = 0;
      Shape s = Shape::fromMesh(readMeshFile(file, scale, &hash), pose);
      if (paths.hashes) paths.hashes->push_back(hash);
      return s;
    } catch (const InvalidMesh& e) {
      r.fail("a mesh file assimp reads with 1 or more triangles", file + ": " + e.what());
    } catch (const InputError& e) {
      r.fail("a readable mesh file", e.message());
    }
  }
  n.checkKeys({"vertices", "triangles"});
  const YamlNode vs = n.get("vertices", "a list of 3 or more vertices");
  if (!vs.isSequence() || vs.size() < 3) vs.fail("a list of 3 or more vertices [x, y, z]");
  std::vector<Vec3> vertices;
  vertices.reserve(vs.size());
  for (const YamlNode& v : vs.items()) vertices.push_back(readVec3(v));
  const YamlNode ts = n.get("triangles", "a list of 1 or more triangles");
  if (!ts.isSequence() || ts.size() == 0) {
    ts.fail("a list of 1 or more triangles {vertex_indices: [i, j, k]}");
  }
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(ts.size());
  for (const YamlNode& tri : ts.items()) {
    YamlNode idx = tri;
    if (tri.isMap()) {
      tri.checkKeys({"vertex_indices"});
      idx = tri.get("vertex_indices", "3 vertex indices [i, j, k]");
    }
    if (!idx.isSequence() || idx.size() != 3) idx.fail("3 vertex indices [i, j, k]");
    std::array<int, 3> t{};
    for (std::size_t c = 0; c < 3; ++c) t[c] = readIndex(idx.at(c), vertices.size());
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) idx.fail("3 distinct vertex indices");
    triangles.push_back(t);
  }
  try {
    return Shape::fromMesh(TriangleMesh::make(std::move(vertices), std::move(triangles)), pose);
  } catch (const InvalidMesh& e) {
    n.fail("a mesh", e.what());
  }
}

// header: {frame_id, seq, stamp}; seq and stamp (ROS 1 or ROS 2 form) carry no geometry.
// Returns world <- the header's frame.
Iso3 readHeader(const YamlNode& h, const FrameTable& frames) {
  if (!h.isMap()) h.fail("a map {frame_id}");
  h.checkKeys({"frame_id", "seq", "stamp"});
  if (auto s = h.find("seq")) s->unsignedInteger();
  if (auto st = h.find("stamp")) {
    if (!st->isMap()) st->fail("a time stamp {secs, nsecs} or {sec, nanosec}");
    st->checkKeys({"secs", "nsecs", "sec", "nanosec"});
    for (const std::string& k : st->keys()) st->get(k).unsignedInteger();
  }
  if (auto f = h.find("frame_id")) return frames.worldFrom(*f);
  return Iso3::Identity();
}

void checkOperation(const YamlNode& op) {
  const std::string v = op.isScalar() ? op.string() : "";
  const bool plain = op.tag() != "!";
  if (v != "add" && !(v == "0" && plain)) op.fail("add (or MoveIt's 0)");
}

// planes and their poses: accepted as empty lists only.
void checkNoneOf(const YamlNode& n, const std::string& what) {
  if (!n.isSequence() || n.size() != 0) {
    n.fail("no " + what + " (an empty list or no key)",
           what + " are not supported: obstacles are boxes, spheres, cylinders and meshes");
  }
}

// A list of shapes and the list of their poses beside it (primitives / primitive_poses,
// meshes / mesh_poses): the two of one length, or neither key.
std::optional<std::pair<YamlNode, YamlNode>> shapeLists(const YamlNode& n, const std::string& key,
                                                        const std::string& poses_key,
                                                        const std::string& one) {
  const auto shapes = n.find(key);
  const auto poses = n.find(poses_key);
  if (!shapes && !poses) return std::nullopt;
  if (!shapes) n.get(key, "a list of " + one + "s beside " + poses_key);
  if (!shapes->isSequence()) shapes->fail("a list of " + one + "s");
  const std::size_t k = shapes->size();
  if (!poses) n.get(poses_key, "a list of poses, one per " + one);
  if (!poses->isSequence() || poses->size() != k) {
    poses->fail("a list of " + std::to_string(k) + (k == 1 ? " pose" : " poses") + ", one per " +
                one);
  }
  return std::make_pair(*shapes, *poses);
}

// MoveIt's optional fields that carry no geometry: type (object_recognition_msgs/ObjectType)
// and the subframes.
void checkHarmlessFields(const YamlNode& n) {
  if (auto t = n.find("type")) {
    if (!t->isMap()) t->fail("an object type {key, db}");
    t->checkKeys({"key", "db"});
    for (const std::string& k : t->keys()) t->get(k).string();
  }
  const auto names = n.find("subframe_names");
  const auto poses = n.find("subframe_poses");
  std::size_t count = 0;
  if (names) {
    if (!names->isSequence()) names->fail("a list of subframe names");
    for (const YamlNode& name : names->items()) name.string();
    count = names->size();
  }
  if (poses) {
    if (!poses->isSequence() || poses->size() != count) {
      poses->fail("a list of " + std::to_string(count) + (count == 1 ? " pose" : " poses") +
                  ", one per subframe name");
    }
    for (const YamlNode& p : poses->items()) readPose(p);
  } else if (count > 0) {
    n.get("subframe_poses", "a list of poses, one per subframe name");
  }
}

// `placement`: world <- the frame the object's header names is placed in (an include's
// offset; identity otherwise).
CollisionObject readCollisionObject(const YamlNode& n, const FrameTable& frames,
                                    const Iso3& placement, const MeshPaths& paths) {
  if (!n.isMap()) n.fail("a collision object {id, primitives, primitive_poses, ...}");
  n.checkKeys({"id", "header", "operation", "pose", "type", "primitives", "primitive_poses",
               "meshes", "mesh_poses", "planes", "plane_poses", "subframe_names",
               "subframe_poses"});
  CollisionObject obj;
  const YamlNode id = n.get("id", "a string");
  obj.id = id.string();
  if (obj.id.empty()) id.fail("a non-empty id");
  Iso3 frame = Iso3::Identity();
  if (auto h = n.find("header")) frame = readHeader(*h, frames);
  if (auto op = n.find("operation")) checkOperation(*op);
  for (const char* k : {"planes", "plane_poses"}) {
    if (auto p = n.find(k)) checkNoneOf(*p, "planes");
  }
  checkHarmlessFields(n);
  Iso3 pose = Iso3::Identity();
  if (auto p = n.find("pose")) pose = readPose(*p);
  const auto prims = shapeLists(n, "primitives", "primitive_poses", "primitive");
  const auto meshes = shapeLists(n, "meshes", "mesh_poses", "mesh");
  const Iso3 object_pose = placement * frame * pose;
  if (prims) {
    for (std::size_t i = 0; i < prims->first.size(); ++i) {
      const Iso3 world_pose = object_pose * readPose(prims->second.at(i));
      obj.shapes.push_back(readPrimitive(prims->first.at(i), world_pose));
    }
  }
  if (meshes) {
    for (std::size_t i = 0; i < meshes->first.size(); ++i) {
      const Iso3 world_pose = object_pose * readPose(meshes->second.at(i));
      obj.shapes.push_back(readMesh(meshes->first.at(i), world_pose, paths));
    }
  }
  if (obj.shapes.empty()) {
    (prims    ? prims->first
     : meshes ? meshes->first
              : n)
        .fail("an object of 1 or more primitives or meshes");
  }
  return obj;
}

// The objects of world.collision_objects, each with where it came from for messages on
// ids used twice.
struct Read {
  CollisionObject object;
  std::string origin;               ///< key path, and the file for an included object
  std::optional<YamlNode> id_node;  ///< its id in a YAML file
};

// Ids are unique from `begin` on; the second use is refused at its id.
void checkUniqueIds(const std::vector<Read>& read, std::size_t begin) {
  std::map<std::string, std::string> first_use;  // id -> where its object came from
  for (std::size_t i = begin; i < read.size(); ++i) {
    auto [it, inserted] = first_use.emplace(read[i].object.id, read[i].origin);
    if (inserted) continue;
    const std::string note = "already the id of " + it->second;
    if (read[i].id_node) read[i].id_node->fail("a unique id", note);
    throw InputError("collision object id " + read[i].object.id + " used twice (" + note + ")");
  }
}

// Appends the list's objects, their ids unique among them; `origin_suffix` is added to their
// origins after that check, for messages on ids that clash with objects read later.
void readObjectList(const YamlNode& list, const FrameTable& frames, const Iso3& placement,
                    const MeshPaths& paths, const std::string& origin_suffix,
                    std::vector<Read>* out) {
  if (!list.isSequence()) list.fail("a list of collision objects");
  const std::size_t begin = out->size();
  for (const YamlNode& item : list.items()) {
    out->push_back(
        {readCollisionObject(item, frames, placement, paths), item.path(), item.get("id")});
  }
  checkUniqueIds(*out, begin);
  for (std::size_t i = begin; i < out->size(); ++i) (*out)[i].origin += origin_suffix;
}

// Top-level keys of a moveit_msgs/PlanningScene beside `world`; read, but not used (the
// robot, its state and the allowed collisions come from the scene file).
const std::vector<std::string> kPlanningSceneKeys = {"world",
                                                     "name",
                                                     "robot_model_name",
                                                     "robot_state",
                                                     "fixed_frame_transforms",
                                                     "allowed_collision_matrix",
                                                     "link_padding",
                                                     "link_scale",
                                                     "object_colors",
                                                     "is_diff"};

// world.octomap, an octomap_msgs/OctomapWithPose {header, origin, octomap: {header, binary, id,
// resolution, data}}: its occupied leaves, each a box of its edge, make one object "octomap"
// (none for empty data). The map is placed at world <- header's frame * origin.
void readOctomap(const YamlNode& n, const FrameTable& frames, const Iso3& placement,
                 const std::string& path, std::vector<Read>* out) {
  if (!n.isMap()) n.fail("an octomap with pose {header, origin, octomap}");
  n.checkKeys({"header", "origin", "octomap"});
  Iso3 frame = Iso3::Identity();
  if (auto h = n.find("header")) frame = readHeader(*h, frames);
  const Iso3 origin = n.find("origin") ? readPose(n.get("origin")) : Iso3::Identity();
  const YamlNode map = n.get("octomap", "an octomap {binary, id, resolution, data}");
  if (!map.isMap()) map.fail("an octomap {binary, id, resolution, data}");
  map.checkKeys({"header", "binary", "id", "resolution", "data"});
  if (auto h = map.find("header")) readHeader(*h, frames);  // the inner header: the same frame
  const auto data = map.find("data");
  if (!data || (data->isSequence() && data->size() == 0)) return;  // no map
  if (!data->isSequence()) data->fail("a list of bytes");
  const bool binary = map.getBool("binary", false);
  const std::string id = map.find("id") ? map.getString("id") : "OcTree";
  const YamlNode res = map.get("resolution", "the voxel edge (m)");
  const double resolution = res.number();
  if (!(resolution > 0.0)) res.fail("a positive voxel edge (m)");
  std::vector<std::uint8_t> bytes;
  bytes.reserve(data->size());
  for (const YamlNode& b : data->items()) {
    const int v = b.isScalar() ? b.integer() : 256;
    if (v < -128 || v > 255) b.fail("a byte (an integer in [-128, 255])");
    bytes.push_back(static_cast<std::uint8_t>(v & 0xff));
  }
  std::vector<OccupiedVoxel> voxels;
  try {
    voxels = readOctomapData(bytes, binary, id, resolution);
  } catch (const InvalidOctomap& e) {
    data->fail(std::string("an octree octomap reads (") + (binary ? "binary" : "full") +
                   ", resolution " + formatNumber(resolution) + ")",
               e.what());
  }
  if (voxels.empty()) return;
  CollisionObject obj;
  obj.id = "octomap";
  const Iso3 map_pose = placement * frame * origin;
  for (const OccupiedVoxel& v : voxels) {
    obj.shapes.push_back(
        Shape::box(Vec3::Constant(v.size), map_pose * Eigen::Translation3d(v.centre)));
  }
  out->push_back({std::move(obj), "world.octomap in " + path, std::nullopt});
}

void readIncludedYaml(const std::string& path, const FrameTable& frames, const Iso3& offset,
                      const std::vector<std::string>& package_path,
                      std::vector<std::uint64_t>* hashes, std::vector<Read>* out) {
  const YamlNode root = YamlNode::load(path);
  if (!root.isMap()) root.fail("a planning scene (a map with the key world)");
  root.checkKeys(kPlanningSceneKeys);
  if (auto rs = root.find("robot_state")) {
    if (rs->isMap()) {
      if (auto a = rs->find("attached_collision_objects")) {
        if (!a->isSequence() || a->size() != 0) {
          a->fail("no attached collision objects (an empty list or no key)",
                  "objects attached to the robot are not supported");
        }
      }
    }
  }
  const YamlNode world = root.get("world", "a map {collision_objects}");
  if (!world.isMap()) world.fail("a map {collision_objects}");
  world.checkKeys({"collision_objects", "octomap", "file"});
  if (auto f = world.find("file")) {
    f->fail("no file in an included world (includes do not nest)");
  }
  if (auto o = world.find("octomap")) readOctomap(*o, frames, offset, path, out);
  const MeshPaths paths{fs::path(path).parent_path().string(), &package_path, hashes};
  readObjectList(world.get("collision_objects", "a list of collision objects"), frames, offset,
                 paths, " in " + path, out);
}

void readIncludedScene(const std::string& path, const Iso3& offset, std::vector<Read>* out) {
  const MoveItScene scene = parseMoveItScene(readInputFile(path), path);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const MoveItSceneObject& o = scene.objects[i];
    CollisionObject obj;
    obj.id = o.id;
    for (Shape s : o.shapes) {
      s.pose = offset * s.pose;
      obj.shapes.push_back(s);
    }
    out->push_back(
        {obj,
         "collision_objects[" + std::to_string(i) + "] in " + path + ":" + std::to_string(o.line),
         std::nullopt});
  }
}

// world.file: a MotionBenchMaker-style YAML file (its world) or a MoveIt .scene file.
void readInclude(const YamlNode& file, const std::optional<YamlNode>& offset_node,
                 const WorldContext& context, const std::vector<std::string>& package_path,
                 std::vector<std::uint64_t>* hashes, std::vector<Read>* out) {
  const std::string what = "a readable .yaml, .yml or .scene file";
  const std::string name = file.isScalar() ? file.string() : "";
  if (name.empty()) file.fail("a path to a .yaml, .yml or .scene file");
  fs::path p = name;
  if (p.is_relative()) p = fs::path(context.base_dir) / p;
  const std::string path = p.lexically_normal().string();
  const std::string ext = p.extension().string();
  if (ext != ".yaml" && ext != ".yml" && ext != ".scene") {
    file.fail("a .yaml, .yml (a planning scene's world) or .scene (MoveIt's text format) file");
  }
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    file.fail(what, (fs::exists(p, ec) ? "not a regular file: " : "no such file: ") + path);
  }
  const Iso3 offset = offset_node ? readPose(*offset_node) : Iso3::Identity();
  try {
    if (ext == ".scene") {
      readIncludedScene(path, offset, out);
    } else {
      readIncludedYaml(path, *context.frames, offset, package_path, hashes, out);
    }
    // Both readers read the file through readInputFile(), which keeps the hash of its bytes.
    if (context.included_hash) *context.included_hash = inputFileHash(path).value_or(0);
  } catch (const InputError& e) {
    if (e.where().file != path) throw;
    throw InputError(e.where(),
                     e.message() + ", in the world included at " +
                         SourceLocation{file.file(), file.line(), file.column(), ""}.str());
  }
}

}  // namespace

std::vector<CollisionObject> readWorld(const YamlNode& world, const WorldContext& given) {
  if (!world.isMap()) world.fail("a map {collision_objects, file}");
  world.checkKeys({"collision_objects", "file", "offset", "frames", "package_path"});
  // world.package_path: directories (relative to the scene file) that hold the packages of
  // package:// mesh URIs, searched before ROS_PACKAGE_PATH.
  std::vector<std::string> package_path;
  if (auto pp = world.find("package_path")) {
    if (!pp->isSequence()) pp->fail("a list of directories");
    for (const YamlNode& d : pp->items()) {
      const std::string dir = d.isScalar() ? d.string() : "";
      if (dir.empty()) d.fail("a directory");
      fs::path p = dir;
      if (p.is_relative()) p = fs::path(given.base_dir) / p;
      std::error_code ec;
      if (!fs::is_directory(p, ec)) d.fail("a directory", "no directory " + p.string());
      package_path.push_back(p.lexically_normal().string());
    }
  }
  FrameTable frames = *given.frames;
  if (auto f = world.find("frames")) frames.setAliases(*f);
  WorldContext context = given;
  context.frames = &frames;
  std::vector<Read> read;
  const auto file = world.find("file");
  const auto offset = world.find("offset");
  if (offset && !file) {
    offset->fail("an offset only beside a file (it places the included objects)");
  }
  std::vector<std::uint64_t> mesh_hashes;
  if (file) readInclude(*file, offset, context, package_path, &mesh_hashes, &read);
  const auto list = world.find("collision_objects");
  if (list) {
    readObjectList(*list, *context.frames, Iso3::Identity(),
                   MeshPaths{given.base_dir, &package_path, &mesh_hashes}, "", &read);
  } else if (!file) {
    world.get("collision_objects", "a list of collision objects (or a file to include)");
  }
  checkUniqueIds(read, 0);  // the included objects are unique among themselves, and so are
                            // the scene's: a clash is at one of the scene's
  // The mesh files' bytes count as the world's: the included file's hash (0 without one) and
  // theirs, in the order read, hashed together.
  if (!mesh_hashes.empty() && given.included_hash) {
    std::string all = "pgb-world-meshes-v1\x1f" + std::to_string(*given.included_hash);
    for (std::uint64_t h : mesh_hashes) all += "\x1f" + std::to_string(h);
    *given.included_hash = stableHash(all);
  }
  std::vector<CollisionObject> out;
  for (Read& r : read) out.push_back(std::move(r.object));
  return out;
}

namespace {

// The support's box: the one shape of the object `n` names, a box (failing at n otherwise).
const Shape& supportBox(const YamlNode& n, const std::vector<CollisionObject>& world) {
  std::string ids;
  for (const auto& c : world) ids += (ids.empty() ? "" : ", ") + c.id;
  if (!n.isScalar()) n.fail("the id of a collision object");
  const std::string id = n.string();
  const CollisionObject* obj = nullptr;
  for (const auto& c : world) {
    if (c.id == id) obj = &c;
  }
  if (obj == nullptr) n.fail("the id of a collision object", "ids: " + ids);
  if (obj->shapes.size() != 1 || obj->shapes[0].type != Shape::Type::Box) {
    const std::string has = obj->shapes.size() == 1
                                ? std::string("a ") + toString(obj->shapes[0].type)
                                : std::to_string(obj->shapes.size()) + " primitives";
    n.fail("the id of a collision object made of one box", "it has " + has);
  }
  return obj->shapes[0];
}

// Whether R is a turn about z by a multiple of 90 degrees (within 1e-6 per entry).
bool quarterTurnAboutZ(const Mat3& R) {
  for (int k = 0; k < 4; ++k) {
    const Mat3 Rk = Eigen::AngleAxisd(k * M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
    if ((R - Rk).cwiseAbs().maxCoeff() <= 1e-6) return true;
  }
  return false;
}

}  // namespace

double supportYaw(const YamlNode& n, const std::vector<CollisionObject>& world) {
  const Mat3 R = supportBox(n, world).pose.linear();
  if ((R.col(2) - Vec3::UnitZ()).cwiseAbs().maxCoeff() > 1e-6) {
    const Vec3 rpy = rpyFromRotation(R);
    n.fail("the id of a box rotated only about z (its top face level)",
           "its roll, pitch, yaw are " + formatNumbers({rpy.x(), rpy.y(), rpy.z()}) + " rad");
  }
  double yaw = std::atan2(R(1, 0), R(0, 0));
  // The yaw modulo a quarter turn, in (-pi/4, pi/4]; 0 within the tolerance of the 90-degree
  // test, so that a support turned by a multiple of 90 degrees keeps the world frame.
  yaw -= (M_PI / 2) * std::round(yaw / (M_PI / 2));
  if (yaw <= -M_PI / 4) yaw += M_PI / 2;
  return quarterTurnAboutZ(R) ? 0.0 : yaw;
}

SupportSpec readSupport(const YamlNode& n, const std::vector<CollisionObject>& world) {
  const Shape& box = supportBox(n, world);
  const Mat3 R = box.pose.linear();
  if (!quarterTurnAboutZ(R)) {  // supportYaw() has turned the scene so that this holds
    const Vec3 rpy = rpyFromRotation(R);
    n.fail("the id of a box rotated only about z by a multiple of 90 degrees",
           "its roll, pitch, yaw are " + formatNumbers({rpy.x(), rpy.y(), rpy.z()}) + " rad");
  }
  SupportSpec s;
  s.id = n.string();
  const Vec3 half = R.cwiseAbs() * (0.5 * box.box_size);
  const Vec3 c = box.pose.translation();
  s.top_z = c.z() + half.z();
  s.min = c.head<2>() - half.head<2>();
  s.max = c.head<2>() + half.head<2>();
  return s;
}

}  // namespace scene_detail
}  // namespace pgb
