#include "planner_host/robot/any_chain.hpp"

#include <utility>

#include "firmware/model/jacobian.hpp"
#include "firmware/model/rnea.hpp"
#include "firmware/num/scalar_double.hpp"
#include "planner_host/io/input_error.hpp"

namespace cograsp::robot {
namespace {

template <int N>
model::JointVector<double, N> head(const ChainVector& v) {
  model::JointVector<double, N> out{};
  for (int i = 0; i < N; ++i) out[i] = v[i];
  return out;
}

template <int N>
ChainVector padded(const model::JointVector<double, N>& v) {
  ChainVector out{};
  for (int i = 0; i < N; ++i) out[i] = v[i];
  return out;
}

// The chain of robot's size, as the variant's alternative index n - 1.
template <class Variant, int... N>
Variant make_sized(const RobotDescription& robot, DriveModel drives, std::integer_sequence<int, N...>) {
  const int n = static_cast<int>(robot.joints.size());
  Variant out;
  ((n == N + 1 ? (out = make_chain<N + 1>(robot, drives), true) : false) || ...);
  return out;
}

}  // namespace

AnyChain::AnyChain(const RobotDescription& robot, DriveModel drives) {
  const int n = static_cast<int>(robot.joints.size());
  if (n < 1 || n > kMaxChainJoints)
    throw io::input_error(robot.urdf_file, 0, "",
                          "the chain " + robot.base_link + " -> " + robot.tip_link + " has " + std::to_string(n) +
                              " joints; 1 to " + std::to_string(kMaxChainJoints) + " are supported");
  chain_ = make_sized<Variant>(robot, drives, std::make_integer_sequence<int, kMaxChainJoints>{});
}

const model::DriveParams<Q>& AnyChain::drive(int j) const {
  return std::visit([j](const auto& c) -> const model::DriveParams<Q>& { return c.drives[j]; }, chain_);
}

AnyChain AnyChain::without_friction() const {
  Variant inertial = chain_;
  std::visit(
      [](auto& c) {
        for (auto& d : c.drives) d.viscous = d.coulomb_positive = d.coulomb_negative = 0.0;
      },
      inertial);
  return AnyChain(std::move(inertial));
}

ChainVector AnyChain::inverse_dynamics(const ChainVector& q, const ChainVector& qd, const ChainVector& qdd,
                                       const num::Vec3<double>& gravity,
                                       const model::ToolWrench<Q>& tool_wrench) const {
  return std::visit(
      [&](const auto& c) {
        constexpr int N = std::decay_t<decltype(c)>::dof;
        model::JointVector<double, N> tau{};
        model::rnea(c, model::RneaInput<Q, N>{head<N>(q), head<N>(qd), head<N>(qdd), gravity, tool_wrench}, tau);
        return padded<N>(tau);
      },
      chain_);
}

model::Pose<Q> AnyChain::tool_pose(const ChainVector& q) const {
  return std::visit(
      [&](const auto& c) {
        constexpr int N = std::decay_t<decltype(c)>::dof;
        model::ChainKinematics<Q, N> k{};
        model::forward_kinematics(c, head<N>(q), k);
        return k.tool;
      },
      chain_);
}

Jacobian6xN AnyChain::jacobian(const ChainVector& q) const {
  return std::visit(
      [&](const auto& c) {
        constexpr int N = std::decay_t<decltype(c)>::dof;
        model::ChainKinematics<Q, N> k{};
        model::forward_kinematics(c, head<N>(q), k);
        model::Jacobian<Q, N> J{};
        model::jacobian(c, k, J);
        Jacobian6xN out(6, N);
        for (int j = 0; j < N; ++j)
          out.col(j) << J.linear[j].x, J.linear[j].y, J.linear[j].z, J.angular[j].x, J.angular[j].y, J.angular[j].z;
        return out;
      },
      chain_);
}

}  // namespace cograsp::robot
