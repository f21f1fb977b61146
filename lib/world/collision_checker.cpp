#include "world/collision_checker.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "core/error.h"
#include "core/mesh.h"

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
    case Shape::Type::Mesh: {
      auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Vector3d> vertices(s.mesh->vertices.begin(), s.mesh->vertices.end());
      std::vector<fcl::Triangle> triangles;
      triangles.reserve(s.mesh->triangles.size());
      for (const auto& t : s.mesh->triangles)
        triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                               static_cast<std::size_t>(t[2]));
      model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
      model->addSubModel(vertices, triangles);
      model->endModel();
      g = model;
      break;
    }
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
    // A closed mesh: FCL sees only its triangles, so a part wholly inside it is found by
    // Impl::collide() (null for every other shape).
    std::shared_ptr<const TriangleMesh> solid;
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
  // Checked body pairs, in report order: each robot body (the links, then the attached
  // object) against every world body in order (world_begin.. the end, but the allowed ones),
  // then other_pairs (attached vs links, self).
  size_t world_begin = 0;
  std::set<std::pair<size_t, size_t>> allowed_world;  // (robot body, world body) not checked
  std::vector<std::pair<size_t, size_t>> other_pairs;
  size_t num_parts = 0;
  // The world is static: its parts' poses once, and a grid of cells of kCell m holding the
  // world parts whose bounding sphere's box meets the cell (for large worlds).
  std::vector<Iso3> world_poses;  // by part index - robot_parts
  std::vector<size_t> part_body;  // world part -> body
  size_t robot_parts = 0;
  static constexpr double kCell = 0.1;
  static constexpr size_t kGridFrom = 64;  // world parts from which the grid is used
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> grid;
  static std::int64_t cellKey(std::int64_t i, std::int64_t j, std::int64_t k) {
    return (i & 0x1fffff) | ((j & 0x1fffff) << 21) | ((k & 0x1fffff) << 42);
  }
  void buildGrid();
  /// World bodies (ascending) with a part whose bounding sphere meets a sphere of body a's
  /// parts at the poses given (the test the pair loop makes, by the grid).
  /// `parts` (when given) receives, for each of them, the world parts found (as indices into
  /// world_poses, ascending), so that a body of many parts (an octomap's voxels) is not
  /// visited part by part.
  void nearWorld(const Body& a, const std::vector<Iso3>& poses, std::vector<size_t>& out,
                 std::vector<std::uint32_t>* parts = nullptr) const;

  Impl(const RobotModel& m, const std::vector<CollisionObject>& world,
       const std::optional<AttachedObject>& attached,
       const std::vector<std::pair<std::string, std::string>>& allowed);
  void addBody(Body b, const std::vector<Shape>& shapes);
  /// fcl::collide of two parts at their poses, and a part wholly inside a closed mesh of the
  /// other counts as a collision (FCL sees a mesh as its triangles).
  static bool collide(const Part& a, const Iso3& Ta, const Part& b, const Iso3& Tb,
                      const fcl::CollisionRequestd& request, fcl::CollisionResultd& result);
  // World poses of every part at the kinematics in data.
  void partPoses(const KinematicsData& data, std::vector<Iso3>& poses) const;
};

