// The task model on the paper's scenario: IK along the path, derivatives against finite
// differences, and the coefficients of (31)–(37) against an independent evaluation of the robots'
// and the object's dynamics on time-parameterised trajectories.
// Tolerances: closed forms to rounding (1e-12, 1e-9); the independent evaluation takes another
// order of operations through the same quantities (1e-8 relative); the finite differences are
// bounded by their truncation error, growing with the order (1e-6 ... 1e-4).
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/model/rnea.hpp"
#include "planner_host/scenario/scenario.hpp"
#include "planner_host/task/task_model.hpp"
#include "tests/support/robots.hpp"

namespace cograsp::task {
namespace {

class PaperTask : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new scenario::Scenario(scenario::load_scenario(test::source_path("examples/paper_moderate.yaml")));
    model_ = new TaskModel(*scenario_);
  }
  static void TearDownTestSuite() {
    delete model_;
    delete scenario_;
  }
  static scenario::Scenario* scenario_;
  static TaskModel* model_;
};
scenario::Scenario* PaperTask::scenario_ = nullptr;
TaskModel* PaperTask::model_ = nullptr;

// The paper plans with μ = 0.9 tan 28°; the contact itself (and so the SIL plant) has tan 28°.
TEST_F(PaperTask, ThePlanKeepsItsFrictionMarginToTheContactsOwnCoefficient) {
  const double rho = 28 * std::acos(-1.0) / 180;
  EXPECT_NEAR(scenario_->contact.physical_friction_coefficient, std::tan(rho), 1e-12);
  EXPECT_NEAR(scenario_->contact.friction_coefficient, 0.9 * std::tan(rho), 1e-12);
}

TEST_F(PaperTask, InverseKinematicsReproducesTheContactPosesAlongThePath) {
  for (int i = 0; i <= 200; ++i) {
    const double s = i / 200.0;
    const Configuration q = model_->configuration(s);
    for (int r = 0; r < 2; ++r) {
      const scenario::Pose want = path::value_of(model_->tool_target(r, s));
      const scenario::Pose got = model_->robot(r).tool_in_world(q[r]);
      const math::Vec3 d = got.origin - want.origin;
      EXPECT_LT(std::sqrt(num::dot(d, d)), 1e-10) << "robot " << r << " s " << s;
      EXPECT_LT(math::rotation_angle_between(got.rotation, want.rotation), 1e-10) << "robot " << r << " s " << s;
    }
  }
}

TEST_F(PaperTask, JointPathDerivativesMatchFiniteDifferences) {
  const double h = 1e-4;
  for (double s = 0.03; s < 0.98; s += 0.0617) {
    const PathPoint p = model_->at(s), pp = model_->at(s + h), pm = model_->at(s - h);
    for (int r = 0; r < 2; ++r)
      for (int j = 0; j < 6; ++j) {
        const auto &c = p.robots[r].joint, &cp = pp.robots[r].joint, &cm = pm.robots[r].joint;
        EXPECT_NEAR(c.dq[j], (cp.q[j] - cm.q[j]) / (2 * h), 1e-6 * (1 + std::abs(c.dq[j])));
        EXPECT_NEAR(c.ddq[j], (cp.dq[j] - cm.dq[j]) / (2 * h), 1e-5 * (1 + std::abs(c.ddq[j])));
        EXPECT_NEAR(c.dddq[j], (cp.ddq[j] - cm.ddq[j]) / (2 * h), 1e-4 * (1 + std::abs(c.dddq[j])));
      }
  }
}

// An independent evaluation at (s, z, z'): the object's Newton–Euler equations (17) in time, the
// general G-weighted pseudoinverse and V h_I for the end-effector wrenches, and RNEA with the full
// drive model at q̇ = q'√z, q̈ = q''z + ½q'z' (2) with the tool wrench.
struct Direct {
  std::array<Vec6d, 2> tau;
  std::array<Vec6, 2> h;
  std::array<double, 2> fN, fT1, fT2;
  double power = 0;
};

