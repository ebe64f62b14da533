#include "planner_host/planner/task_problem.hpp"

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
  x.pa = p.power_a, x.pb = p.power_b, x.pc = p.power_c, x.pd = p.power_d;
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
    for (int j = 0; j < 6; ++j) {
      JointLimit l;
      l.robot = rs.name;
      l.joint = rs.robot.joints[j].name;
      l.velocity = rs.limits.velocity_rad_s[j];
      l.acceleration = rs.limits.acceleration_rad_s2[j];
      l.jerk = rs.limits.jerk_rad_s3[j];
      // The motor characteristic at its own points (constant: a single point).
      if (rs.limits.torque_from_drives) {
        for (const auto& pt : rs.robot.joints[j].drive.torque_speed) {
          l.torque.speed.push_back(pt.speed_rad_s);
          l.torque.torque.push_back(model.torque_limit(r, j, pt.speed_rad_s));
        }
      } else {
        l.torque.speed = {0.0};
        l.torque.torque = {rs.limits.torque_N_m[j]};
      }
      p.limits.push_back(l);
    }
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
