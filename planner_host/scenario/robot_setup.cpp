#include "firmware/model/kinematics.hpp"
#include "planner_host/scenario/scenario.hpp"

namespace cograsp::scenario {

robot::RobotDescription RobotSetup::with_contact_tool() const {
  robot::RobotDescription d = robot;
  d.tool = model::compose(d.tool, tool_in_flange);
  return d;
}

}  // namespace cograsp::scenario
