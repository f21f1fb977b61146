#include "scene/loader.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "core/input_file.h"
#include "core/rng.h"
#include "scene/loader_parts.h"
#include "scene/yaml_geometry.h"

namespace pgb {

namespace fs = std::filesystem;

UrdfChain urdfChain(const std::string& urdf_path, const std::string& base_link,
                    const std::string& tip_link) {
  UrdfChain out;
  std::error_code ec;
  if (!fs::is_regular_file(urdf_path, ec)) {
    out.status = UrdfChain::Status::Unreadable;
    out.message =
        (fs::exists(urdf_path, ec) ? "not a regular file: " : "no such file: ") + urdf_path;
    return out;
  }
  std::string xml;
  try {
    xml = readInputFile(urdf_path);  // a regular file within the size bound
  } catch (const InputError& e) {
    out.status = UrdfChain::Status::Unreadable;
    out.message = e.message();
    return out;
  }
  out.hash = stableHash(xml);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    model.reset();
  }
  if (!model) {
    out.status = UrdfChain::Status::Unreadable;
    out.message = "urdfdom could not parse " + urdf_path;
    return out;
  }
  for (const auto& kv : model->links_) out.links.push_back(kv.first);  // std::map: sorted
  if (!model->getLink(base_link)) {
    out.status = UrdfChain::Status::NoBaseLink;
    out.message = "no link \"" + base_link + "\" in " + fs::path(urdf_path).filename().string();
    return out;
  }
  urdf::LinkConstSharedPtr link = model->getLink(tip_link);
  if (!link) {
    out.status = UrdfChain::Status::NoTipLink;
    out.message = "no link \"" + tip_link + "\" in " + fs::path(urdf_path).filename().string();
    return out;
  }
  // Walk up from the tip until the base is reached.
  std::vector<std::string> joints;
  while (link && link->name != base_link) {
    const urdf::JointConstSharedPtr j = link->parent_joint;
    if (!j) break;
    switch (j->type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC:
        joints.push_back(j->name);
        break;
      case urdf::Joint::FIXED:
        break;
      default:
        out.status = UrdfChain::Status::UnsupportedJoint;
        out.message = "joint \"" + j->name + "\" is floating, planar or of unknown type";
        return out;
    }
    link = link->getParent();
  }
  if (!link || link->name != base_link) {
    out.status = UrdfChain::Status::TipNotBelowBase;
    out.message = "\"" + tip_link + "\" is not below \"" + base_link + "\"";
    return out;
  }
  std::reverse(joints.begin(), joints.end());
  out.joints = std::move(joints);
  return out;
}

std::vector<std::string> urdfChainJointNames(const std::string& urdf_path,
                                             const std::string& base_link,
                                             const std::string& tip_link) {
  UrdfChain c = urdfChain(urdf_path, base_link, tip_link);
  if (c.status != UrdfChain::Status::Ok)
    throw InputError(SourceLocation{urdf_path, 0, 0, ""}, c.message);
  return c.joints;
}

