#include "planner_host/task/task_inertia.hpp"

#include <cmath>

#include "firmware/model/task_space.hpp"
#include "firmware/num/scalar_double.hpp"

namespace cograsp::task {

std::array<double, 6> inverse_root_task_inertia(const model::Chain<model::DoubleQuantities, 6>& chain,
                                                const std::array<double, 6>& q) {
  model::JointVector<double, 6> qv{};
  for (int j = 0; j < 6; ++j) qv[j] = q[j];
  model::ChainKinematics<model::DoubleQuantities, 6> k{};
  model::forward_kinematics(chain, qv, k);
  model::Jacobian<model::DoubleQuantities, 6> J{};
  model::jacobian(chain, k, J);
  num::Matrix<double, 6, 6> Jinv{};
  model::inverse_jacobian(model::jacobian_matrix<double>(J), Jinv);
  const num::Mat3<double>& R = k.tool.rotation;
  num::Matrix<double, 6, 6> JEinv{};
  for (int i = 0; i < 6; ++i)
    for (int b = 0; b < 2; ++b)
      for (int col = 0; col < 3; ++col)
        for (int m = 0; m < 3; ++m) JEinv(i, 3 * b + col) += Jinv(i, 3 * b + m) * R.m[m][col];
  model::JointMatrix<double, 6> M{};
  model::mass_matrix(chain, k.local, M);
  const auto d = model::task_space_mass_diagonal<double, double, double, double>(JEinv, M);
  std::array<double, 6> out{};
  for (int i = 0; i < 3; ++i) out[i] = 1 / std::sqrt(d.linear[i]), out[i + 3] = 1 / std::sqrt(d.angular[i]);
  return out;
}

}  // namespace cograsp::task
