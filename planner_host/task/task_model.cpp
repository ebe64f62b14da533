#include "planner_host/task/task_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "firmware/model/rnea.hpp"
#include "planner_host/io/input_error.hpp"

namespace cograsp::task {
namespace {

constexpr int kWalkPoints = 1000;  // fine enough to catch a joint limit or a singularity between grid points

std::string fmt(double v, int digits = 4) {
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}

Vec3e eig(const math::Vec3& v) {
  return {v.x, v.y, v.z};
}

Vec6d rnea(const Chain6& c, const Vec6d& q, const Vec6d& qd, const Vec6d& qdd, const math::Vec3& g) {
  Vec6d tau{};
  model::rnea(c, model::RneaInput<Q, 6>{q, qd, qdd, g, {math::Vec3::zero(), math::Vec3::zero()}}, tau);
  return tau;
}

}  // namespace

TaskModel::TaskModel(const scenario::Scenario& s) : scenario_(&s) {
  path_ = std::make_unique<path::ObjectPath>(s.path, s.file);
  for (int r = 0; r < 2; ++r) {
    robots_[r] = std::make_unique<RobotKinematics>(s.robots[r]);
    inertial_[r] = robots_[r]->chain();
    for (auto& d : inertial_[r].drives) d.viscous = d.coulomb_positive = d.coulomb_negative = 0.0;
  }
  Configuration q{robots_[0]->initial_q(), robots_[1]->initial_q()};
  Configuration dq{};
  for (int i = 0; i <= kWalkPoints; ++i) {
    const double si = static_cast<double>(i) / kWalkPoints;
    for (int r = 0; r < 2; ++r) {
      const std::string who = "robot '" + s.robots[r].name + "'";
      // Predict along q' from the previous point, then Newton.
      Vec6d start = q[r];
      if (i > 0)
        for (int j = 0; j < 6; ++j) start[j] += dq[r][j] / kWalkPoints;
      const auto target = tool_target(r, si);
      const IkResult ik = robots_[r]->solve(path::value_of(target), start);
      if (!ik.converged)
        throw io::input_error(s.file, 0, "path",
                              who + ": the contact pose at s = " + fmt(si) + " is out of reach" +
                                  (i == 0 ? " from initial_q (check the base pose, the grasp and initial_q)" : "") +
                                  " (inverse kinematics residual " + fmt(ik.residual, 3) + ")");
      // A jump to another branch shows as a large step between neighbouring points.
      for (int j = 0; j < 6; ++j)
        if (i > 0 && std::abs(ik.q[j] - q[r][j]) > 0.2)
          throw io::input_error(s.file, 0, "path",
                                who + ": " + s.robots[r].robot.joints[j].name + " jumps by " +
                                    fmt(ik.q[j] - q[r][j], 3) + " rad near s = " + fmt(si) +
                                    " (a singularity or an unreachable stretch)");
      const double cond = robots_[r]->condition_number(ik.q);
      if (cond > s.planner.condition_limit)
        throw io::input_error(s.file, 0, "path",
                              who + ": singular configuration at s = " + fmt(si) + " (condition number of J " +
                                  fmt(cond, 4) + " > planner.condition_limit " + fmt(s.planner.condition_limit) + ")");
      for (int j = 0; j < 6; ++j) {
        const auto& l = s.robots[r].robot.joints[j].limits;
        if (ik.q[j] < l.lower_rad || ik.q[j] > l.upper_rad)
          throw io::input_error(s.file, 0, "path",
                                who + ": " + s.robots[r].robot.joints[j].name + " leaves its range [" +
                                    fmt(l.lower_rad) + ", " + fmt(l.upper_rad) + "] rad at s = " + fmt(si) +
                                    " (q = " + fmt(ik.q[j]) + ")");
      }
      q[r] = ik.q;
      dq[r] = robots_[r]->derivatives(target, ik.q).dq;
    }
    walk_.emplace_back(si, q);
  }
}

path::PoseExpansion<path::ObjectPath::kOrder> TaskModel::tool_target(int r, double s) const {
  using J = math::Jet<path::ObjectPath::kOrder>;
  const auto object = path_->expand(s);
  const scenario::Grasp& g = scenario_->object.grasps[r];
  // Contact frame in the object frame, moved by Δx into the object along its normal (x away from it).
  math::Vec3 offset = g.r_SE_m;
  for (int a = 0; a < 3; ++a) offset[a] -= scenario_->contact.penetration_m * g.R_SE.m[a][0];
  path::PoseExpansion<path::ObjectPath::kOrder> t;
  for (int a = 0; a < 3; ++a) {
    t.position[a] = object.position[a];
    for (int b = 0; b < 3; ++b) {
      t.position[a] += offset[b] * object.rotation.m[a][b];
      J rot{};
      for (int c = 0; c < 3; ++c) rot += g.R_SE.m[c][b] * object.rotation.m[a][c];
      t.rotation.m[a][b] = rot;
    }
  }
  return t;
}

Configuration TaskModel::configuration(double s) const {
  const double clamped = std::clamp(s, 0.0, 1.0);
  const int i = static_cast<int>(std::lround(clamped * kWalkPoints));
  Configuration q = walk_[i].second;
  for (int r = 0; r < 2; ++r) {
    q[r] = robots_[r]->solve(path::value_of(tool_target(r, clamped)), q[r]).q;
  }
  return q;
}

PathPoint TaskModel::at(double s) const {
  return at(s, configuration(s));
}

PathPoint TaskModel::at(double s, const Configuration& near) const {
  const scenario::Scenario& sc = *scenario_;
  PathPoint p;
  p.s = s;
  p.object = path_->kinematics(s);
  const ObjectWrenchCoefficients ow = object_wrench(
      p.object, sc.object.mass_kg,
      [&] {
        Eigen::Matrix3d I;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) I(i, j) = sc.object.inertia_kg_m2.m[i][j];
        return I;
      }(),
      eig(sc.gravity_m_s2));
  // Grasp geometry in the world: r_SEi = R_S r_SEi(body).
  std::array<Vec3e, 2> r_SE;
  for (int r = 0; r < 2; ++r) r_SE[r] = eig(p.object.R * sc.object.grasps[r].r_SE_m);
  const auto A = distribute(ow.a_half, r_SE[0], r_SE[1]);
  const auto B = distribute(ow.b, r_SE[0], r_SE[1]);
  const auto C = distribute(ow.c, r_SE[0], r_SE[1]);
  // Prestress along the line between the contacts: end effector 2 pushes towards contact 1 (21).
  const Vec3e f_I = sc.contact.grasp_force_N * (r_SE[0] - r_SE[1]).normalized();
  const auto H = internal_wrenches(f_I, Vec3e::Zero(), r_SE[0], r_SE[1]);

