#include "planner_host/planner/joint_problem.hpp"

#include "planner_host/planner/robot_limits.hpp"

namespace cograsp::planner {

JointPath::JointPath(const scenario::JointScenario& s) : waypoints_(s.waypoints_rad), joints_(s.robot.joints()) {
  if (s.interpolation == "linear") return;
  std::vector<scenario::JointValues> knots = waypoints_;
  if (s.fit_tolerance_rad > 0) {  // a dense path: the fewest waypoints whose spline stays within it
    const PathFit fit = fit_path(waypoints_, s.fit_tolerance_rad);
    knots.clear();
    for (std::size_t i : fit.kept) knots.push_back(waypoints_[i]);
    deviation_rad_ = fit.deviation_rad;
  }
  knots_used_ = knots.size();
  spline_ = spline_through(knots);
}

JointMotion JointPath::at(double s) const {
  if (spline_) return spline_->motion(s);
  JointMotion p;
  p.joints = joints_;
  for (int j = 0; j < joints_; ++j) {
    p.q[j] = waypoints_[0][j] + s * (waypoints_[1][j] - waypoints_[0][j]);
    p.dq[j] = waypoints_[1][j] - waypoints_[0][j];
  }
  return p;
}

JointModel::JointModel(const scenario::JointScenario& s)
    : chain(s.robot.robot, robot::DriveModel::with_drives),
      inertial(chain.without_friction()),
      gravity_in_base(num::transpose_times(s.robot.base_in_world.rotation, s.gravity_m_s2)) {}

Sample joint_sample(const JointModel& m, const JointMotion& jp) {
  Sample x;
  const robot::ChainVector zero{};
  const num::Vec3<double> none = num::Vec3<double>::zero();
  const robot::ChainVector Mq1 = m.inertial.inverse_dynamics(jp.q, zero, jp.dq, none);
  const robot::ChainVector b = m.inertial.inverse_dynamics(jp.q, jp.dq, jp.ddq, none);
  const robot::ChainVector c = m.inertial.inverse_dynamics(jp.q, zero, zero, m.gravity_in_base);
  for (int j = 0; j < jp.joints; ++j) {
    const auto& d = m.chain.drive(j);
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
  p.n_joints = path.joints();
  p.N_s = N_s;
  p.N_ch = N_ch;
  p.has_power = s.has_power;
  p.power_min = s.power_min_W;
  p.power_max = s.power_max_W;
  const JointModel model(s);
  p.limits = robot_limits(s.robot);
  const int n = (N_s - 1) * N_ch + 1;
  for (int i = 0; i < n; ++i) {
    const double si = static_cast<double>(i) / (n - 1);
    Sample x = joint_sample(model, path.at(si));
    x.s = si;
    p.samples.push_back(x);
  }
  return p;
}

}  // namespace cograsp::planner
