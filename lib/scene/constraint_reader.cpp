// Section constraint of a scene file: the start-constraint surface (eqs. 10-11, 13).
#include <algorithm>
#include <cmath>

#include "scene/loader_parts.h"
#include "scene/yaml_geometry.h"

namespace pgb {
namespace scene_detail {

namespace {

constexpr double kEdgeTolerance = 0.01;  // m, how far an edge may lie off the top face's side

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

std::string range(double lo, double hi) {
  return "[" + formatNumber(lo) + ", " + formatNumber(hi) + "]";
}

// The edge from `from` to `to` (the support on its right), the object overhanging it by
// `overhang`, spine outward; the object's centre free along it, the whole object on it.
ConstraintSurface edgeSurface(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                              double overhang, const ObjectSpec& obj, double height,
                              const std::string& name) {
  const double length = (to - from).norm();
  const Vec3 ex = Vec3(to.x() - from.x(), to.y() - from.y(), 0.0) / length;
  const Vec3 ez = Vec3::UnitZ();
  const Vec3 ey = ez.cross(ex);
  ConstraintSurface c;
  c.name = name;
  c.frame.linear().col(0) = ex;
  c.frame.linear().col(1) = ey;
  c.frame.linear().col(2) = ez;
  c.frame.translation() = Vec3(from.x(), from.y(), height) + ey * (overhang - 0.5 * obj.size.y());
  c.select = {false, true, true, true, true, true};
  c.free_min = Vec3(0.5 * obj.size.x(), 0.0, 0.0);
  c.free_max = Vec3(length - 0.5 * obj.size.x(), 0.0, 0.0);
  return c;
}

double readOverhang(const YamlNode& node, const ObjectSpec& obj) {
  const double overhang = node.number();
  const double half_y = 0.5 * obj.size.y();
  if (!(overhang > 0.0 && overhang < half_y)) {
    node.fail("an overhang in (0, object.size.y / 2 = " + formatNumber(half_y) + ") m");
  }
  return overhang;
}

// The sides of the top face, by name, each from one corner to the next with the support
// on its right.
constexpr const char* kSideNames[4] = {"x_min", "x_max", "y_min", "y_max"};

void sideEnds(const SupportSpec& sup, int side, Eigen::Vector2d& from, Eigen::Vector2d& to) {
  const Eigen::Vector2d lo = sup.min, hi = sup.max;
  switch (side) {
    case 0:
      from = {lo.x(), lo.y()}, to = {lo.x(), hi.y()};
      break;  // outward -x
    case 1:
      from = {hi.x(), hi.y()}, to = {hi.x(), lo.y()};
      break;  // outward +x
    case 2:
      from = {hi.x(), lo.y()}, to = {lo.x(), lo.y()};
      break;  // outward -y
    default:
      from = {lo.x(), hi.y()}, to = {hi.x(), hi.y()};
      break;  // outward +y
  }
}

ComputedSurfaceSpec readSides(const YamlNode& n, const SupportSpec& sup, const ObjectSpec& obj,
                              double height) {
  ComputedSurfaceSpec spec;
  const double overhang = readOverhang(n.get("overhang", "a number (m)"), obj);
  std::vector<int> sides = {0, 1, 2, 3};
  if (auto list = n.find("sides")) {
    const std::string expected = "a list of distinct sides among x_min, x_max, y_min, y_max";
    if (!list->isSequence() || list->size() == 0) list->fail(expected);
    sides.clear();
    for (std::size_t i = 0; i < list->size(); ++i) {
      const YamlNode item = list->at(i);
      const std::string name = item.isScalar() ? item.string() : "";
      const auto* it = std::find(std::begin(kSideNames), std::end(kSideNames), name);
      const int side = static_cast<int>(it - std::begin(kSideNames));
      if (it == std::end(kSideNames) || std::count(sides.begin(), sides.end(), side))
        item.fail(expected);
      sides.push_back(side);
    }
  }
  if (auto step = n.find("step")) {
    spec.step_m = step->number();
    if (!(spec.step_m >= 0.001 && spec.step_m <= 0.1)) step->fail("a step in [0.001, 0.1] m");
  }
  if (auto kind = n.find("surface")) {
    const auto k = kind->isScalar() ? surfaceKindFromString(kind->string()) : std::nullopt;
    if (!k) kind->fail("graspable or reachable");
    spec.kind = *k;
  }
  if (auto attempts = n.find("ik_attempts")) {
    spec.ik_attempts = attempts->integer();
    if (spec.ik_attempts < 1 || spec.ik_attempts > 1000) attempts->fail("an integer in [1, 1000]");
  }
  if (auto attempts = n.find("gap_ik_attempts")) {
    spec.gap_ik_attempts = attempts->integer();
    if (spec.gap_ik_attempts < 0 || spec.gap_ik_attempts > 10000)
      attempts->fail("an integer in [0, 10000]");
  }
  for (int side : sides) {
    Eigen::Vector2d from, to;
    sideEnds(sup, side, from, to);
    if ((to - from).norm() < obj.size.x()) continue;  // the object does not fit along it
    spec.sides.push_back(edgeSurface(from, to, overhang, obj, height, kSideNames[side]));
  }
  if (spec.sides.empty()) {
    n.fail("a side at least as long as object.size.x = " + formatNumber(obj.size.x()) + " m");
  }
  return spec;
}

// `frame_from_world`: the scene's frame <- the world (Scene::frame), in which the support is
// axis-aligned; from and to are world points.
ConstraintSurface readEdge(const YamlNode& e, const SupportSpec& sup, const ObjectSpec& obj,
                           double height, std::size_t index, const Iso3& frame_from_world) {
  if (!e.isMap()) e.fail("an edge {from: [x, y], to: [x, y], overhang}");
  e.checkKeys({"from", "to", "overhang"});
  const auto in_frame = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d((frame_from_world * Vec3(p.x(), p.y(), 0.0)).head<2>());
  };
  const Eigen::Vector2d from = in_frame(readVec2(e.get("from", "a 2-vector [x, y]")));
  const Eigen::Vector2d to = in_frame(readVec2(e.get("to", "a 2-vector [x, y]")));
  const double overhang = readOverhang(e.get("overhang", "a number (m)"), obj);
  const double length = (to - from).norm();
  if (!(length > 1e-9)) e.fail("an edge whose from and to differ");
  if (length < obj.size.x()) {
    e.fail("an edge at least as long as object.size.x = " + formatNumber(obj.size.x()) + " m",
           "length " + formatNumber(length) + " m");
  }
  // The four sides of the top face, each with its inward normal.
  const Eigen::Vector2d lo = sup.min, hi = sup.max;
  const Eigen::Vector2d corners[4] = {
      {lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}};
  const Eigen::Vector2d inward[4] = {{0, 1}, {-1, 0}, {0, -1}, {1, 0}};
  int side = -1;
  for (int k = 0; k < 4 && side < 0; ++k) {
    const Eigen::Vector2d& a = corners[k];
    const Eigen::Vector2d& b = corners[(k + 1) % 4];
    if (distanceToSegment(from, a, b) <= kEdgeTolerance &&
        distanceToSegment(to, a, b) <= kEdgeTolerance) {
      side = k;
    }
  }
  if (side < 0) {
    std::string turned;
    if (!frame_from_world.isApprox(Iso3::Identity())) {
      // The bounds are in the support's frame; the corners in the world's, as the file gives.
      const Mat3 R = frame_from_world.linear();
      turned = " in the support's frame, turned by " + formatNumber(std::atan2(-R(1, 0), R(0, 0))) +
               " rad; its corners in the world:";
      const Iso3 world_from_frame = frame_from_world.inverse();
      for (const Eigen::Vector2d& c : corners) {
        const Vec3 w = world_from_frame * Vec3(c.x(), c.y(), 0.0);
        turned += " " + formatNumbers({w.x(), w.y()});
      }
    }
    e.fail("an edge along a side of the top face of \"" + sup.id + "\" (within " +
           formatNumber(kEdgeTolerance) + " m; x in " + range(lo.x(), hi.x()) + ", y in " +
           range(lo.y(), hi.y()) + turned + ")");
  }
  const Eigen::Vector2d dir = (to - from) / length;
  if (Eigen::Vector2d(-dir.y(), dir.x()).dot(inward[side]) >= 0.0) {
    e.fail("an edge with the support on its right (-y into the support)",
           "the support lies on its left: swap from and to");
  }
  return edgeSurface(from, to, overhang, obj, height, "edge_" + std::to_string(index));
}

}  // namespace

void readConstraint(const YamlNode& n, const SupportSpec& sup, const ObjectSpec& obj,
                    Scene& scene) {
  if (!n.isMap()) n.fail("a map {type, clearance, edges | sides}");
  n.checkKeys({"type", "clearance", "edges", "margin", "sides", "overhang", "step", "ik_attempts",
               "gap_ik_attempts", "surface"});
  const YamlNode type = n.get("type", "one of edge, plane");
  const std::string t = type.isScalar() ? type.string() : "";
  if (t != "edge" && t != "plane") type.fail("one of edge, plane");
  double clearance = 0.001;
  if (auto cl = n.find("clearance")) {
    clearance = cl->number();
    if (!(clearance >= 0.0)) cl->fail("a non-negative number (m)");
  }
  const double height = sup.top_z + 0.5 * obj.size.z() + clearance;
  if (t == "plane") {
    for (const char* key :
         {"edges", "sides", "overhang", "step", "ik_attempts", "gap_ik_attempts", "surface"})
      if (auto k = n.find(key)) {
        const bool plural = std::string(key) == "edges" || std::string(key) == "sides";
        k->fail(std::string("no ") + key + (plural ? " (they belong" : " (it belongs") +
                " to type edge)");
      }
    ConstraintSurface c;
    c.name = "plane";
    const Eigen::Vector2d centre = 0.5 * (sup.min + sup.max);
    Eigen::Vector2d half = 0.5 * (sup.max - sup.min);
    if (auto m = n.find("margin")) {
      const double margin = m->number();
      if (!(margin >= 0.0 && margin < half.minCoeff()))
        m->fail("a number in [0, " + formatNumber(half.minCoeff()) +
                ") (m, less than half the top face)");
      half -= Eigen::Vector2d::Constant(margin);
    }
    c.frame.translation() = Vec3(centre.x(), centre.y(), height);
    c.select = {false, false, true, true, true, false};
    c.free_min = Vec3(-half.x(), -half.y(), -M_PI);
    c.free_max = Vec3(half.x(), half.y(), M_PI);
    scene.constraint = {c};
    return;
  }
  if (auto m = n.find("margin")) m->fail("no margin (it belongs to type plane)");
  if (auto edges = n.find("edges")) {
    // Hand-entered edges: the surface as written.
    for (const char* key :
         {"sides", "overhang", "step", "ik_attempts", "gap_ik_attempts", "surface"})
      if (auto k = n.find(key)) k->fail(std::string("no ") + key + " beside edges");
    if (!edges->isSequence() || edges->size() == 0) edges->fail("a list of 1 or more edges");
    for (std::size_t i = 0; i < edges->size(); ++i) {
      scene.constraint.push_back(
          readEdge(edges->at(i), sup, obj, height, i, scene.frame.inverse()));
    }
    return;
  }
  scene.computed_surface = readSides(n, sup, obj, height);
}

}  // namespace scene_detail
}  // namespace pgb
