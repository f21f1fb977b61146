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

ConstraintSurface readEdge(const YamlNode& e, const SupportSpec& sup, const ObjectSpec& obj,
                           double height, std::size_t index) {
  if (!e.isMap()) e.fail("an edge {from: [x, y], to: [x, y], overhang}");
  e.checkKeys({"from", "to", "overhang"});
  const Eigen::Vector2d from = readVec2(e.get("from", "a 2-vector [x, y]"));
  const Eigen::Vector2d to = readVec2(e.get("to", "a 2-vector [x, y]"));
  const YamlNode overhang_node = e.get("overhang", "a number (m)");
  const double overhang = overhang_node.number();
  const double half_y = 0.5 * obj.size.y();
  if (!(overhang > 0.0 && overhang < half_y)) {
    overhang_node.fail("an overhang in (0, object.size.y / 2 = " + formatNumber(half_y) + ") m");
  }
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
    e.fail("an edge along a side of the top face of \"" + sup.id + "\" (within " +
           formatNumber(kEdgeTolerance) + " m; x in " + range(lo.x(), hi.x()) + ", y in " +
           range(lo.y(), hi.y()) + ")");
  }
  const Vec3 x(to.x() - from.x(), to.y() - from.y(), 0.0);
  const Vec3 ex = x / length;
  const Vec3 ez = Vec3::UnitZ();
  const Vec3 ey = ez.cross(ex);
  if (-ey.head<2>().dot(inward[side]) <= 0.0) {
    e.fail("an edge with the support on its right (-y into the support)",
           "the support lies on its left: swap from and to");
  }
  ConstraintSurface c;
  c.name = "edge_" + std::to_string(index);
  c.frame.linear().col(0) = ex;
  c.frame.linear().col(1) = ey;
  c.frame.linear().col(2) = ez;
  const Vec3 origin = Vec3(from.x(), from.y(), height) + ey * (overhang - half_y);
  c.frame.translation() = origin;
  c.select = {false, true, true, true, true, true};
  c.free_min = Vec3(0.5 * obj.size.x(), 0.0, 0.0);
  c.free_max = Vec3(length - 0.5 * obj.size.x(), 0.0, 0.0);
  return c;
}

}  // namespace

std::vector<ConstraintSurface> readConstraint(const YamlNode& n, const SupportSpec& sup,
                                              const ObjectSpec& obj) {
  if (!n.isMap()) n.fail("a map {type, clearance, edges}");
  n.checkKeys({"type", "clearance", "edges", "margin"});
  const YamlNode type = n.get("type", "one of edge, plane");
  const std::string t = type.isScalar() ? type.string() : "";
  if (t != "edge" && t != "plane") type.fail("one of edge, plane");
  double clearance = 0.001;
  if (auto cl = n.find("clearance")) {
    clearance = cl->number();
    if (!(clearance >= 0.0)) cl->fail("a non-negative number (m)");
  }
  const double height = sup.top_z + 0.5 * obj.size.z() + clearance;
  std::vector<ConstraintSurface> out;
  if (t == "plane") {
    if (auto edges = n.find("edges")) edges->fail("no edges (they belong to type edge)");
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
    out.push_back(c);
    return out;
  }
  if (auto m = n.find("margin")) m->fail("no margin (it belongs to type plane)");
  const YamlNode edges = n.get("edges", "a list of 1 or more edges");
  if (!edges.isSequence() || edges.size() == 0) edges.fail("a list of 1 or more edges");
  for (std::size_t i = 0; i < edges.size(); ++i) {
    out.push_back(readEdge(edges.at(i), sup, obj, height, i));
  }
  return out;
}

}  // namespace scene_detail
}  // namespace pgb