void CollisionChecker::Impl::addBody(Body b, const std::vector<Shape>& shapes) {
  if (shapes.empty()) return;  // nothing to collide
  for (const auto& s : shapes) {
    std::shared_ptr<const TriangleMesh> solid;
    if (s.type == Shape::Type::Mesh && s.mesh->closed) solid = s.mesh;
    b.parts.push_back({fclGeometry(s), s.pose, s.boundingRadius(), solid});
  }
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
    if (!is_allowed(bodies[a], bodies[b])) other_pairs.emplace_back(a, b);
  };
  // Report order: robot vs world, attached vs world, attached vs robot, self.
  world_begin = attached_end;
  if (!allowed.empty()) {
    std::map<std::string, std::vector<size_t>> by_name;
    for (size_t b = 0; b < bodies.size(); ++b) by_name[bodies[b].name].push_back(b);
    for (const auto& [x, y] : allowed)
      for (const auto& [u, v] : {std::make_pair(x, y), std::make_pair(y, x)}) {
        const auto iu = by_name.find(u), iv = by_name.find(v);
        if (iu == by_name.end() || iv == by_name.end()) continue;
        for (size_t r : iu->second)
          for (size_t w : iv->second)
            if (r < attached_end && w >= attached_end) allowed_world.emplace(r, w);
      }
  }
  robot_parts = attached_end == 0
                    ? 0
                    : bodies[attached_end - 1].first_part + bodies[attached_end - 1].parts.size();
  for (size_t w = attached_end; w < bodies.size(); ++w)
    for (size_t p = 0; p < bodies[w].parts.size(); ++p) {
      world_poses.push_back(bodies[w].parts[p].local);
      part_body.push_back(w);
    }
  buildGrid();
  if (attached_end > num_links) {
    const size_t a = num_links;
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
  poses.resize(robot_parts);
  for (size_t i = 0; i < world_begin; ++i) {
    const Body& b = bodies[i];
    const Iso3 T = linkPose(model, data, b.link) * b.offset;
    for (size_t p = 0; p < b.parts.size(); ++p) poses[b.first_part + p] = T * b.parts[p].local;
  }
}

void CollisionChecker::Impl::buildGrid() {
  if (world_poses.size() < kGridFrom) return;
  for (size_t q = 0; q < world_poses.size(); ++q) {
    const Body& b = bodies[part_body[q]];
    const double r = b.parts[q - (b.first_part - robot_parts)].radius;
    const Vec3 c = world_poses[q].translation();
    const Eigen::Array3d lo = ((c.array() - r) / kCell).floor(),
                         hi = ((c.array() + r) / kCell).floor();
    for (double i = lo.x(); i <= hi.x(); ++i)
      for (double j = lo.y(); j <= hi.y(); ++j)
        for (double k = lo.z(); k <= hi.z(); ++k)
          grid[cellKey(static_cast<std::int64_t>(i), static_cast<std::int64_t>(j),
                       static_cast<std::int64_t>(k))]
              .push_back(static_cast<std::uint32_t>(q));
  }
}

