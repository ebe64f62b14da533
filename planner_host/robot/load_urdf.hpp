// Loading a serial chain from URDF (urdfdom) and the drive data from its YAML drive file.
#pragma once

#include <string>

#include "planner_host/robot/robot_description.hpp"

namespace cograsp::robot {

// The chain from base_link to tip_link: revolute and continuous joints about any axis, fixed joints
// folded into their neighbours. Throws io::InputError naming the file and the element.
RobotDescription load_urdf(const std::string& urdf_file, const std::string& base_link, const std::string& tip_link);

// Adds the drive data of every joint of `robot` from a drive file (docs/robot-model.md).
void load_drive_file(const std::string& drive_file, RobotDescription& robot);

// Both, the drive file only when its name is not empty.
RobotDescription load_robot(const std::string& urdf_file, const std::string& base_link, const std::string& tip_link,
                            const std::string& drive_file);

}  // namespace cograsp::robot
