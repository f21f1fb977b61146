#include "world/collision_checker.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/error.h"

namespace pgb {
namespace {

std::shared_ptr<const fcl::CollisionGeometryd> fclGeometry(const Shape& s) {
  std::shared_ptr<fcl::CollisionGeometryd> g;
  switch (s.type) {
    case Shape::Type::Box:
      g = std::make_shared<fcl::Boxd>(s.box_size.x(), s.box_size.y(), s.box_size.z());
      break;
    case Shape::Type::Sphere:
      g = std::make_shared<fcl::Sphered>(s.radius);
      break;
    case Shape::Type::Cylinder:
      g = std::make_shared<fcl::Cylinderd>(s.radius, s.height);
      break;
  }
  // Computed once here so that queries only read the geometry (thread safety).
  g->computeLocalAABB();
  return g;
}

fcl::Transform3d toFcl(const Iso3& T) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.linear() = T.linear();
  X.translation() = T.translation();
  return X;
}

}  // namespace

// A body is one robot link, the attached object, or one world object; its parts
// are its primitives, each with an FCL geometry and a bounding sphere.
struct CollisionChecker::Impl {
  enum class Kind { Link, Attached, World };
  struct Part {
    std::shared_ptr<const fcl::CollisionGeometryd> geom;
    Iso3 local;     // body frame -> primitive
    double radius;  // bounding sphere about local.translation()
  };
  struct Body {
    std::string name;
    Kind kind = Kind::World;
    int link = -1;  // robot link (Link) or the carrying link (Attached)
    Iso3 offset = Iso3::Identity();
    std::vector<Part> parts;
    size_t first_part = 0;  // index of parts[0] in the flat per-query arrays
  };

  RobotModel model;
  std::vector<Body> bodies;
  std::vector<std::pair<size_t, size_t>> pairs;  // checked body pairs, in report order
  size_t num_parts = 0;

  Impl(const RobotModel& m, const std::vector<CollisionObject>& world,
       const std::optional<AttachedObject>& attached,
       const std::vector<std::pair<std::string, std::string>>& allowed);
  void addBody(Body b, const std::vector<Shape>& shapes);
  // World poses of every part at the kinematics in data.
  void partPoses(const KinematicsData& data, std::vector<Iso3>& poses) const;
};

void CollisionChecker::Impl::addBody(Body b, const std::vector<Shape>& shapes) {
  if (shapes.empty()) return;  // nothing to collide
  for (const auto& s : shapes) b.parts.push_back({fclGeometry(s), s.pose, s.boundingRadius()});
  b.first_part = num_parts;
  num_parts += b.parts.size();
  bodies.push_back(std::move(b));
}

CollisionChecker::Impl::Impl(const RobotModel& m, const std::vector<CollisionObject>& world,
                             const std::optional<AttachedObject>& attached,
                             const std::vector<std::pair<std::string, std::string>>& allowed)
    : model(m) {
  for (int i = 0; i < static_cast<int>(model.links().size()); ++i) {
    Body b;
    b.name = model.link(i).name;
    b.kind = Kind::Link;
    b.link = i;
    addBody(std::move(b), model.link(i).collision);
  }
  const size_t num_links = bodies.size();
  if (attached) {
    if (attached->link < 0 || attached->link >= static_cast<int>(model.links().size()))
      throw InputError("attached object '" + attached->name + "': link: expected an index in [0, " +
                       std::to_string(model.links().size()) + "), got " +
                       std::to_string(attached->link));
    Body b;
    b.name = attached->name;
    b.kind = Kind::Attached;
    b.link = attached->link;
    b.offset = attached->offset;
    addBody(std::move(b), attached->shapes);
  }
  const size_t attached_end = bodies.size();
  for (const auto& o : world) {
    Body b;
    b.name = o.id;
    addBody(std::move(b), o.shapes);
  }

  const auto is_allowed = [&](const Body& a, const Body& b) {
    for (const auto& p : allowed)
      if ((p.first == a.name && p.second == b.name) || (p.first == b.name && p.second == a.name))
        return true;
    return false;
  };
  const auto add_pair = [&](size_t a, size_t b) {
    if (!is_allowed(bodies[a], bodies[b])) pairs.emplace_back(a, b);
  };
  // Report order: robot vs world, attached vs world, attached vs robot, self.
  for (size_t l = 0; l < num_links; ++l)
    for (size_t w = attached_end; w < bodies.size(); ++w) add_pair(l, w);
  if (attached_end > num_links) {
    const size_t a = num_links;
    for (size_t w = attached_end; w < bodies.size(); ++w) add_pair(a, w);
    for (size_t l = 0; l < num_links; ++l)
      if (!attached->touch_links.count(bodies[l].link)) add_pair(a, l);
  }
  for (size_t i = 0; i < num_links; ++i) {
    for (size_t j = i + 1; j < num_links; ++j) {
      const int li = bodies[i].link, lj = bodies[j].link;
      // Two static links never move relative to each other: checking them says nothing
      // about q.
      if (model.link(li).frame == 0 && model.link(lj).frame == 0) continue;
      if (model.adjacent(li, lj)) continue;
      add_pair(i, j);
    }
  }
}

