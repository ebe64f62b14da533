#include "planner_host/scenario/waypoints_file.hpp"

#include <cmath>
#include <sstream>

#include "planner_host/io/files.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/io/number_text.hpp"

namespace cograsp::scenario {
namespace {

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// The header: which joint each column is, and the unit the file states.
std::vector<int> read_header(const std::string& file, const std::string& line, const robot::RobotDescription& robot,
                             double& to_rad) {
  const std::vector<std::string> head = cells(line);
  std::vector<int> joint_of(head.size(), -1);
  std::vector<bool> seen(robot.joints.size(), false);
  std::string unit;
  for (std::size_t c = 0; c < head.size(); ++c) {
    const std::string where = "column " + std::to_string(c + 1);
    const auto open = head[c].rfind(" [");
    if (open == std::string::npos || head[c].back() != ']')
      throw io::input_error(file, 1, where, "'" + head[c] + "': state the unit, as 'joint_1 [rad]' or 'joint_1 [deg]'");
    const std::string name = head[c].substr(0, open), u = head[c].substr(open + 2, head[c].size() - open - 3);
    if (u != "rad" && u != "deg") throw io::input_error(file, 1, where, "unit '" + u + "': expected rad or deg");
    if (!unit.empty() && u != unit) throw io::input_error(file, 1, where, "mixes " + unit + " and " + u);
    unit = u;
    for (std::size_t j = 0; j < robot.joints.size(); ++j)
      if (robot.joints[j].name == name) joint_of[c] = static_cast<int>(j);
    if (joint_of[c] < 0)
      throw io::input_error(file, 1, where,
                            "'" + name + "' is no joint of the chain " + robot.base_link + " -> " + robot.tip_link +
                                " of " + robot.urdf_file);
    if (seen[joint_of[c]]) throw io::input_error(file, 1, where, "'" + name + "' is named twice");
    seen[joint_of[c]] = true;
  }
  for (std::size_t j = 0; j < robot.joints.size(); ++j)
    if (!seen[j]) throw io::input_error(file, 1, "", "no column for " + robot.joints[j].name);
  to_rad = unit == "deg" ? M_PI / 180 : 1.0;
  return joint_of;
}

}  // namespace

WaypointRows read_waypoints_file(const std::string& file, const robot::RobotDescription& robot) {
  std::istringstream in(io::read_text(file));
  std::string line;
  if (!std::getline(in, line)) throw io::input_error(file, 1, "", "is empty (expected a header of joint names)");
  double to_rad = 1;
  const std::vector<int> joint_of = read_header(file, line, robot, to_rad);
  WaypointRows rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> row = cells(line);
    if (row.size() != joint_of.size())
      throw io::input_error(file, n, "",
                            std::to_string(row.size()) + " values, the header has " + std::to_string(joint_of.size()));
    JointValues q(robot.joints.size(), 0.0);
    for (std::size_t c = 0; c < row.size(); ++c) {
      io::ParsedNumber x;
      if (!io::parse_number(row[c], x))
        throw io::input_error(file, n, "column " + std::to_string(c + 1), "'" + row[c] + "' is not a finite number");
      q[joint_of[c]] = x.value * to_rad;
    }
    rows.q_rad.push_back(q), rows.line.push_back(n);
  }
  return rows;
}

}  // namespace cograsp::scenario