namespace {

std::string nonEmptyString(const YamlNode& n, const std::string& what) {
  const std::string s = n.string();
  if (s.empty()) n.fail(what);
  return s;
}

TaskType readTask(const YamlNode& n) {
  const std::string s = n.isScalar() ? n.string() : "";
  if (s == "book") return TaskType::Book;
  if (s == "drill") return TaskType::Drill;
  n.fail("one of book, drill");
}

VecX readConfiguration(const YamlNode& n, const UrdfChain& chain) {
  const std::size_t dof = chain.joints.size();
  if (!n.isSequence() || n.size() != dof) {
    n.fail("a list of " + std::to_string(dof) +
           " joint values (rad), one per movable joint from base_link to tip_link");
  }
  const std::vector<double> v = n.numbers();
  return Eigen::Map<const VecX>(v.data(), static_cast<Eigen::Index>(v.size()));
}

UrdfChain readRobot(const YamlNode& r, const std::string& base_dir, RobotSpec* robot) {
  if (!r.isMap()) r.fail("a map");
  r.checkKeys({"urdf", "base_pose", "base_link", "tip_link", "home", "push_tip_links"});
  const YamlNode urdf = r.get("urdf", "a path to a URDF file");
  fs::path p = nonEmptyString(urdf, "a path to a URDF file");
  if (p.is_relative()) p = fs::path(base_dir) / p;
  robot->urdf = fs::absolute(p).lexically_normal().string();
  if (auto bp = r.find("base_pose")) robot->base_pose = readPose(*bp);
  const YamlNode base = r.get("base_link", "a link name");
  const YamlNode tip = r.get("tip_link", "a link name");
  robot->base_link = nonEmptyString(base, "a link name");
  robot->tip_link = nonEmptyString(tip, "a link name");

  UrdfChain chain = urdfChain(robot->urdf, robot->base_link, robot->tip_link);
  switch (chain.status) {
    case UrdfChain::Status::Ok:
      break;
    case UrdfChain::Status::Unreadable:
      urdf.fail("a readable URDF file", chain.message);
    case UrdfChain::Status::NoBaseLink:
      base.fail("a link of the URDF", chain.message);
    case UrdfChain::Status::NoTipLink:
      tip.fail("a link of the URDF", chain.message);
    case UrdfChain::Status::TipNotBelowBase:
      tip.fail("a link below base_link", chain.message);
    case UrdfChain::Status::UnsupportedJoint:
      tip.fail("a chain of revolute, continuous, prismatic or fixed joints", chain.message);
  }
  // An arm needs a joint to move: a tip fixed to the base (its mount) has none.
  if (chain.joints.empty())
    tip.fail("a link with a movable joint between it and base_link " + robot->base_link,
             "0 movable joints");
  if (auto h = r.find("home")) robot->home = readConfiguration(*h, chain);
  if (auto pt = r.find("push_tip_links")) {
    if (!pt->isSequence() || pt->size() == 0) pt->fail("a list of link names");
    for (const YamlNode& n : pt->items()) {
      const std::string name = nonEmptyString(n, "a link name");
      const UrdfChain c = urdfChain(robot->urdf, robot->base_link, name);
      if (c.status != UrdfChain::Status::Ok) n.fail("a link below base_link", c.message);
      if (c.joints.empty())
        n.fail("a link with a movable joint between it and base_link " + robot->base_link,
               "0 movable joints");
      robot->push_tip_links.push_back(name);
    }
  }
  return chain;
}

std::vector<double> positiveNumbers(const YamlNode& n, std::size_t count) {
  const std::string what = std::to_string(count) + " positive numbers";
  if (!n.isSequence() || n.size() != count) n.fail(what);
  const std::vector<double> v = n.numbers();
  for (double x : v) {
    if (!(x > 0.0)) n.fail(what);
  }
  return v;
}

ObjectSpec readObject(const YamlNode& o) {
  if (!o.isMap()) o.fail("a map");
  o.checkKeys({"name", "size", "mass", "start", "grasp", "symmetry"});
  ObjectSpec obj;
  if (auto n = o.find("name")) obj.name = nonEmptyString(*n, "a non-empty name");
  const std::vector<double> size = positiveNumbers(o.get("size", "3 positive numbers"), 3);
  obj.size = Vec3(size[0], size[1], size[2]);
  const YamlNode mass = o.get("mass", "a positive number");
  obj.mass_kg = mass.number();
  if (!(obj.mass_kg > 0.0)) mass.fail("a positive number (kg)");
  const YamlNode start = o.get("start", "a map {x, y, theta}");
  if (!start.isMap()) start.fail("a map {x, y, theta}");
  start.checkKeys({"x", "y", "theta"});
  obj.start.x = start.getNumber("x");
  obj.start.y = start.getNumber("y");
  obj.start.theta = start.getNumber("theta", 0.0);
  obj.grasp = readPose(o.get("grasp", "a pose"));
  if (auto s = o.find("symmetry")) {
    const std::string v = s->isScalar() && s->tag() != "!" ? s->string() : "";
    if (v != "1" && v != "2" && v != "4") s->fail("1, 2 or 4");
    obj.symmetry = std::stoi(v);
  }
  return obj;
}

// `yaw`: the scene's frame's (Scene::frame); the bounds are in that frame.
void checkStartOnSupport(const YamlNode& start, const ObjectSpec& obj, const SupportSpec& sup,
                         double yaw) {
  const bool inside = obj.start.x >= sup.min.x() && obj.start.x <= sup.max.x() &&
                      obj.start.y >= sup.min.y() && obj.start.y <= sup.max.y();
  if (!inside) {
    const std::string frame =
        yaw == 0.0 ? "" : " in the support's frame, turned by " + formatNumber(yaw) + " rad";
    start.fail("a start on the top face of \"" + sup.id + "\" (x in [" + formatNumber(sup.min.x()) +
               ", " + formatNumber(sup.max.x()) + "], y in [" + formatNumber(sup.min.y()) + ", " +
               formatNumber(sup.max.y()) + "]" + frame + ")");
  }
}

GoalSpec readGoal(const YamlNode& g, const UrdfChain& chain) {
  if (!g.isMap()) g.fail("a map");
  g.checkKeys({"object_pose", "approach", "configuration"});
  GoalSpec goal;
  goal.object_pose = readPose(g.get("object_pose", "a pose"));
  if (auto a = g.find("approach")) {
    if (!a->isMap()) a->fail("a map {direction, distance}");
    a->checkKeys({"direction", "distance"});
    const YamlNode dir = a->get("direction", "3 numbers");
    const std::vector<double> d = dir.numbers(3);
    const Vec3 v(d[0], d[1], d[2]);
    if (!(v.norm() > 1e-9)) dir.fail("a non-zero direction");
    const YamlNode dist = a->get("distance", "a positive number (m)");
    const double m = dist.number();
    if (!(m > 0.0)) dist.fail("a positive number (m)");
    goal.approach = ApproachSpec{v.normalized(), m};
  }
  if (auto c = g.find("configuration")) goal.configuration = readConfiguration(*c, chain);
  return goal;
}

std::vector<std::pair<std::string, std::string>> readAllowedCollisions(const YamlNode& n,
                                                                       const Scene& s,
                                                                       const UrdfChain& chain) {
  std::set<std::string> names(chain.links.begin(), chain.links.end());
  names.insert(s.object.name);
  for (const auto& c : s.world) names.insert(c.id);
  if (!n.isSequence()) n.fail("a list of pairs [name, name]");
  // A pair given again adds nothing (the pairs are a set): kept once, in the first one's place.
  std::vector<std::pair<std::string, std::string>> out;
  std::set<std::pair<std::string, std::string>> seen;
  for (std::size_t k = 0; k < n.size(); ++k) {
    const YamlNode pair = n.at(k);
    if (!pair.isSequence() || pair.size() != 2) pair.fail("a pair [name, name]");
    std::string ab[2];
    for (std::size_t i = 0; i < 2; ++i) {
      const YamlNode e = pair.at(i);
      ab[i] = e.string();
      if (!names.count(ab[i])) {
        e.fail("the id of a collision object, the object's name or a robot link name");
      }
    }
    if (seen.emplace(ab[0], ab[1]).second) out.emplace_back(ab[0], ab[1]);
  }
  return out;
}

}  // namespace

