#include "sim/bench/initial_state.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "firmware/model/jacobian.hpp"
#include "firmware/model/rnea.hpp"
#include "firmware/num/fixed_host.hpp"
#include "firmware/num/lu_solve.hpp"
#include "planner_host/math/so3.hpp"

namespace cograsp::sim {
namespace {

// The configuration that puts robot r's pad at `target` (world), from q.
bool touch(const PlantRobot& r, const Pose& target, std::array<double, 6>& q) {
  for (int it = 0; it < 100; ++it) {
    model::JointVector<double, 6> qv{};
    for (int j = 0; j < 6; ++j) qv[j] = q[j];
    model::ChainKinematics<Q, 6> k{};
    model::forward_kinematics(r.chain, qv, k);
    const Mat3 R = num::mul<double>(r.base_in_world.rotation, k.tool.rotation);
    const Vec3 p = r.base_in_world.origin + r.base_in_world.rotation * k.tool.origin;
    const Vec3 dp = target.origin - p;
    const Vec3 dr = math::log_so3(num::mul<double>(target.rotation, num::transpose(R)));
    if (std::max(std::sqrt(num::dot(dp, dp)), std::sqrt(num::dot(dr, dr))) < 1e-11) return true;
    model::Jacobian<Q, 6> J{};
    model::jacobian(r.chain, k, J);
    num::Matrix<double, 6, 6> A{};
    num::Matrix<double, 6, 1> b{};
    for (int j = 0; j < 6; ++j) {
      const Vec3 lin = r.base_in_world.rotation * J.linear[j], ang = r.base_in_world.rotation * J.angular[j];
      for (int i = 0; i < 3; ++i) A(i, j) = lin[i], A(i + 3, j) = ang[i];
    }
    for (int i = 0; i < 3; ++i) b(i, 0) = dp[i], b(i + 3, 0) = dr[i];
    num::lu_solve(A, b);
    for (int j = 0; j < 6; ++j) q[j] += b(j, 0);
  }
  return false;
}

// (w, x, y, z) of a rotation far from a half turn, as the path's start orientation is.
std::array<double, 4> quaternion(const Mat3& R) {
  const double w = 0.5 * std::sqrt(std::max(0.0, 1 + R.m[0][0] + R.m[1][1] + R.m[2][2]));
  return {w, (R.m[2][1] - R.m[1][2]) / (4 * w), (R.m[0][2] - R.m[2][0]) / (4 * w), (R.m[1][0] - R.m[0][1]) / (4 * w)};
}

}  // namespace

void perturb(PlantSetup& p, double e, std::uint64_t seed) {
  if (e <= 0) return;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto direction = [&] {
    Vec3 d{u(rng), u(rng), u(rng)};
    const double n = std::sqrt(num::dot(d, d));
    return num::scale(1.0 / n, d);
  };
  for (PlantRobot& r : p.robots) {
    r.base_in_world.origin += num::scale(e, direction());
    for (auto& j : r.chain.joints) j.origin += num::scale(0.1 * e * std::abs(u(rng)), direction());
  }
}

std::vector<double> initial_state(const PlantSetup& setup, const planner::PlanScenario& scenario,
                                  const tables::TableInterpolator& table) {
  const scenario::Scenario& grasp = *scenario.grasp();
  std::vector<double> y0(static_cast<std::size_t>(setup.elastic_joints ? Plant::kElasticStates : Plant::kRigidStates),
                         0.0);
  const auto start = scenario.task_model()->object_path().kinematics(0);
  tables::RobotReference first[2];
  table.at_with_joints(0, first);
  for (int r = 0; r < 2; ++r) {
    const scenario::Pose face{num::mul<double>(start.R, grasp.object.grasps[r].R_SE),
                              start.r + start.R * grasp.object.grasps[r].r_SE_m};
    std::array<double, 6> q{};
    for (int j = 0; j < 6; ++j) q[j] = num::to_double(first[r].q[j]);
    if (!touch(setup.robots[r], face, q))
      throw std::runtime_error("sil: no touching start configuration for robot " + std::to_string(r + 1));
    for (int j = 0; j < 6; ++j) y0[r * Plant::kRobotStates + j] = q[j];
  }
  // The faces where the plan has them: a centre of mass off the planned one (the plant's faces
  // seen from it, SilOptions::com_offset_m) starts off the path by as much.
  const Vec3 com = start.r + start.R * (grasp.object.grasps[0].r_SE_m - setup.object.faces[0].origin);
  for (int k = 0; k < 3; ++k) y0[Plant::kObject + k] = com[k];
  const std::array<double, 4> w = quaternion(start.R);
  for (int k = 0; k < 4; ++k) y0[Plant::kObject + 3 + k] = w[k];
  if (setup.elastic_joints) {
    const Plant plant(setup);
    const auto tau = holding_torques(plant, y0.data());
    for (int r = 0; r < 2; ++r)
      for (int j = 0; j < 6; ++j)
        y0[Plant::kMotors + r * Plant::kRobotStates + j] =
            y0[r * Plant::kRobotStates + j] + tau[r][j] / setup.robots[r].gear_stiffness_N_m_per_rad[j];
  }
  return y0;
}

std::array<std::array<double, 6>, 2> holding_torques(const Plant& plant, const double* y) {
  std::array<std::array<double, 6>, 2> tau{};
  for (int r = 0; r < 2; ++r) {
    const PlantRobot& pr = plant.setup().robots[r];
    model::RneaInput<Q, 6> in{};
    for (int j = 0; j < 6; ++j) in.q[j] = y[r * Plant::kRobotStates + j];
    in.gravity = num::transpose_times(pr.base_in_world.rotation, plant.setup().gravity);
    model::ChainKinematics<Q, 6> k{};
    model::forward_kinematics(pr.chain, in.q, k);
    model::JointVector<double, 6> g{};
    model::rnea(pr.chain, k.local, in, g);
    for (int j = 0; j < 6; ++j) tau[r][j] = g[j];
  }
  return tau;
}

}  // namespace cograsp::sim