Direct direct(const TaskModel& m, const PathPoint& p, double z, double dz) {
  const scenario::Scenario& sc = m.scenario();
  const auto& k = p.object;
  const double rz = std::sqrt(z);
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = k.R.m[i][j];
  Eigen::Matrix3d Ib;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Ib(i, j) = sc.object.inertia_kg_m2.m[i][j];
  const Eigen::Matrix3d Theta = R * Ib * R.transpose();
  const Vec3e acc = Vec3e(k.ddr.x, k.ddr.y, k.ddr.z) * z + 0.5 * Vec3e(k.dr.x, k.dr.y, k.dr.z) * dz;
  const Vec3e w = Vec3e(k.omega.x, k.omega.y, k.omega.z) * rz;
  const Vec3e dw = Vec3e(k.domega.x, k.domega.y, k.domega.z) * z + 0.5 * Vec3e(k.omega.x, k.omega.y, k.omega.z) * dz;
  const Vec3e g(sc.gravity_m_s2.x, sc.gravity_m_s2.y, sc.gravity_m_s2.z);
  Vec6 h_S;
  h_S << sc.object.mass_kg * (acc - g), Theta * dw + w.cross(Theta * w);
  const Vec3e r1 = R * Vec3e(sc.object.grasps[0].r_SE_m.x, sc.object.grasps[0].r_SE_m.y, sc.object.grasps[0].r_SE_m.z);
  const Vec3e r2 = R * Vec3e(sc.object.grasps[1].r_SE_m.x, sc.object.grasps[1].r_SE_m.y, sc.object.grasps[1].r_SE_m.z);
  const auto W = grasp_matrix(r1, r2);
  const auto G = grasp_weighting();
  Vec6 h_I;
  h_I << sc.contact.grasp_force_N * (r1 - r2).normalized(), Vec3e::Zero();
  const Eigen::Matrix<double, 12, 1> h12 =
      G * W.transpose() * (W * G * W.transpose()).inverse() * h_S + grasp_null_space(r1, r2) * h_I;
  Direct d;
  for (int r = 0; r < 2; ++r) {
    const auto& jp = p.robots[r].joint;
    model::RneaInput<Q, 6> in{};
    for (int j = 0; j < 6; ++j) {
      in.q[j] = jp.q[j];
      in.qd[j] = jp.dq[j] * rz;
      in.qdd[j] = jp.ddq[j] * z + 0.5 * jp.dq[j] * dz;
    }
    const auto& B = sc.robots[r].base_in_world;
    in.gravity = num::transpose_times(B.rotation, sc.gravity_m_s2);
    d.h[r] = h12.segment<6>(6 * r);
    const scenario::Pose tool = m.robot(r).tool_in_world(jp.q);
    const math::Vec3 f{d.h[r](0), d.h[r](1), d.h[r](2)}, mo{d.h[r](3), d.h[r](4), d.h[r](5)};
    in.tool_wrench = {num::transpose_times(tool.rotation, f), num::transpose_times(tool.rotation, mo)};
    model::rnea(m.robot(r).chain(), in, d.tau[r]);
    for (int j = 0; j < 6; ++j) d.power += d.tau[r][j] * in.qd[j];
    const math::Mat3 RE = num::mul<double>(k.R, sc.object.grasps[r].R_SE);
    d.fN[r] = -(RE.m[0][0] * f.x + RE.m[1][0] * f.y + RE.m[2][0] * f.z);
    d.fT1[r] = RE.m[0][1] * f.x + RE.m[1][1] * f.y + RE.m[2][1] * f.z;
    d.fT2[r] = RE.m[0][2] * f.x + RE.m[1][2] * f.y + RE.m[2][2] * f.z;
  }
  return d;
}

