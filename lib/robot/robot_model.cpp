#include "robot/robot_model.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"
#include "core/input_file.h"

namespace pgb {
namespace {

Iso3 toIso(const urdf::Pose& p) {
  return makePose(Vec3(p.position.x, p.position.y, p.position.z),
                  Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z));
}

std::vector<Shape> collisionShapes(const urdf::Link& link, const std::string& source) {
  std::vector<urdf::CollisionSharedPtr> all = link.collision_array;
  if (all.empty() && link.collision) all.push_back(link.collision);
  std::vector<Shape> shapes;
  for (const auto& c : all) {
    if (!c || !c->geometry) continue;
    const Iso3 origin = toIso(c->origin);
    switch (c->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c->geometry);
        shapes.push_back(Shape::box(Vec3(b.dim.x, b.dim.y, b.dim.z), origin));
        break;
      }
      case urdf::Geometry::SPHERE:
        shapes.push_back(
            Shape::sphere(static_cast<const urdf::Sphere&>(*c->geometry).radius, origin));
        break;
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
        shapes.push_back(Shape::cylinder(cy.radius, cy.length, origin));
        break;
      }
      default:
        throw InputError(SourceLocation{source, 0, 0, "link " + link.name + ".collision"},
                         "expected box, cylinder or sphere collision geometry, got a mesh");
    }
  }
  return shapes;
}

}  // namespace

RobotModel RobotModel::fromUrdfFile(const std::string& path, const std::string& base_link,
                                    const std::string& tip_link) {
  return fromUrdfString(readInputFile(path), base_link, tip_link, path);
}

namespace {

// The movable joints from base_link down to tip_link, in order.
std::vector<urdf::JointConstSharedPtr> movableChain(const urdf::ModelInterface& urdf_model,
                                                    const std::string& base_link,
                                                    const std::string& tip_link,
                                                    const std::string& source_name) {
  std::vector<urdf::JointConstSharedPtr> chain;
  for (auto l = urdf_model.getLink(tip_link); l->name != base_link; l = l->getParent()) {
    if (!l->getParent())
      throw InputError(SourceLocation{source_name, 0, 0, "tip_link"},
                       "expected a link below '" + base_link + "', got '" + tip_link + "'");
    const auto& j = l->parent_joint;
    if (j->type != urdf::Joint::FIXED) chain.insert(chain.begin(), j);
  }
  for (const auto& j : chain) {
    if (j->type != urdf::Joint::REVOLUTE && j->type != urdf::Joint::CONTINUOUS &&
        j->type != urdf::Joint::PRISMATIC)
      throw InputError(SourceLocation{source_name, 0, 0, "joint " + j->name},
                       "expected a revolute, continuous or prismatic joint in the chain");
  }
  return chain;
}

// Root-frame poses of every link with every joint at 0.
std::map<std::string, Iso3> rootPoses(const urdf::ModelInterface& urdf_model) {
  std::map<std::string, Iso3> root_pose;
  std::vector<urdf::LinkConstSharedPtr> stack{urdf_model.getRoot()};
  root_pose[urdf_model.getRoot()->name] = Iso3::Identity();
  while (!stack.empty()) {
    const auto l = stack.back();
    stack.pop_back();
    for (const auto& j : l->child_joints) {
      root_pose[j->child_link_name] =
          root_pose[l->name] * toIso(j->parent_to_joint_origin_transform);
      stack.push_back(urdf_model.getLink(j->child_link_name));
    }
  }
  return root_pose;
}

// The joint of the chain, its origin in the previous frame (the parent link's offset, then the
// joint's own origin) and its limits.
JointInfo jointInfo(const urdf::Joint& j, const LinkInfo& parent, const std::string& source_name) {
  JointInfo ji;
  ji.name = j.name;
  ji.type =
      j.type == urdf::Joint::PRISMATIC ? JointInfo::Type::Prismatic : JointInfo::Type::Revolute;
  ji.origin = parent.offset * toIso(j.parent_to_joint_origin_transform);
  ji.axis = Vec3(j.axis.x, j.axis.y, j.axis.z).normalized();
  ji.continuous = j.type == urdf::Joint::CONTINUOUS;
  if (ji.continuous) {
    ji.lower = -M_PI;
    ji.upper = M_PI;
  } else if (j.limits) {
    ji.lower = j.limits->lower;
    ji.upper = j.limits->upper;
  }
  if (j.limits) {
    ji.velocity = j.limits->velocity;
    ji.effort = j.limits->effort;
  }
  if (!(ji.lower <= ji.upper))
    throw InputError(SourceLocation{source_name, 0, 0, "joint " + j.name + ".limit"},
                     "expected lower <= upper");
  return ji;
}

}  // namespace

