#include "planner_host/robot/load_urdf.hpp"

#include <console_bridge/console.h>

#include <urdf_parser/urdf_parser.h>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "firmware/model/kinematics.hpp"
#include "firmware/num/scalar_double.hpp"
#include "planner_host/io/files.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/robot/rigid_body.hpp"
#include "planner_host/robot/urdf_syntax.hpp"

namespace cograsp::robot {
namespace {

using Vec3 = num::Vec3<double>;
using Mat3 = num::Mat3<double>;
using PoseD = model::Pose<Q>;

// urdfdom reports parse errors through console_bridge; collect them for our own message.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

std::string read_file(const std::string& file) {
  return io::read_text(file);
}

Mat3 rotation_of(const urdf::Rotation& r) {
  double x, y, z, w;
  r.getQuaternion(x, y, z, w);
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
           {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
           {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
}

PoseD pose_of(const urdf::Pose& p) {
  return {rotation_of(p.rotation), {p.position.x, p.position.y, p.position.z}};
}

// The link's inertia in its own frame (URDF gives it in the <inertial> origin's frame).
model::BodyInertia<Q> body_of(const urdf::Link& link) {
  if (!link.inertial) return zero_body();
  const urdf::Inertial& in = *link.inertial;
  const Mat3 I{{{in.ixx, in.ixy, in.ixz}, {in.ixy, in.iyy, in.iyz}, {in.ixz, in.iyz, in.izz}}};
  const PoseD at = pose_of(in.origin);
  return {in.mass, at.origin, num::mul<double>(num::mul<double>(at.rotation, I), num::transpose(at.rotation))};
}

const char* type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

}  // namespace

RobotDescription load_urdf(const std::string& urdf_file, const std::string& base_link, const std::string& tip_link) {
  const std::string xml = read_file(urdf_file);
  const std::vector<std::string> warnings = check_urdf_syntax(urdf_file, xml);
  CollectingHandler handler;
  console_bridge::useOutputHandler(&handler);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  if (!model)
    throw io::input_error(urdf_file, 0, "",
                          "not a valid URDF" + (handler.messages.empty() ? "" : ": " + handler.messages));
  // urdfdom links its links to their children by shared pointers: joints that form a cycle would
  // keep the model alive for ever. Everything needed is copied out, so the links are unlinked when
  // this function ends, normally or by a refusal.
  struct Unlink {
    const urdf::ModelInterface& m;
    ~Unlink() {
      for (const auto& [name, link] : m.links_) link->child_links.clear();
    }
  } unlink{*model};

  const auto link_named = [&](const std::string& name, const char* role) {
    urdf::LinkConstSharedPtr link = model->getLink(name);
    if (!link)
      throw io::input_error(urdf_file, 0, std::string("<link name=\"") + name + "\">",
                            std::string(role) + " link not found");
    return link;
  };
  link_named(base_link, "base");
  urdf::LinkConstSharedPtr link = link_named(tip_link, "tip");

  // Joints from tip up to base; the base must be an ancestor of the tip.
  std::vector<urdf::JointConstSharedPtr> path;
  while (link->name != base_link) {
    if (!link->parent_joint)
      throw io::input_error(urdf_file, 0, "<link name=\"" + tip_link + "\">",
                            "tip link is not below base link '" + base_link + "' on one serial chain");
    // A chain up from the tip passes each link once: more steps than links is a cycle of joints.
    if (path.size() > model->links_.size())
      throw io::input_error(urdf_file, 0, "<joint name=\"" + link->parent_joint->name + "\">",
                            "the joints form a cycle (a link is its own ancestor)");
    path.push_back(link->parent_joint);
    const std::string parent = link->parent_joint->parent_link_name;
    link = model->getLink(parent);
    if (!link) throw io::input_error(urdf_file, 0, "<link name=\"" + parent + "\">", "parent link not found");
  }

  RobotDescription robot;
  robot.name = model->getName();
  robot.urdf_file = urdf_file;
  robot.warnings = warnings;
  robot.base_link = base_link;
  robot.tip_link = tip_link;
  for (const auto& [name, joint] : model->joints_) robot.urdf_joints.push_back(name);

  // Walk base -> tip. `at` is the current link's frame in the frame of the last moving joint (or the
  // base); fixed joints only extend it, and the links they carry join that joint's body.
  PoseD at{num::identity3(1.0), Vec3::zero()};
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const urdf::Joint& joint = **it;
    const std::string element = "<joint name=\"" + joint.name + "\">";
    const PoseD child = model::compose(at, pose_of(joint.parent_to_joint_origin_transform));
    const urdf::Link& child_link = *model->getLink(joint.child_link_name);
    if (joint.type == urdf::Joint::FIXED) {
      at = child;
      if (!robot.joints.empty())
        robot.joints.back().body = combine(robot.joints.back().body, transform_body(body_of(child_link), at));
      continue;
    }
    if (joint.type != urdf::Joint::REVOLUTE && joint.type != urdf::Joint::CONTINUOUS)
      throw io::input_error(urdf_file, 0, element,
                            std::string("unsupported joint type '") + type_name(joint.type) +
                                "' (revolute, continuous or fixed expected)");
    const Vec3 axis{joint.axis.x, joint.axis.y, joint.axis.z};
    const double norm = std::sqrt(num::dot(axis, axis));
    if (!(norm > 1e-9)) throw io::input_error(urdf_file, 0, element, "joint axis has zero length");

    JointDescription j;
    j.name = joint.name;
    j.geometry = {child.rotation, child.origin, {axis.x / norm, axis.y / norm, axis.z / norm}};
    j.body = body_of(child_link);
    constexpr double inf = std::numeric_limits<double>::infinity();
    j.limits = {-inf, inf, inf, inf};
    if (joint.limits) {
      if (joint.type == urdf::Joint::REVOLUTE)
        j.limits.lower_rad = joint.limits->lower, j.limits.upper_rad = joint.limits->upper;
      if (joint.limits->velocity > 0) j.limits.velocity_rad_s = joint.limits->velocity;
      if (joint.limits->effort > 0) j.limits.effort_N_m = joint.limits->effort;
    }
    if (joint.type == urdf::Joint::REVOLUTE && !joint.limits)
      throw io::input_error(urdf_file, 0, element, "revolute joint without <limit>");
    if (joint.dynamics) {
      j.urdf_damping_N_m_s_per_rad = joint.dynamics->damping;
      j.urdf_friction_N_m = joint.dynamics->friction;
    }
    robot.joints.push_back(j);
    at = {num::identity3(1.0), Vec3::zero()};
  }
  if (robot.joints.empty())
    throw io::input_error(urdf_file, 0, "", "no revolute joint between '" + base_link + "' and '" + tip_link + "'");
  robot.tool = at;
  return robot;
}

RobotDescription load_robot(const std::string& urdf_file, const std::string& base_link, const std::string& tip_link,
                            const std::string& drive_file) {
  RobotDescription robot = load_urdf(urdf_file, base_link, tip_link);
  if (!drive_file.empty()) load_drive_file(drive_file, robot);
  return robot;
}

}  // namespace cograsp::robot
