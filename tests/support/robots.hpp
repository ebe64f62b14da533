// Test helpers: the shipped robots as chains, random states within their limits.
#pragma once

#include <random>
#include <string>

#include "firmware/num/scalar_double.hpp"
#include "planner_host/robot/load_urdf.hpp"

namespace cograsp::test {

inline std::string source_path(const std::string& relative) {
  return std::string(COGRASP_SOURCE_DIR) + "/" + relative;
}

inline robot::RobotDescription racer3() {
  return robot::load_robot(source_path("examples/robots/racer3.urdf"), "base_link", "flange",
                           source_path("examples/robots/racer3.drives.yaml"));
}

inline robot::RobotDescription puma560() {
  return robot::load_robot(source_path("examples/robots/puma560.urdf"), "base_link", "flange",
                           source_path("examples/robots/puma560.drives.yaml"));
}

using Q = model::DoubleQuantities;
using Chain6 = model::Chain<Q, 6>;
using Vec6 = model::JointVector<double, 6>;

// A joint vector uniformly within ±limit (or within the joint range when finite and tighter).
inline Vec6 random_vector(std::mt19937& rng, double limit) {
  std::uniform_real_distribution<double> u(-limit, limit);
  Vec6 v{};
  for (double& x : v) x = u(rng);
  return v;
}

inline Vec6 random_configuration(std::mt19937& rng, const robot::RobotDescription& robot) {
  Vec6 q{};
  for (int i = 0; i < 6; ++i) {
    const auto& l = robot.joints[i].limits;
    std::uniform_real_distribution<double> u(std::max(l.lower_rad, -3.14), std::min(l.upper_rad, 3.14));
    q[i] = u(rng);
  }
  return q;
}

}  // namespace cograsp::test