Scene parseScene(std::string yaml, const std::string& file_for_messages,
                 const std::string& base_dir) {
  const std::uint64_t file_hash = stableHash(yaml);
  const YamlNode root = YamlNode::parse(std::move(yaml), file_for_messages);
  if (!root.isMap()) root.fail("a scene (a map of task, robot, world, ...)");
  root.checkKeys({"name", "task", "robot", "world", "support", "object", "goal", "constraint",
                  "allowed_collisions"});
  Scene s;
  s.file = file_for_messages;
  s.file_hash = file_hash;
  if (auto n = root.find("name")) {
    s.name = nonEmptyString(*n, "a non-empty name");
    // The name names files (seeds/<name>.yaml): no directories, nothing unprintable.
    for (const char c : s.name)
      if (c == '/' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        n->fail("a name without '/' or control characters (it names files: seeds/<name>.yaml)");
  } else {
    s.name = fs::path(file_for_messages).stem().string();
  }
  s.task = readTask(root.get("task", "one of book, drill"));
  const UrdfChain chain = readRobot(root.get("robot", "a map"), base_dir, &s.robot);
  s.urdf_hash = chain.hash;
  const scene_detail::FrameTable frames(s.robot);
  s.world = scene_detail::readWorld(root.get("world", "a map"), {base_dir, &frames, &s.world_hash});
  const YamlNode support = root.get("support", "a collision object id");
  const double yaw = scene_detail::supportYaw(support, s.world);
  const Iso3 from_world(Eigen::AngleAxisd(-yaw, Vec3::UnitZ()));
  if (yaw != 0.0) {
    // The scene in the support's frame (Scene::frame): every pose read in the world turned.
    s.frame = from_world.inverse();
    s.robot.base_pose = from_world * s.robot.base_pose;
    for (CollisionObject& o : s.world)
      for (Shape& sh : o.shapes) sh.pose = from_world * sh.pose;
  }
  s.support = scene_detail::readSupport(support, s.world);
  const YamlNode object = root.get("object", "a map");
  s.object = readObject(object);
  if (yaw != 0.0) {
    const Vec3 p = from_world * Vec3(s.object.start.x, s.object.start.y, 0.0);
    s.object.start = {p.x(), p.y(), wrapAngle(s.object.start.theta - yaw)};
  }
  checkStartOnSupport(object.get("start"), s.object, s.support, yaw);
  s.goal = readGoal(root.get("goal", "a map"), chain);
  if (yaw != 0.0) {
    s.goal.object_pose = from_world * s.goal.object_pose;
    if (s.goal.approach)
      s.goal.approach->direction = from_world.linear() * s.goal.approach->direction;
  }
  scene_detail::readConstraint(root.get("constraint", "a map"), s.support, s.object, s);
  if (auto a = root.find("allowed_collisions")) {
    s.allowed_collisions = readAllowedCollisions(*a, s, chain);
  }
  return s;
}

Scene loadScene(const std::string& path) {
  std::string text = readInputFile(path);
  const fs::path dir = fs::path(path).parent_path();
  return parseScene(std::move(text), path, dir.empty() ? std::string(".") : dir.string());
}

}  // namespace pgb