  for (int r = 0; r < 2; ++r) {
    RobotCoefficients& rc = p.robots[r];
    const RobotKinematics& rk = *robots_[r];
    const auto target = tool_target(r, s);
    const Vec6d q = rk.solve(path::value_of(target), near[r]).q;
    rc.joint = rk.derivatives(target, q);
    rc.hA = A[r];
    rc.hB = B[r];
    rc.hC = C[r] + H[r];

    // Gravity in the robot's base frame.
    const auto& RB = sc.robots[r].base_in_world.rotation;
    const math::Vec3 g_base = num::transpose_times(RB, sc.gravity_m_s2);
    const Vec6d zero{};
    const Vec6d Mq1 = rnea(inertial_[r], q, zero, rc.joint.dq, math::Vec3::zero());
    const Vec6d b_robot = rnea(inertial_[r], q, rc.joint.dq, rc.joint.ddq, math::Vec3::zero());
    const Vec6d c_robot = rnea(inertial_[r], q, zero, zero, g_base);
    const Mat66 JT = rk.jacobian_world(q).transpose();
    const Vec6 tA = JT * rc.hA, tB = JT * rc.hB, tC = JT * rc.hC;
    const auto& drives = rk.chain().drives;
    for (int j = 0; j < 6; ++j) {
      const double sgn = (rc.joint.dq[j] > 0) - (rc.joint.dq[j] < 0);
      const double coulomb = sgn > 0 ? drives[j].coulomb_positive : (sgn < 0 ? drives[j].coulomb_negative : 0.0);
      rc.a[j] = 0.5 * Mq1[j] + tA(j);
      rc.b[j] = b_robot[j] + tB(j);
      rc.c[j] = c_robot[j] + tC(j) + coulomb;
      rc.d[j] = drives[j].viscous * rc.joint.dq[j];
    }
    // Contact frame axes in the world; f_N presses (positive), x points away from the object (25).
    const math::Mat3 RE = num::mul<double>(p.object.R, sc.object.grasps[r].R_SE);
    const Vec3e x(RE.m[0][0], RE.m[1][0], RE.m[2][0]), y(RE.m[0][1], RE.m[1][1], RE.m[2][1]),
        zc(RE.m[0][2], RE.m[1][2], RE.m[2][2]);
    auto component = [&](const Vec3e& axis, double sign) {
      return ForceCoefficients{sign * axis.dot(rc.hA.head<3>()), sign * axis.dot(rc.hB.head<3>()),
                               sign * axis.dot(rc.hC.head<3>())};
    };
    rc.normal = component(x, -1.0);
    rc.tangential1 = component(y, 1.0);
    rc.tangential2 = component(zc, 1.0);
    friction_cone_coefficients(rc, sc.contact.friction_coefficient);

    for (int j = 0; j < 6; ++j) {
      p.power_a += rc.a[j] * rc.joint.dq[j];
      p.power_b += rc.b[j] * rc.joint.dq[j];
      p.power_c += rc.c[j] * rc.joint.dq[j];
      p.power_d += rc.d[j] * rc.joint.dq[j];
    }
  }
  return p;
}

std::vector<PathPoint> TaskModel::grid(int n) const {
  std::vector<PathPoint> g;
  for (int k = 0; k < n; ++k) g.push_back(at(static_cast<double>(k) / (n - 1)));
  return g;
}

}  // namespace cograsp::task
