#include "planner_host/planner/task_problem.hpp"

#include "planner_host/planner/robot_limits.hpp"

namespace cograsp::planner {

Sample task_sample(const task::PathPoint& p, double mu) {
  Sample x;
  x.s = p.s;
  for (int r = 0; r < 2; ++r) {
    const task::RobotCoefficients& c = p.robots[r];
    for (int j = 0; j < 6; ++j)
      x.joints[6 * r + j] = {c.joint.dq[j], c.joint.ddq[j], c.joint.dddq[j], c.a[j], c.b[j], c.c[j], c.d[j]};
    x.contacts[r] = {c.normal.a,      c.normal.b,      c.normal.c,      c.tangential1.a, c.tangential1.b,
                     c.tangential1.c, c.tangential2.a, c.tangential2.b, c.tangential2.c, mu};
  }
  x.a_P = p.power_a, x.b_P = p.power_b, x.c_P = p.power_c, x.d_P = p.power_d;
  return x;
}

Problem build_task_problem(const task::TaskModel& model, int N_s, int N_ch) {
  const scenario::Scenario& s = model.scenario();
  Problem p;
  p.n_joints = 12;
  p.n_contacts = 2;
  p.N_s = N_s;
  p.N_ch = N_ch;
  p.has_power = true;
  p.power_min = s.power_min_W;
  p.power_max = s.power_max_W;
  p.normal_min = s.contact.normal_force_min_N;
  p.normal_max = s.contact.normal_force_max_N;
  for (int r = 0; r < 2; ++r) {
    const scenario::RobotSetup& rs = s.robots[r];
    p.contact_names.push_back("robot '" + rs.name + "'");
    for (const JointLimit& l : robot_limits(rs)) p.limits.push_back(l);
  }
  const int n = (N_s - 1) * N_ch + 1;
  p.samples.reserve(n);
  task::Configuration near = model.configuration(0.0);
  for (int i = 0; i < n; ++i) {
    const double si = static_cast<double>(i) / (n - 1);
    const task::PathPoint pt = model.at(si, near);
    for (int r = 0; r < 2; ++r) near[r] = pt.robots[r].joint.q;
    p.samples.push_back(task_sample(pt, s.contact.friction_coefficient));
  }
  return p;
}

}  // namespace cograsp::planner