void CollisionChecker::Impl::nearWorld(const Body& a, const std::vector<Iso3>& poses,
                                       std::vector<size_t>& out,
                                       std::vector<std::uint32_t>* parts) const {
  out.clear();
  if (parts) parts->clear();
  for (size_t pa = 0; pa < a.parts.size(); ++pa) {
    const Iso3& Ta = poses[a.first_part + pa];
    const double ra = a.parts[pa].radius;
    const Vec3 c = Ta.translation();
    // Every world part that can meet this sphere has its own sphere's box in a cell that
    // this sphere's box, grown by nothing, meets: the cells of [c - ra, c + ra] hold them
    // all (a part is in every cell its box meets, and two spheres that meet have boxes that
    // overlap).
    const Eigen::Array3d lo = ((c.array() - ra) / kCell).floor(),
                         hi = ((c.array() + ra) / kCell).floor();
    for (double i = lo.x(); i <= hi.x(); ++i)
      for (double j = lo.y(); j <= hi.y(); ++j)
        for (double k = lo.z(); k <= hi.z(); ++k) {
          const auto it =
              grid.find(cellKey(static_cast<std::int64_t>(i), static_cast<std::int64_t>(j),
                                static_cast<std::int64_t>(k)));
          if (it == grid.end()) continue;
          for (const std::uint32_t q : it->second) {
            const Body& b = bodies[part_body[q]];
            const double rb = b.parts[q - (b.first_part - robot_parts)].radius;
            if ((c - world_poses[q].translation()).norm() - ra - rb > 0.0) continue;
            out.push_back(part_body[q]);
            if (parts) parts->push_back(q);
          }
        }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  if (parts) {
    std::sort(parts->begin(), parts->end());
    parts->erase(std::unique(parts->begin(), parts->end()), parts->end());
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

// A part inside a closed mesh of the other without touching its triangles (FCL found no
// contact) has its origin, a point of it, inside the solid.
bool CollisionChecker::Impl::collide(const Part& a, const Iso3& Ta, const Part& b, const Iso3& Tb,
                                     const fcl::CollisionRequestd& request,
                                     fcl::CollisionResultd& result) {
  fcl::collide(a.geom.get(), toFcl(Ta), b.geom.get(), toFcl(Tb), request, result);
  if (result.isCollision()) return true;
  if (b.solid && insideMesh(*b.solid, Tb.inverse() * Ta.translation())) return true;
  return a.solid && insideMesh(*a.solid, Ta.inverse() * Tb.translation());
}

CollisionReport CollisionChecker::check(const VecX& q, KinematicsData& data, bool distance) const {
  const Impl& m = *impl_;
  if (q.size() != m.model.dof())
    throw std::invalid_argument("CollisionChecker::check: expected q of size " +
                                std::to_string(m.model.dof()) + ", got " +
                                std::to_string(q.size()));
  forwardKinematics(m.model, data, q);
  std::vector<Iso3> poses;  // the robot's parts; the world's are m.world_poses
  m.partPoses(data, poses);
  const auto pose = [&](const Impl::Body& b, size_t p) -> const Iso3& {
    const size_t i = b.first_part + p;
    return b.kind == Impl::Kind::World ? m.world_poses[i - m.robot_parts] : poses[i];
  };

  CollisionReport report;
  report.min_clearance_m = kInf;
  const fcl::CollisionRequestd creq(1, distance);  // contacts only to report depth
  const fcl::DistanceRequestd dreq;
  // One pair of bodies, part by part; true when the check is over (a collision, not
  // measuring distance).
  // `only`: the parts of b to visit (indices into b.parts, ascending), all when null; the parts
  // left out are those the bounding-sphere test below would skip.
  const auto check_pair = [&](size_t ia, size_t ib, const std::vector<size_t>* only = nullptr) {
    const Impl::Body& a = m.bodies[ia];
    const Impl::Body& b = m.bodies[ib];
    const size_t nb = only ? only->size() : b.parts.size();
    for (size_t pa = 0; pa < a.parts.size(); ++pa) {
      for (size_t kb = 0; kb < nb; ++kb) {
        const size_t pb = only ? (*only)[kb] : kb;
        const Iso3& Ta = pose(a, pa);
        const Iso3& Tb = pose(b, pb);
        // Bounding spheres give a lower bound on the distance: when it is positive the
        // pair cannot collide, and in distance mode it cannot lower the minimum.
        const double bound =
            (Ta.translation() - Tb.translation()).norm() - a.parts[pa].radius - b.parts[pb].radius;
        if (bound > 0.0 && (!distance || bound >= report.min_clearance_m)) continue;
        const fcl::Transform3d Xa = toFcl(Ta), Xb = toFcl(Tb);
        fcl::CollisionResultd cres;
        const bool hit = Impl::collide(a.parts[pa], Ta, b.parts[pb], Tb, creq, cres);
        double clearance;
        if (hit) {
          // Inside a closed mesh without a contact FCL reports no depth: 0.
          clearance =
              distance && cres.numContacts() > 0 ? -cres.getContact(0).penetration_depth : 0.0;
          clearance = std::min(clearance, 0.0);
        } else if (distance) {
          fcl::DistanceResultd dres;
          fcl::distance(a.parts[pa].geom.get(), Xa, b.parts[pb].geom.get(), Xb, dreq, dres);
          clearance = std::max(dres.min_distance, 0.0);
        } else {
          continue;
        }
        const bool first_hit = hit && !report.collision;
        if (first_hit || (!report.collision && clearance < report.min_clearance_m)) {
          report.pair = a.name + "|" + b.name;
          report.self = a.kind != Impl::Kind::World && b.kind != Impl::Kind::World;
        }
        report.collision |= hit;
        report.min_clearance_m = std::min(report.min_clearance_m, clearance);
        if (report.collision && !distance) return true;
      }
    }
    return false;
  };
  // The robot's bodies against the world, in order. Without distances, only the world
  // bodies the grid finds near a body can collide with it (the pair loop would skip every
  // other by its bounding spheres), so only those are visited, in the same order.
  const bool by_grid = !distance && !m.grid.empty();
  std::vector<size_t> near, only;
  std::vector<std::uint32_t> near_parts;
  for (size_t ia = 0; ia < m.world_begin; ++ia) {
    const auto visit = [&](size_t ib, const std::vector<size_t>* subset = nullptr) {
      return !m.allowed_world.count({ia, ib}) && check_pair(ia, ib, subset);
    };
    if (by_grid) {
      m.nearWorld(m.bodies[ia], poses, near, &near_parts);
      size_t k = 0;  // near_parts is ascending, so by body, each body's parts ascending
      for (size_t ib : near) {
        const Impl::Body& b = m.bodies[ib];
        const size_t first = b.first_part - m.robot_parts;
        only.clear();
        while (k < near_parts.size() && near_parts[k] < first + b.parts.size()) {
          only.push_back(near_parts[k] - first);
          ++k;
        }
        if (visit(ib, &only)) return report;
      }
    } else {
      for (size_t ib = m.world_begin; ib < m.bodies.size(); ++ib)
        if (visit(ib)) return report;
    }
  }
  for (const auto& [ia, ib] : m.other_pairs)
    if (check_pair(ia, ib)) return report;
  return report;
}

CollisionReport CollisionChecker::checkFixedLinks() const {
  const Impl& m = *impl_;
  CollisionReport report;
  report.min_clearance_m = kInf;
  const fcl::CollisionRequestd creq(1, false);
  for (size_t ia = 0; ia < m.world_begin; ++ia) {
    const Impl::Body& a = m.bodies[ia];
    if (a.kind != Impl::Kind::Link || m.model.link(a.link).frame != 0) continue;
    // A fixed link's pose is its pose in the model's base frame, at any configuration.
    KinematicsData data(m.model);
    forwardKinematics(m.model, data, VecX::Zero(m.model.dof()));
    const Iso3 T = linkPose(m.model, data, a.link) * a.offset;
    for (size_t ib = m.world_begin; ib < m.bodies.size(); ++ib) {
      if (m.allowed_world.count({ia, ib})) continue;
      const Impl::Body& b = m.bodies[ib];
      for (size_t pa = 0; pa < a.parts.size(); ++pa)
        for (size_t pb = 0; pb < b.parts.size(); ++pb) {
          const Iso3 Ta = T * a.parts[pa].local;
          const Iso3& Tb = m.world_poses[b.first_part + pb - m.robot_parts];
          if ((Ta.translation() - Tb.translation()).norm() - a.parts[pa].radius -
                  b.parts[pb].radius >
              0.0)
            continue;
          fcl::CollisionResultd cres;
          if (!Impl::collide(a.parts[pa], Ta, b.parts[pb], Tb, creq, cres)) continue;
          report.collision = true;
          report.min_clearance_m = 0.0;
          report.pair = a.name + "|" + b.name;
          return report;
        }
    }
  }
  return report;
}

std::vector<std::string> CollisionChecker::attachedContacts(const VecX& q,
                                                            KinematicsData& data) const {
  const Impl& m = *impl_;
  std::vector<std::string> out;
  size_t ia = 0;
  while (ia < m.world_begin && m.bodies[ia].kind != Impl::Kind::Attached) ++ia;
  if (ia == m.world_begin) return out;
  if (q.size() != m.model.dof())
    throw std::invalid_argument("CollisionChecker::attachedContacts: expected q of size " +
                                std::to_string(m.model.dof()) + ", got " +
                                std::to_string(q.size()));
  forwardKinematics(m.model, data, q);
  std::vector<Iso3> poses;
  m.partPoses(data, poses);
  const Impl::Body& a = m.bodies[ia];
  const fcl::CollisionRequestd creq(1, false);
  for (size_t ib = m.world_begin; ib < m.bodies.size(); ++ib) {
    if (m.allowed_world.count({ia, ib})) continue;
    const Impl::Body& b = m.bodies[ib];
    bool hit = false;
    for (size_t pa = 0; pa < a.parts.size() && !hit; ++pa)
      for (size_t pb = 0; pb < b.parts.size() && !hit; ++pb) {
        const Iso3& Ta = poses[a.first_part + pa];
        const Iso3& Tb = m.world_poses[b.first_part + pb - m.robot_parts];
        if ((Ta.translation() - Tb.translation()).norm() - a.parts[pa].radius - b.parts[pb].radius >
            0.0)
          continue;
        fcl::CollisionResultd cres;
        hit = Impl::collide(a.parts[pa], Ta, b.parts[pb], Tb, creq, cres);
      }
    if (hit) out.push_back(b.name);
  }
  return out;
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
