#include "planner_host/planner/joint_trajectory_export.hpp"

#include <cmath>

namespace cograsp::planner {
namespace {

nlohmann::json time_from_start(double t) {
  const long long ns = std::llround(t * 1e9);  // the samples' times are whole nanoseconds
  return {{"sec", ns / 1000000000LL}, {"nanosec", ns % 1000000000LL}};
}

}  // namespace

nlohmann::json joint_trajectories(const PlanTask& task, const TrajectoryTable& table) {
  nlohmann::json out = nlohmann::json::array();
  const std::size_t width = table.header.size();
  for (int r = 0; r < task.robots(); ++r) {
    const robot::RobotDescription& d = task.robot(r).robot;
    nlohmann::json names = nlohmann::json::array();
    for (const auto& j : d.joints) names.push_back(j.name);
    nlohmann::json points = nlohmann::json::array();
    for (std::size_t i = 0; i < table.samples(); ++i) {
      const double* row = table.values.data() + i * width;
      const auto block = [&](int b) {
        std::vector<double> v(table.layout.joints);
        for (int j = 0; j < table.layout.joints; ++j) v[j] = row[table.layout.joint_column(r, b, j)];
        return v;
      };
      points.push_back({{"positions", block(0)},
                        {"velocities", block(1)},
                        {"accelerations", block(2)},
                        {"effort", block(4)},
                        {"time_from_start", time_from_start(row[0])}});
    }
    out.push_back({{"header", {{"stamp", {{"sec", 0}, {"nanosec", 0}}}, {"frame_id", d.base_link}}},
                   {"joint_names", names},
                   {"points", points}});
  }
  return out;
}

}  // namespace cograsp::planner
