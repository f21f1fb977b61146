#include "export/geometry_json.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/mesh.h"
#include "push/lattice.h"
#include "tasks/push_arm.h"
#include "tasks/surface.h"

namespace pgb::bench {

using nlohmann::json;

namespace {

json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

json rotation(const Mat3& R) {
  json rows = json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({R(i, 0), R(i, 1), R(i, 2)});
  return rows;
}

json isoJson(const Iso3& T) {
  return {{"position", vec(T.translation())}, {"rotation", rotation(T.linear())}};
}

}  // namespace

json poseJson(const Pose2& p) { return {p.x, p.y, p.theta}; }

json shapeJson(const Shape& s, const Iso3& world) {
  json j = {{"type", toString(s.type)},
            {"position", vec(world.translation())},
            {"rotation", rotation(world.linear())}};
  switch (s.type) {
    case Shape::Type::Box:
      j["size"] = vec(s.box_size);
      break;
    case Shape::Type::Sphere:
      j["radius"] = s.radius;
      break;
    case Shape::Type::Cylinder:
      j["radius"] = s.radius;
      j["height"] = s.height;
      break;
    case Shape::Type::Mesh: {
      // Vertices in the shape's frame (placed by position and rotation), triangles as indices.
      json v = json::array(), t = json::array();
      for (const Vec3& p : s.mesh->vertices) v.push_back(vec(p));
      for (const auto& tri : s.mesh->triangles) t.push_back({tri[0], tri[1], tri[2]});
      j["vertices"] = std::move(v);
      j["triangles"] = std::move(t);
      j["closed"] = s.mesh->closed;
      break;
    }
  }
  return j;
}

json linkShapes(const RobotModel& model, const KinematicsData& data, bool moving) {
  json out = json::array();
  for (int i = 0; i < static_cast<int>(model.links().size()); ++i) {
    const LinkInfo& link = model.link(i);
    if ((link.frame != 0) != moving) continue;
    const Iso3 T = linkPose(model, data, i);
    for (const Shape& s : link.collision) {
      json j = shapeJson(s, T * s.pose);
      j["link"] = link.name;
      out.push_back(std::move(j));
    }
  }
  return out;
}

json sceneJson(const TaskContext& ctx) {
  const Scene& sc = ctx.scene();
  json j;
  j["scene"] = sc.name;
  j["file"] = sc.file;
  j["task"] = toString(sc.task);
  j["support"] = {{"id", sc.support.id},
                  {"top_z", sc.support.top_z},
                  {"min", {sc.support.min.x(), sc.support.min.y()}},
                  {"max", {sc.support.max.x(), sc.support.max.y()}}};
  j["world"] = json::array();
  for (const CollisionObject& o : sc.world) {
    json shapes = json::array();
    for (const Shape& s : o.shapes) shapes.push_back(shapeJson(s, s.pose));
    j["world"].push_back({{"id", o.id}, {"shapes", shapes}});
  }
  j["object"] = {{"name", sc.object.name},
                 {"size", vec(sc.object.size)},
                 {"mass_kg", sc.object.mass_kg},
                 {"symmetry", sc.object.symmetry},
                 {"start", poseJson(sc.object.start)},
                 {"start_z", sc.support.top_z + 0.5 * sc.object.size.z()}};
  j["goal"] = {{"object", isoJson(sc.goal.object_pose)},
               {"transport", isoJson(sc.goal.transportPose())}};
  // The constraint surface as the polygon of the object centre's positions (a segment for an
  // edge), from the corners of the free (x, y) bounds.
  j["constraint"] = json::array();
  for (int i = 0; i < static_cast<int>(sc.constraint.size()); ++i) {
    const ConstraintSurface& c = sc.constraint[static_cast<size_t>(i)];
    json poly = json::array();
    const double xs[4] = {c.free_min.x(), c.free_max.x(), c.free_max.x(), c.free_min.x()};
    const double ys[4] = {c.free_min.y(), c.free_min.y(), c.free_max.y(), c.free_max.y()};
    const int corners = c.free_min.y() == c.free_max.y() ? 2 : 4;
    for (int k = 0; k < corners; ++k) {
      SurfacePoint p;
      p.surface = i;
      p.free = Vec3(xs[k], ys[k], 0.0);
      const Vec3 t = surfacePose(sc, p).translation();
      poly.push_back({t.x(), t.y(), t.z()});
    }
    j["constraint"].push_back({{"name", c.name}, {"polygon", poly}});
  }
  // A reachable surface's stretches where the object overlaps a body (segments, like an
  // edge's polygon), and the surface's kind; a graspable surface has none.
  if (const auto kind = ctx.surfaceKind()) j["surface_kind"] = toString(*kind);
  j["occupied"] = json::array();
  for (const OccupiedStretch& o : ctx.computedSurface().occupied()) {
    json seg = json::array();
    for (const double f : {o.free_min, o.free_max}) {
      SurfacePoint p;
      p.surface = static_cast<int>(o.piece);
      p.free = Vec3(f, 0.0, 0.0);
      const Vec3 t = surfacePose(sc, p).translation();
      seg.push_back({t.x(), t.y(), t.z()});
    }
    j["occupied"].push_back(
        {{"piece", sc.constraint[o.piece].name}, {"segment", seg}, {"bodies", o.bodies}});
  }
  KinematicsData data(ctx.model());
  forwardKinematics(ctx.model(), data,
                    ctx.goal().reachable ? ctx.goal().q : VecX::Zero(ctx.model().dof()));
  j["robot"] = {{"name", ctx.model().name()},
                {"base", vec(ctx.model().basePose().translation())},
                {"dof", ctx.model().dof()},
                {"tip_link", ctx.model().link(ctx.tipLink()).name},
                {"static", linkShapes(ctx.model(), data, false)}};
  return j;
}

json contactSegment(const Pose2& p, const Vec3& size, PushSide s, double hand_width_m) {
  const PushContact c = pushContact(size, s, hand_width_m);
  const Eigen::Vector2d d = pushDirection(s);
  const Eigen::Vector2d across(-d.y(), d.x());
  const double co = std::cos(p.theta), sn = std::sin(p.theta);
  json seg = json::array();
  for (double sign : {-1.0, 1.0}) {
    const Eigen::Vector2d l = -c.depth_m * d + sign * c.half_length_m * across;
    seg.push_back({p.x + co * l.x() - sn * l.y(), p.y + sn * l.x() + co * l.y()});
  }
  return seg;
}

json pushJson(SceneSetup& setup, const Pose2& target) {
  const TaskContext& ctx = setup.context();
  const Reconfiguration& rec = setup.reconfiguration();
  setup.surface();  // the surface's pushes first: their removals are the runs'
  const PushProblem& pb = rec.problem();
  const PushOptions& o = pb.options();
  const StateId goal = pb.nearestState(target);
  json j;
  j["target"] = poseJson(target);
  j["hand"] = {{"depth_m", o.hand_depth_m}, {"width_m", o.hand_width_m}};
  j["reachable"] = goal >= 0 && rec.costToCome().reached(goal);
  j["segments"] = json::array();
  j["samples"] = json::array();
  if (!j["reachable"].get<bool>()) return j;
  j["cost_m"] = rec.costMap().value(target);
  const PushArmResult& arm = setup.pushArm(goal);
  const PushPath path = arm.path.found ? arm.path : extractPath(pb, rec.costToCome(), goal);
  j["length_m"] = path.length_m;
  for (const PathSegment& s : path.segments)
    j["segments"].push_back({{"from", poseJson(pb.pose(s.from))},
                             {"to", poseJson(pb.pose(s.to))},
                             {"side", toString(s.side)},
                             {"length_m", s.length_m}});
  for (const PathSample& s : samplePath(pb, path))
    j["samples"].push_back(
        {{"object", poseJson(s.object)},
         {"hand", poseJson(s.hand)},
         {"side", toString(s.side)},
         {"segment", s.segment},
         {"contact", contactSegment(s.object, pb.objectSize(), s.side, o.hand_width_m)}});
  json hands = json::array();
  for (size_t i = 0; i < arm.arm.size(); ++i) {
    const TaskContext::PushArm& pa = ctx.pushArms()[static_cast<size_t>(arm.arm_index[i])];
    KinematicsData data(pa.model);
    forwardKinematics(pa.model, data, arm.arm[i]);
    const Iso3 tip = linkPose(pa.model, data, pa.model.tipLink());
    hands.push_back({{"position", vec(tip.translation())}, {"arm", pa.tip_link}});
  }
  j["arm"] = {{"feasible", arm.feasible},
              {"message", arm.message},
              {"replans", arm.replans},
              {"hands", hands}};
  return j;
}

json mapJson(SceneSetup& setup) {
  const Reconfiguration& rec = setup.reconfiguration();
  const SurfaceFeasibility& surface = setup.surface();
  const PushProblem& pb = rec.problem();
  const GridFrame& g = pb.states();
  const int K = pb.numHeadings();
  json values = json::array();
  json headings = json::array();
  std::size_t reachable_cells = 0;
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      double best = INFINITY;
      int n = 0;
      for (int k = 0; k < K; ++k) {
        if (!rec.costToCome().reached(pb.state(ix, iy, k))) continue;
        best = std::min(best, static_cast<double>(rec.costMap().latticeValue(ix, iy, k)));
        ++n;
      }
      values.push_back(n > 0 ? json(best) : json(nullptr));
      headings.push_back(n);
      reachable_cells += n > 0 ? 1 : 0;
    }
  }
  const OccupancyGrid& occ = pb.obstacles();
  json occupied = json::array();
  for (std::uint8_t v : occ.occupied) occupied.push_back(v ? 1 : 0);
  json j = {{"origin", {g.origin_x, g.origin_y}},
            {"resolution_m", g.resolution_m},
            {"nx", g.nx},
            {"ny", g.ny},
            {"headings", K},
            {"value_m", values},
            {"reachable_headings", headings},
            {"reachable_cells", reachable_cells},
            {"max_cost_m", rec.costMap().maxReachableCost()},
            {"obstacles",
             {{"origin", {occ.frame.origin_x, occ.frame.origin_y}},
              {"resolution_m", occ.frame.resolution_m},
              {"nx", occ.frame.nx},
              {"ny", occ.frame.ny},
              {"occupied", occupied}}}};
  const SurfaceCell* best = leastCostFeasibleCell(surface);
  j["argmin"] = best ? json{{"pose", poseJson(best->pose)}, {"cost_m", best->feasible_cost_m}}
                     : json(nullptr);
  return j;
}

