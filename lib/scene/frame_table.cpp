// The frames of header.frame_id: the world and the URDF links fixed to the chain's base.
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <deque>
#include <filesystem>

#include "scene/loader_parts.h"

namespace pgb {
namespace scene_detail {

namespace {

Iso3 toIso3(const urdf::Pose& p) {
  double x = 0, y = 0, z = 0, w = 1;
  p.rotation.getQuaternion(x, y, z, w);
  Eigen::Quaterniond q(w, x, y, z);
  q.normalize();
  return makePose(Vec3(p.position.x, p.position.y, p.position.z), q);
}

}  // namespace

Iso3 FrameTable::worldFrom(const YamlNode& frame_id) const {
  const std::string what =
      "world, an empty frame_id or a link of the URDF fixed to robot.base_link";
  if (!frame_id.isScalar()) frame_id.fail(what);
  const std::string name = frame_id.string();
  const auto alias = aliases_.find(name);
  if (alias != aliases_.end()) return alias->second;
  if (name == "world" || name.empty()) return Iso3::Identity();

  if (!links_) {
    auto links = std::make_shared<Links>();
    urdf::ModelInterfaceSharedPtr model;
    try {
      model = urdf::parseURDFFile(robot_.urdf);
    } catch (const std::exception&) {
      model.reset();
    }
    urdf::LinkConstSharedPtr base = model ? model->getLink(robot_.base_link) : nullptr;
    if (!base) {
      links->error = "urdfdom could not read " + robot_.urdf;
    } else {
      // Breadth first over the tree from the base link, up and down; `via` is the first
      // joint on the way that is not fixed.
      struct Item {
        urdf::LinkConstSharedPtr link;
        Iso3 T;
        std::string via;
      };
      std::deque<Item> queue{{base, Iso3::Identity(), ""}};
      std::map<std::string, bool> seen{{base->name, true}};
      while (!queue.empty()) {
        const Item item = queue.front();
        queue.pop_front();
        if (item.via.empty()) {
          links->fixed[item.link->name] = item.T;
        } else {
          links->via[item.link->name] = item.via;
        }
        auto visit = [&](const urdf::JointConstSharedPtr& j, bool down) {
          const std::string next_name = down ? j->child_link_name : j->parent_link_name;
          urdf::LinkConstSharedPtr next = model->getLink(next_name);
          if (!next || seen.count(next_name)) return;
          seen[next_name] = true;
          const Iso3 origin = toIso3(j->parent_to_joint_origin_transform);
          const std::string via =
              !item.via.empty() ? item.via : (j->type == urdf::Joint::FIXED ? "" : j->name);
          queue.push_back({next, down ? item.T * origin : item.T * origin.inverse(), via});
        };
        if (item.link->parent_joint) visit(item.link->parent_joint, false);
        for (const auto& j : item.link->child_joints) visit(j, true);
      }
    }
    links_ = std::move(links);
  }

  if (!links_->error.empty()) frame_id.fail(what, links_->error);
  const auto fixed = links_->fixed.find(name);
  if (fixed != links_->fixed.end()) return robot_.base_pose * fixed->second;
  const auto via = links_->via.find(name);
  if (via != links_->via.end()) {
    frame_id.fail(what, "\"" + name + "\" moves with the joint \"" + via->second +
                            "\" between it and \"" + robot_.base_link + "\"");
  }
  frame_id.fail(what, "no link \"" + name + "\" in " +
                          std::filesystem::path(robot_.urdf).filename().string() +
                          "; a world file's own frame names are mapped onto the robot's by "
                          "world.frames, e.g. frames: {" +
                          name + ": " + robot_.base_link + "}");
}

void FrameTable::setAliases(const YamlNode& frames) {
  if (!frames.isMap()) frames.fail("a map from a world file's frame names to the robot's");
  const FrameTable robot_only(robot_);
  std::map<std::string, Iso3> aliases;
  const std::vector<std::string> names = frames.keys();
  for (const std::string& name : names) {
    const YamlNode target = frames.get(name);
    if (name.empty()) target.fail("a frame name as the key", "the empty name is the world's");
    if (!target.isScalar()) target.fail("the name of a robot frame (world or a link)");
    const std::string to = target.string();
    const bool chained = to != name && std::find(names.begin(), names.end(), to) != names.end();
    try {
      aliases[name] = robot_only.worldFrom(target);
    } catch (const InputError& e) {
      if (!chained) throw;
      throw InputError(e.where(), e.message() + " (aliases do not chain: \"" + to +
                                      "\" is itself a name of world.frames)");
    }
  }
  links_ = robot_only.links_;
  aliases_ = std::move(aliases);
}

}  // namespace scene_detail
}  // namespace pgb