TEST_F(PaperTask, CoefficientsReproduceTorquesWrenchesPowerAndForcesOnSmoothSpeedProfiles) {
  // Several smooth z(s) (z = ṡ² > 0 inside the path), each checked at many s.
  const std::vector<std::pair<std::function<double(double)>, std::function<double(double)>>> profiles = {
      {[](double s) { return 4 * s * (1 - s) + 0.01; }, [](double s) { return 4 - 8 * s; }},
      {[](double s) { return 9 * std::pow(std::sin(M_PI * s), 2) + 0.1; },
       [](double s) { return 18 * M_PI * std::sin(M_PI * s) * std::cos(M_PI * s); }},
      {[](double s) { return 2.0 + std::cos(3 * s); }, [](double s) { return -3 * std::sin(3 * s); }},
  };
  const double mu = scenario_->contact.friction_coefficient;
  for (const auto& [z_of, dz_of] : profiles)
    for (double s = 0.0; s <= 1.0; s += 0.049) {
      const PathPoint p = model_->at(s);
      const double z = z_of(s), dz = dz_of(s);
      const Direct d = direct(*model_, p, z, dz);
      const double rz = std::sqrt(z);
      for (int r = 0; r < 2; ++r) {
        const Vec6d tau = p.torque(r, z, dz);
        for (int j = 0; j < 6; ++j) EXPECT_NEAR(tau[j], d.tau[r][j], 1e-8 * (1 + std::abs(d.tau[r][j]))) << "s " << s;
        const auto& c = p.robots[r];
        const Vec6 h = c.hA * dz + c.hB * z + c.hC;
        EXPECT_LT((h - d.h[r]).norm(), 1e-8 * (1 + d.h[r].norm()));
        EXPECT_NEAR(c.normal.at(z, dz), d.fN[r], 1e-8 * (1 + std::abs(d.fN[r])));
        EXPECT_NEAR(c.tangential1.at(z, dz), d.fT1[r], 1e-8 * (1 + std::abs(d.fT1[r])));
        EXPECT_NEAR(c.tangential2.at(z, dz), d.fT2[r], 1e-8 * (1 + std::abs(d.fT2[r])));
        const double cone = d.fT1[r] * d.fT1[r] + d.fT2[r] * d.fT2[r] - mu * mu * d.fN[r] * d.fN[r];
        EXPECT_NEAR(p.friction_cone(r, z, dz), cone, 1e-8 * (1 + std::abs(cone)));
        // Velocity, acceleration and jerk terms (31)–(33) are q', q'', q''' themselves: checked by
        // the finite-difference test above.
        (void)rz;
      }
      EXPECT_NEAR(p.power(z, dz), d.power, 1e-8 * (1 + std::abs(d.power)));
    }
}

TEST_F(PaperTask, AtRestTheHandsCarryTheWeightAndSqueezeWithTheGraspForce) {
  const PathPoint p = model_->at(0.0);
  const double weight = scenario_->object.mass_kg * 9.81;
  for (int r = 0; r < 2; ++r) {
    const auto& c = p.robots[r];
    // z = z' = 0: only c remains. Each hand carries half the weight, upward.
    EXPECT_NEAR(c.hC(2), 0.5 * weight, 1e-9);
    // The faces are vertical and opposite: the normal force at rest is the grasp force.
    EXPECT_NEAR(c.normal.c, scenario_->contact.grasp_force_N, 1e-9);
    EXPECT_NEAR(scenario_->contact.grasp_force_N, 100.0, 1e-9);  // k1 Δx = 1e4 N/m x 10 mm
    // The weight is carried by friction, well inside the cone: |f_T| = m g / 2 < μ f_N.
    EXPECT_NEAR(std::hypot(c.tangential1.c, c.tangential2.c), 0.5 * weight, 1e-9);
    EXPECT_LT(p.friction_cone(r, 0, 0), 0.0);
  }
  EXPECT_NEAR(p.power(0, 0), 0.0, 1e-12);
}

}  // namespace
}  // namespace cograsp::task