RobotModel RobotModel::fromUrdfString(const std::string& xml, const std::string& base_link,
                                      const std::string& tip_link, const std::string& source_name) {
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(xml);
  if (!urdf_model) throw InputError(SourceLocation{source_name, 0, 0, ""}, "not a valid URDF");
  if (!urdf_model->getLink(base_link))
    throw InputError(SourceLocation{source_name, 0, 0, "base_link"},
                     "expected a link of the URDF, got '" + base_link + "'");
  if (!urdf_model->getLink(tip_link))
    throw InputError(SourceLocation{source_name, 0, 0, "tip_link"},
                     "expected a link of the URDF, got '" + tip_link + "'");

  RobotModel m;
  m.name_ = urdf_model->getName();
  const std::vector<urdf::JointConstSharedPtr> chain =
      movableChain(*urdf_model, base_link, tip_link, source_name);
  std::map<std::string, int> chain_child;  // child link name -> frame index (1-based)
  for (size_t k = 0; k < chain.size(); ++k)
    chain_child[chain[k]->child_link_name] = static_cast<int>(k) + 1;
  std::map<std::string, Iso3> root_pose = rootPoses(*urdf_model);

  // Link order: URDF order sorted by name for determinism.
  std::vector<urdf::LinkSharedPtr> all_links;
  urdf_model->getLinks(all_links);
  std::sort(all_links.begin(), all_links.end(),
            [](const auto& a, const auto& b) { return a->name < b->name; });
  std::map<std::string, int> index;
  for (const auto& l : all_links) index[l->name] = static_cast<int>(index.size());
  const Iso3 base_inv = root_pose[base_link].inverse();
  for (const auto& l : all_links) {
    LinkInfo info;
    info.name = l->name;
    info.collision = collisionShapes(*l, source_name);
    if (l->inertial) {
      info.mass = l->inertial->mass;
      info.com = toIso(l->inertial->origin).translation();
    }
    info.parent = l->getParent() ? index[l->getParent()->name] : -1;
    // Attach to the deepest chain frame among the link and its ancestors.
    urdf::LinkConstSharedPtr a = l;
    while (a && !chain_child.count(a->name)) a = a->getParent();
    if (a) {
      info.frame = chain_child[a->name];
      info.offset = root_pose[a->name].inverse() * root_pose[l->name];
    } else {
      info.frame = 0;
      info.offset = base_inv * root_pose[l->name];
    }
    m.links_.push_back(std::move(info));
  }
  m.base_link_ = index[base_link];
  m.tip_link_ = index[tip_link];
  for (const auto& j : chain)
    m.joints_.push_back(
        jointInfo(*j, m.links_[static_cast<size_t>(index[j->parent_link_name])], source_name));
  m.lower_.resize(m.dof());
  m.upper_.resize(m.dof());
  for (int i = 0; i < m.dof(); ++i) {
    m.lower_[i] = m.joints_[static_cast<size_t>(i)].lower;
    m.upper_[i] = m.joints_[static_cast<size_t>(i)].upper;
  }
  return m;
}

int RobotModel::linkIndex(const std::string& name) const {
  for (size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

VecX RobotModel::velocityLimits() const {
  VecX v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[static_cast<size_t>(i)].velocity;
  return v;
}

VecX RobotModel::effortLimits() const {
  VecX v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[static_cast<size_t>(i)].effort;
  return v;
}

bool RobotModel::withinLimits(const VecX& q, double tol) const {
  if (q.size() != dof()) return false;
  for (int i = 0; i < dof(); ++i) {
    const auto& j = joints_[static_cast<size_t>(i)];
    if (!(q[i] >= j.lower - tol && q[i] <= j.upper + tol)) return false;
  }
  return true;
}

bool RobotModel::adjacent(int a, int b) const {
  if (a == b) return true;
  const LinkInfo& la = link(a);
  const LinkInfo& lb = link(b);
  if (la.parent == b || lb.parent == a) return true;
  // Links moving with the same frame, or with frames one joint apart, touch by design.
  return std::abs(la.frame - lb.frame) <= 1 && (la.frame > 0 || lb.frame > 0);
}

}  // namespace pgb