json trajectoryJson(const TaskContext& ctx, const MatX& traj, int snapshots,
                    const std::string& source) {
  const RobotModel& model = ctx.model();
  KinematicsData data(model);
  json j;
  j["source"] = source;
  j["waypoints"] = traj.rows();
  j["object"] = json::array();
  j["tip"] = json::array();
  for (int i = 0; i < traj.rows(); ++i) {
    const VecX q = traj.row(i).transpose();
    j["object"].push_back(isoJson(ctx.objectPose(q, data)));
    j["tip"].push_back(vec(linkPose(model, data, ctx.tipLink()).translation()));
  }
  j["snapshots"] = json::array();
  const int n = std::min<int>(snapshots, static_cast<int>(traj.rows()));
  for (int s = 0; s < n; ++s) {
    const int i =
        n == 1
            ? 0
            : static_cast<int>(std::lround(static_cast<double>(s) * (traj.rows() - 1) / (n - 1)));
    const VecX q = traj.row(i).transpose();
    const Iso3 object = ctx.objectPose(q, data);  // runs forwardKinematics at q
    j["snapshots"].push_back({{"index", i},
                              {"q", std::vector<double>(q.data(), q.data() + q.size())},
                              {"links", linkShapes(model, data, true)},
                              {"object", isoJson(object)}});
  }
  j["insertion"] = json::array();
  const MatX& ins = ctx.insertion().waypoints;
  for (int i = 0; i < ins.rows(); ++i)
    j["insertion"].push_back(isoJson(ctx.objectPose(ins.row(i).transpose(), data)));
  return j;
}

MatX trajectoryFromJson(const json& j, const std::string& file, int dof) {
  const json& t = j.is_object() && j.contains("trajectory") ? j["trajectory"] : j;
  if (!t.is_array() || t.empty())
    throw InputError(SourceLocation{file, 0, 0, "trajectory"},
                     "expected a non-empty list of waypoints (lists of " + std::to_string(dof) +
                         " joint values)");
  MatX m(static_cast<Eigen::Index>(t.size()), dof);
  for (size_t i = 0; i < t.size(); ++i) {
    const json& row = t[i];
    if (!row.is_array() || static_cast<int>(row.size()) != dof)
      throw InputError(SourceLocation{file, 0, 0, "trajectory[" + std::to_string(i) + "]"},
                       "expected a list of " + std::to_string(dof) + " joint values");
    for (int k = 0; k < dof; ++k) {
      if (!row[static_cast<size_t>(k)].is_number())
        throw InputError(SourceLocation{file, 0, 0, "trajectory[" + std::to_string(i) + "]"},
                         "expected numbers");
      m(static_cast<Eigen::Index>(i), k) = row[static_cast<size_t>(k)].get<double>();
    }
  }
  return m;
}

}  // namespace pgb::bench
