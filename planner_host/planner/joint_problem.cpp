#include "planner_host/planner/joint_problem.hpp"
#include "planner_host/planner/path_fit.hpp"

#include "planner_host/planner/robot_limits.hpp"

#include <cmath>

#include "firmware/model/rnea.hpp"

namespace cograsp::planner {

JointPath::JointPath(const scenario::JointScenario& s)
    : waypoints_(s.waypoints_rad), linear_(s.interpolation == "linear") {
  if (linear_) return;
  std::vector<scenario::Vec6> knots = waypoints_;
  if (s.fit_tolerance_rad > 0) {  // a dense path: the fewest waypoints whose spline stays within it
    const PathFit fit = fit_path(waypoints_, s.fit_tolerance_rad);
    knots.clear();
    for (std::size_t i : fit.kept) knots.push_back(waypoints_[i]);
    deviation_rad_ = fit.deviation_rad;
  }
  knots_used_ = knots.size();
  JointSpline sp = spline_through(knots);
  first_ = std::move(sp.first), second_ = std::move(sp.second);
}

task::JointPathPoint JointPath::at(double s) const {
  task::JointPathPoint p;
  if (linear_) {
    for (int j = 0; j < 6; ++j) {
      p.q[j] = waypoints_[0][j] + s * (waypoints_[1][j] - waypoints_[0][j]);
      p.dq[j] = waypoints_[1][j] - waypoints_[0][j];
    }
    return p;
  }
  const auto a = first_->expand<3>(s), b = second_->expand<3>(s);
  for (int j = 0; j < 6; ++j) {
    const auto& e = j < 3 ? a[j] : b[j - 3];
    p.q[j] = e.derivative(0), p.dq[j] = e.derivative(1), p.ddq[j] = e.derivative(2), p.dddq[j] = e.derivative(3);
  }
  return p;
}

Sample joint_sample(const scenario::JointScenario& s, const task::Chain6& chain, const task::JointPathPoint& jp) {
  Sample x;
  task::Chain6 inertial = chain;
  for (auto& d : inertial.drives) d.viscous = d.coulomb_positive = d.coulomb_negative = 0.0;
  const math::Vec3 g = num::transpose_times(s.robot.base_in_world.rotation, s.gravity_m_s2);
  auto rnea = [](const task::Chain6& c, const task::Vec6d& q, const task::Vec6d& qd, const task::Vec6d& qdd,
                 math::Vec3 gravity) {
    task::Vec6d tau{};
    model::rnea(c, model::RneaInput<task::Q, 6>{q, qd, qdd, gravity, {math::Vec3::zero(), math::Vec3::zero()}}, tau);
    return tau;
  };
  const task::Vec6d zero{};
  const task::Vec6d Mq1 = rnea(inertial, jp.q, zero, jp.dq, math::Vec3::zero());
  const task::Vec6d b = rnea(inertial, jp.q, jp.dq, jp.ddq, math::Vec3::zero());
  const task::Vec6d c = rnea(inertial, jp.q, zero, zero, g);
  for (int j = 0; j < 6; ++j) {
    const auto& d = chain.drives[j];
    const double coulomb = jp.dq[j] > 0 ? d.coulomb_positive : (jp.dq[j] < 0 ? d.coulomb_negative : 0.0);
    x.joints[j] = {jp.dq[j], jp.ddq[j], jp.dddq[j], 0.5 * Mq1[j], b[j], c[j] + coulomb, d.viscous * jp.dq[j]};
    x.a_P += x.joints[j].a_Q * jp.dq[j];
    x.b_P += x.joints[j].b_Q * jp.dq[j];
    x.c_P += x.joints[j].c_Q * jp.dq[j];
    x.d_P += x.joints[j].d_Q * jp.dq[j];
  }
  return x;
}

Problem build_joint_problem(const scenario::JointScenario& s, const JointPath& path, int N_s, int N_ch) {
  Problem p;
  p.n_joints = 6;
  p.N_s = N_s;
  p.N_ch = N_ch;
  p.has_power = s.has_power;
  p.power_min = s.power_min_W;
  p.power_max = s.power_max_W;
  const task::RobotKinematics rk(s.robot);
  p.limits = robot_limits(s.robot);
  const int n = (N_s - 1) * N_ch + 1;
  for (int i = 0; i < n; ++i) {
    const double si = static_cast<double>(i) / (n - 1);
    Sample x = joint_sample(s, rk.chain(), path.at(si));
    x.s = si;
    p.samples.push_back(x);
  }
  return p;
}

}  // namespace cograsp::planner
