// A serial chain of 1 to kMaxChainJoints revolute joints whose size is known only once its URDF is
// read: the generic model (firmware/model) compiled for every size, the one that fits chosen when
// the chain is made. Joint vectors are arrays of the largest size; entries past joints() are unused.
#pragma once

#include <Eigen/Core>
#include <array>
#include <utility>
#include <variant>

#include "firmware/model/chain.hpp"
#include "planner_host/robot/robot_description.hpp"

namespace cograsp::robot {

inline constexpr int kMaxChainJoints = 7;
using ChainVector = std::array<double, kMaxChainJoints>;
using Jacobian6xN = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxChainJoints>;

class AnyChain {
 public:
  // Throws io::InputError naming the URDF when the chain has more joints than kMaxChainJoints.
  AnyChain(const RobotDescription& robot, DriveModel drives);

  int joints() const { return static_cast<int>(chain_.index()) + 1; }
  const model::DriveParams<Q>& drive(int j) const;
  // The same chain with the drives' viscous and Coulomb friction set to zero (its inertial part).
  AnyChain without_friction() const;

  // Inverse dynamics (RNEA): the joint torques at (q, q̇, q̈) under `gravity` (base frame) with the
  // tool exerting `tool_wrench` (tool frame) on its environment.
  ChainVector inverse_dynamics(const ChainVector& q, const ChainVector& qd, const ChainVector& qdd,
                               const num::Vec3<double>& gravity, const model::ToolWrench<Q>& tool_wrench = {}) const;
  model::Pose<Q> tool_pose(const ChainVector& q) const;  // in the base frame
  Jacobian6xN jacobian(const ChainVector& q) const;      // base frame, at the tool origin; rows v, ω

  // f(chain) with the chain as the model::Chain<Q, N> it is (N = joints()).
  template <class F>
  decltype(auto) visit(F&& f) const {
    return std::visit(std::forward<F>(f), chain_);
  }

 private:
  template <int... N>
  static std::variant<model::Chain<Q, N + 1>...> variant_of(std::integer_sequence<int, N...>);
  using Variant = decltype(variant_of(std::make_integer_sequence<int, kMaxChainJoints>{}));
  explicit AnyChain(Variant chain) : chain_(std::move(chain)) {}
  Variant chain_;
};

}  // namespace cograsp::robot
