#include "planner_host/robot/robot_description.hpp"

#include <cmath>
#include <stdexcept>

#include "firmware/num/scalar_double.hpp"

namespace cograsp::robot {

double torque_limit(const JointDescription& joint, double qd_rad_s) {
  const auto& curve = joint.drive.torque_speed;
  if (curve.empty()) return joint.limits.effort_N_m;
  const double v = std::abs(qd_rad_s);
  if (v >= curve.back().speed_rad_s) return curve.back().torque_N_m;
  std::size_t k = 1;
  while (curve[k].speed_rad_s < v) ++k;
  const TorqueSpeedPoint& a = curve[k - 1];
  const TorqueSpeedPoint& b = curve[k];
  return a.torque_N_m + (b.torque_N_m - a.torque_N_m) * (v - a.speed_rad_s) / (b.speed_rad_s - a.speed_rad_s);
}

template <int N>
model::Chain<Q, N> make_chain(const RobotDescription& robot, DriveModel drives) {
  if (static_cast<int>(robot.joints.size()) != N)
    throw std::logic_error("make_chain<" + std::to_string(N) + ">: robot has " + std::to_string(robot.joints.size()) +
                           " joints");
  model::Chain<Q, N> chain{};
  for (int i = 0; i < N; ++i) {
    const JointDescription& j = robot.joints[i];
    chain.joints[i] = j.geometry;
    chain.joints[i].principal = model::principal_axis(chain.joints[i].axis);
    chain.bodies[i] = j.body;
    model::DriveParams<Q>& d = chain.drives[i];
    d = {1.0, 0.0, 0.0, 0.0, 0.0};
    if (drives == DriveModel::with_drives) {
      // Referred to the joint side: J_m G^2, B G^2, T_c |G|, plus the URDF's joint-side <dynamics>.
      const double G = j.has_drive ? j.drive.gear_ratio : 1.0;
      const DriveData& dd = j.drive;
      d.gear_ratio = G;
      d.rotor_inertia = j.has_drive ? dd.rotor_inertia_kg_m2 * G * G : 0.0;
      d.viscous = (j.has_drive ? dd.viscous_N_m_s_per_rad * G * G : 0.0) + j.urdf_damping_N_m_s_per_rad;
      d.coulomb_positive = (j.has_drive ? dd.coulomb_positive_N_m * std::abs(G) : 0.0) + j.urdf_friction_N_m;
      d.coulomb_negative = (j.has_drive ? dd.coulomb_negative_N_m * std::abs(G) : 0.0) - j.urdf_friction_N_m;
    }
  }
  chain.tool = robot.tool;
  return chain;
}

#define COGRASP_INSTANTIATE(N) template model::Chain<Q, N> make_chain<N>(const RobotDescription&, DriveModel);
COGRASP_INSTANTIATE(1)
COGRASP_INSTANTIATE(2)
COGRASP_INSTANTIATE(3)
COGRASP_INSTANTIATE(4)
COGRASP_INSTANTIATE(5)
COGRASP_INSTANTIATE(6)
COGRASP_INSTANTIATE(7)
#undef COGRASP_INSTANTIATE

}  // namespace cograsp::robot
