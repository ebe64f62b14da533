// One robot's joint path at a path parameter s: q(s) and its derivatives q', q'', q''' with
// respect to s, for a chain of any supported size (the cooperative grasp's arms have 6 joints, a
// joint-space path's 1 to 7).
#pragma once

#include "planner_host/robot/any_chain.hpp"
#include "planner_host/task/robot_kinematics.hpp"

namespace cograsp::planner {

struct JointMotion {
  int joints = 0;  // entries used of each vector
  robot::ChainVector q{}, dq{}, ddq{}, dddq{};
};

// A grasping arm's joint path point (6 joints).
inline JointMotion joint_motion(const task::JointPathPoint& p) {
  JointMotion m;
  m.joints = static_cast<int>(p.q.size());
  for (int j = 0; j < m.joints; ++j) m.q[j] = p.q[j], m.dq[j] = p.dq[j], m.ddq[j] = p.ddq[j], m.dddq[j] = p.dddq[j];
  return m;
}

}  // namespace cograsp::planner
