// `pregrasp-bench robot URDF --base LINK --tip LINK [--q v1,...,vn]`: prints the
// chain's joints and limits and the tip pose at q as JSON.
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli_checks.h"
#include "app/command.h"
#include "core/error.h"
#include "robot/kinematics.h"

namespace pgb::app {
namespace {

struct RobotArgs {
  std::string urdf, base, tip;
  std::vector<double> q;
};

int runRobot(const RobotArgs& a) {
  const RobotModel model = RobotModel::fromUrdfFile(a.urdf, a.base, a.tip);
  VecX q = VecX::Zero(model.dof());
  if (!a.q.empty()) {
    if (static_cast<int>(a.q.size()) != model.dof())
      throw InputError("--q: expected " + std::to_string(model.dof()) + " values, got " +
                       std::to_string(a.q.size()));
    q = Eigen::Map<const VecX>(a.q.data(), model.dof());
  }
  KinematicsData data(model);
  forwardKinematics(model, data, q);
  const Iso3 tip = linkPose(model, data, model.tipLink());
  const Eigen::Quaterniond quat(tip.linear());
  nlohmann::json j;
  j["robot"] = model.name();
  j["base_link"] = a.base;
  j["tip_link"] = a.tip;
  j["dof"] = model.dof();
  for (const JointInfo& ji : model.joints()) {
    j["joints"].push_back(
        {{"name", ji.name},
         {"type", ji.type == JointInfo::Type::Revolute ? "revolute" : "prismatic"},
         {"lower", ji.lower},
         {"upper", ji.upper},
         {"velocity", ji.velocity},
         {"effort", ji.effort}});
  }
  j["q"] = std::vector<double>(q.data(), q.data() + q.size());
  j["within_limits"] = model.withinLimits(q);
  j["tip_pose"] = {
      {"position", {tip.translation().x(), tip.translation().y(), tip.translation().z()}},
      {"orientation", {quat.x(), quat.y(), quat.z(), quat.w()}}};
  std::cout << j.dump(2) << "\n";
  return kExitOk;
}

const CommandRegistrar kRobotRegistrar(
    "robot", "Inspect a URDF chain: joints, limits and the tip pose at q (JSON)",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<RobotArgs>();
      sub.add_option("urdf", args->urdf, "URDF file")->required();
      sub.add_option("--base", args->base, "chain base link")->required();
      sub.add_option("--tip", args->tip, "chain tip link")->required();
      sub.add_option("--q", args->q, "joint values, rad (comma separated; default all 0)")
          ->delimiter(',')
          ->check(finiteNumber());
      return [args] { return runRobot(*args); };
    });

}  // namespace
}  // namespace pgb::app