void CollisionChecker::Impl::partPoses(const KinematicsData& data, std::vector<Iso3>& poses) const {
  poses.resize(num_parts);
  for (const Body& b : bodies) {
    Iso3 T = Iso3::Identity();
    if (b.kind != Kind::World) T = linkPose(model, data, b.link) * b.offset;
    for (size_t p = 0; p < b.parts.size(); ++p) poses[b.first_part + p] = T * b.parts[p].local;
  }
}

CollisionChecker::CollisionChecker(const RobotModel& model,
                                   const std::vector<CollisionObject>& world,
                                   std::optional<AttachedObject> attached,
                                   std::vector<std::pair<std::string, std::string>> allowed)
    : impl_(std::make_unique<Impl>(model, world, attached, allowed)) {}
CollisionChecker::~CollisionChecker() = default;
CollisionChecker::CollisionChecker(CollisionChecker&&) noexcept = default;
CollisionChecker& CollisionChecker::operator=(CollisionChecker&&) noexcept = default;

CollisionReport CollisionChecker::check(const VecX& q, KinematicsData& data, bool distance) const {
  const Impl& m = *impl_;
  if (q.size() != m.model.dof())
    throw std::invalid_argument("CollisionChecker::check: expected q of size " +
                                std::to_string(m.model.dof()) + ", got " +
                                std::to_string(q.size()));
  forwardKinematics(m.model, data, q);
  std::vector<Iso3> poses;
  m.partPoses(data, poses);

  CollisionReport report;
  report.min_clearance_m = kInf;
  const fcl::CollisionRequestd creq(1, distance);  // contacts only to report depth
  const fcl::DistanceRequestd dreq;
  for (const auto& [ia, ib] : m.pairs) {
    const Impl::Body& a = m.bodies[ia];
    const Impl::Body& b = m.bodies[ib];
    for (size_t pa = 0; pa < a.parts.size(); ++pa) {
      for (size_t pb = 0; pb < b.parts.size(); ++pb) {
        const Iso3& Ta = poses[a.first_part + pa];
        const Iso3& Tb = poses[b.first_part + pb];
        // Bounding spheres give a lower bound on the distance: when it is positive the
        // pair cannot collide, and in distance mode it cannot lower the minimum.
        const double bound =
            (Ta.translation() - Tb.translation()).norm() - a.parts[pa].radius - b.parts[pb].radius;
        if (bound > 0.0 && (!distance || bound >= report.min_clearance_m)) continue;
        const fcl::Transform3d Xa = toFcl(Ta), Xb = toFcl(Tb);
        fcl::CollisionResultd cres;
        fcl::collide(a.parts[pa].geom.get(), Xa, b.parts[pb].geom.get(), Xb, creq, cres);
        double clearance;
        if (cres.isCollision()) {
          clearance = distance ? -cres.getContact(0).penetration_depth : 0.0;
          clearance = std::min(clearance, 0.0);
        } else if (distance) {
          fcl::DistanceResultd dres;
          fcl::distance(a.parts[pa].geom.get(), Xa, b.parts[pb].geom.get(), Xb, dreq, dres);
          clearance = std::max(dres.min_distance, 0.0);
        } else {
          continue;
        }
        const bool first_hit = cres.isCollision() && !report.collision;
        if (first_hit || (!report.collision && clearance < report.min_clearance_m)) {
          report.pair = a.name + "|" + b.name;
          report.self = a.kind != Impl::Kind::World && b.kind != Impl::Kind::World;
        }
        report.collision |= cres.isCollision();
        report.min_clearance_m = std::min(report.min_clearance_m, clearance);
        if (report.collision && !distance) return report;
      }
    }
  }
  return report;
}

CollisionReport CollisionChecker::checkTrajectory(const MatX& waypoints, KinematicsData& data,
                                                  double max_step_rad, int* segment) const {
  if (!(max_step_rad > 0.0))
    throw InputError("max_step_rad: expected a step > 0 rad, got " + std::to_string(max_step_rad));
  if (segment) *segment = -1;
  CollisionReport report;
  report.min_clearance_m = kInf;
  if (waypoints.rows() == 0) return report;
  const auto run = [&](const VecX& q, int seg) {
    report = check(q, data);
    if (report.collision && segment) *segment = seg;
    return report.collision;
  };
  if (run(waypoints.row(0).transpose(), 0)) return report;
  for (Eigen::Index t = 0; t + 1 < waypoints.rows(); ++t) {
    const VecX a = waypoints.row(t).transpose();
    const VecX b = waypoints.row(t + 1).transpose();
    const double span = (b - a).cwiseAbs().maxCoeff();
    const int steps = std::max(1, static_cast<int>(std::ceil(span / max_step_rad)));
    for (int s = 1; s <= steps; ++s) {
      if (run(a + (b - a) * (static_cast<double>(s) / steps), static_cast<int>(t))) return report;
    }
  }
  return report;
}

}  // namespace pgb
