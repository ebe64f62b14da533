// The robot model instantiated with the controller's fixed-point formats, held against the double
// instantiation of the same source on 100,000 random Racer 3 states within its joint limits, the
// paper's Table I velocity limits and the accelerations Table I allows (tests/support/paper_limits.hpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "firmware/model/fixed_model.hpp"
#include "planner_host/robot/fixed_chain.hpp"
#include "tests/support/chain_eval.hpp"
#include "tests/support/paper_limits.hpp"

namespace cograsp::test {
namespace {

using namespace cograsp::robot;  // the chain conversions

struct Worst {
  double position_m = 0, orientation_rad = 0, jacobian = 0, jdot_linear = 0, jdot_angular = 0;
  std::array<double, 6> torque_fraction{};  // |Δτ_j| / Table I limit of joint j
};

TEST(FixedModel, MatchesDoubleOnRandomRacer3States) {
  const robot::RobotDescription r = racer3();
  const Chain6 cd = robot::make_chain<6>(r, robot::DriveModel::with_drives);
  const model::Chain<FQ, 6> cf = to_fixed_chain(cd);
  // Both instantiations see the same parameters: the double one gets the fixed-point values back.
  Chain6 cq{};
  for (int i = 0; i < 6; ++i) {
    cq.joints[i] = {to_double_m(cf.joints[i].rotation), to_double_v(cf.joints[i].origin),
                    to_double_v(cf.joints[i].axis), cf.joints[i].principal};
    cq.bodies[i] = {num::to_double(cf.bodies[i].mass), to_double_v(cf.bodies[i].com),
                    to_double_m(cf.bodies[i].inertia_com)};
    const auto& d = cf.drives[i];
    cq.drives[i] = {num::to_double(d.gear_ratio), num::to_double(d.rotor_inertia), num::to_double(d.viscous),
                    num::to_double(d.coulomb_positive), num::to_double(d.coulomb_negative)};
  }
  cq.tool = {to_double_m(cf.tool.rotation), to_double_v(cf.tool.origin)};

  const auto acc = table1_acceleration();
  std::mt19937 rng(2026);
  Worst w;
  for (int trial = 0; trial < 100'000; ++trial) {
    model::JointVector<FQ::Angle, 6> q{};
    model::JointVector<FQ::AngularVelocity, 6> qd{};
    model::JointVector<FQ::AngularAcceleration, 6> qdd{};
    Vec6 dq{}, dqd{}, dqdd{};
    for (int j = 0; j < 6; ++j) {
      const auto& l = r.joints[j].limits;
      q[j] = num::to_fixed_as<FQ::Angle>(std::uniform_real_distribution<double>(l.lower_rad, l.upper_rad)(rng));
      qd[j] = num::to_fixed_as<FQ::AngularVelocity>(
          std::uniform_real_distribution<double>(-kTable1Velocity[j], kTable1Velocity[j])(rng));
      qdd[j] = num::to_fixed_as<FQ::AngularAcceleration>(std::uniform_real_distribution<double>(-acc[j], acc[j])(rng));
      dq[j] = num::to_double(q[j]), dqd[j] = num::to_double(qd[j]), dqdd[j] = num::to_double(qdd[j]);
    }
    // Fixed point.
    model::ChainKinematics<FQ, 6> kf{};
    model::forward_kinematics(cf, q, kf);
    model::Jacobian<FQ, 6> Jf{};
    model::jacobian(cf, kf, Jf);
    const auto af = model::jdot_qdot(cf, kf, qd);
    model::JointVector<FQ::Torque, 6> tf{};
    const num::Vec3<FQ::LinearAcceleration> gravity{FQ::LinearAcceleration{0}, FQ::LinearAcceleration{0},
                                                    num::fixed_constant<FQ::LinearAcceleration::fraction_bits>(-9.81)};
    model::rnea(cf, kf.local, model::RneaInput<FQ, 6>{q, qd, qdd, gravity, {{}, {}}}, tf);
    // Double.
    const auto kd = fk(cq, dq);
    const auto Jd = jac(cq, dq);
    const auto ad = model::jdot_qdot(cq, kd, dqd);
    const Vec6 td = rnea(cq, dq, dqd, dqdd, {0, 0, num::to_double(gravity.z)});

    const V3 dp = to_double_v(kf.tool.origin) - kd.tool.origin;
    w.position_m = std::max(w.position_m, std::sqrt(num::dot(dp, dp)));
    const auto E = num::mul<double>(to_double_m(kf.tool.rotation), num::transpose(kd.tool.rotation));
    const V3 axis_sin{E.m[2][1] - E.m[1][2], E.m[0][2] - E.m[2][0], E.m[1][0] - E.m[0][1]};  // 2 sin θ · axis
    w.orientation_rad = std::max(w.orientation_rad, 0.5 * std::sqrt(num::dot(axis_sin, axis_sin)));
    for (int j = 0; j < 6; ++j)
      for (int a = 0; a < 3; ++a) {
        w.jacobian = std::max({w.jacobian, std::abs(num::to_double(Jf.linear[j][a]) - Jd.linear[j][a]),
                               std::abs(num::to_double(Jf.angular[j][a]) - Jd.angular[j][a])});
      }
    for (int a = 0; a < 3; ++a) {
      w.jdot_linear = std::max(w.jdot_linear, std::abs(num::to_double(af.linear[a]) - ad.linear[a]));
      w.jdot_angular = std::max(w.jdot_angular, std::abs(num::to_double(af.angular[a]) - ad.angular[a]));
    }
    for (int j = 0; j < 6; ++j)
      w.torque_fraction[j] = std::max(w.torque_fraction[j], std::abs(num::to_double(tf[j]) - td[j]) / kTable1Torque[j]);
  }
  std::printf(
      "fixed vs double, worst of 100000 Racer 3 states: position %.3g m, orientation %.3g rad, Jacobian %.3g,\n"
      "  J̇q̇ linear %.3g m/s², angular %.3g rad/s², torque [%% of Table I]:",
      w.position_m, w.orientation_rad, w.jacobian, w.jdot_linear, w.jdot_angular);
  for (double f : w.torque_fraction) std::printf(" %.2g", 100 * f);
  std::printf("\n");
  RecordProperty("worst_position_m", std::to_string(w.position_m));
  RecordProperty("worst_orientation_rad", std::to_string(w.orientation_rad));
  RecordProperty("worst_jacobian", std::to_string(w.jacobian));
  // Measured: 1.1e-8 m (3 LSB of Q3.28), 4.3e-9 rad, 1.0e-8, J̇q̇ 2.7e-5 m/s² and 9.3e-6 rad/s²,
  // torques up to 1.2e-6 of Table I; the bounds are under ten times that.
  EXPECT_LE(w.position_m, 1e-7);
  EXPECT_LE(w.orientation_rad, 4e-8);
  EXPECT_LE(w.jacobian, 1e-7);
  EXPECT_LE(w.jdot_linear, 2.5e-4);
  EXPECT_LE(w.jdot_angular, 9e-5);
  for (int j = 0; j < 6; ++j) EXPECT_LE(w.torque_fraction[j], 1e-5) << "joint " << j + 1;
}

// A joint about a principal axis ±e_k takes the short turn (kinematics.hpp); it must give what the
// general formula gives: Rodrigues' rotation and the full product. Both shipped robots, every joint,
// both signs of the axis, in double (to rounding) and in fixed point (to a few LSB of Q30).
TEST(FixedModel, PrincipalAxisTurnMatchesTheGeneralFormula) {
  std::mt19937 rng(5);
  int principal = 0;
  for (const robot::RobotDescription& r : {racer3(), puma560()}) {
    const Chain6 cd = robot::make_chain<6>(r, robot::DriveModel::rigid_bodies);
    const model::Chain<FQ, 6> cf = to_fixed_chain(cd);
    for (int i = 0; i < 6; ++i)
      for (int sign : {1, -1})
        for (int trial = 0; trial < 2000; ++trial) {
          const double angle = std::uniform_real_distribution<double>(-7.0, 7.0)(rng);
          auto jd = cd.joints[i];
          jd.axis = num::Vec3<double>{sign * jd.axis.x, sign * jd.axis.y, sign * jd.axis.z};
          const model::PrincipalAxis pd = model::principal_axis(jd.axis);
          if (pd.k < 0) continue;
          principal += trial == 0;
          const num::SinCos<double> sc{std::sin(angle), std::cos(angle)};
          const auto short_d = model::turn_about_principal_axis(jd.rotation, pd, sc);
          const auto general_d = num::mul<double>(jd.rotation, model::axis_rotation(jd.axis, sc));

          ASSERT_EQ(cd.joints[i].principal.k, model::principal_axis(cd.joints[i].axis).k) << "make_chain sets it";
          ASSERT_EQ(cf.joints[i].principal.k, model::principal_axis(cf.joints[i].axis).k) << "to_fixed_chain sets it";
          auto jf = cf.joints[i];
          jf.axis = sign > 0 ? jf.axis : -jf.axis;
          const model::PrincipalAxis pf = model::principal_axis(jf.axis);
          ASSERT_EQ(pf.k, pd.k);
          ASSERT_EQ(pf.sign, pd.sign);
          const auto scf = num::sin_cos<FQ::Real>(num::to_fixed_as<FQ::Angle>(angle));
          const auto short_f = model::turn_about_principal_axis(jf.rotation, pf, scf);
          const auto general_f = num::mul<FQ::Real>(jf.rotation, model::axis_rotation(jf.axis, scf));
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
              ASSERT_NEAR(short_d.m[a][b], general_d.m[a][b], 1e-15);
              ASSERT_LE(std::abs(short_f.m[a][b].raw - general_f.m[a][b].raw), 4) << "joint " << i + 1;
            }
        }
  }
  EXPECT_GE(principal, 12) << "every joint of both robots turns about a principal axis, in both signs";
}

// J^-1 by the fixed-size elimination and diag Λ (eq. 38) in fixed point against double, on random
// Racer 3 configurations where the condition number of J (m and rad) is at most 100, the domain the
// planner keeps the robots in (there |J^-1| <= 44, diag Λ <= 1480 kg and 38 kg m²).
TEST(FixedModel, InverseJacobianAndTaskSpaceMassDiagonalMatchDouble) {
  const robot::RobotDescription r = racer3();
  const Chain6 cd = robot::make_chain<6>(r, robot::DriveModel::with_drives);
  const model::FixedChain6 cf = to_fixed_chain(cd);
  std::mt19937 rng(7);
  double worst_inverse = 0, worst_lambda = 0;
  int used = 0;
  for (int trial = 0; trial < 20'000; ++trial) {
    model::JointVector<FQ::Angle, 6> q{};
    Vec6 dq{};
    for (int j = 0; j < 6; ++j) {
      const auto& l = r.joints[j].limits;
      q[j] = num::to_fixed_as<FQ::Angle>(std::uniform_real_distribution<double>(l.lower_rad, l.upper_rad)(rng));
      dq[j] = num::to_double(q[j]);
    }
    const auto Jd = model::jacobian_matrix<double>(jac(cd, dq));
    num::Matrix<double, 6, 6> Xd{};
    Eigen::Matrix<double, 6, 6> E;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) E(i, j) = Jd(i, j);
    const auto sigma = Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>>(E).singularValues();
    if (sigma(0) / sigma(5) > 100) continue;
    ++used;
    model::inverse_jacobian(Jd, Xd);
    double scale = 0;
    for (const auto& row : Xd.a)
      for (double x : row) scale = std::max(scale, std::abs(x));
    const Mat6 Md = mass(cd, dq);
    const auto Ld = model::task_space_mass_diagonal<double, double, double, double>(Xd, Md);

    model::FixedKinematics6 k{};
    model::forward_kinematics(cf, q, k);
    model::FixedJacobian6 Jf{};
    model::jacobian(cf, k, Jf);
    model::JacobianMatrix Xf{};
    model::inverse_jacobian(model::jacobian_matrix<model::JacobianEntry>(Jf), Xf);
    model::JointMatrix<FQ::Inertia, 6> Mf{};
    model::mass_matrix(cf, k.local, Mf);
    const auto Lf = model::task_space_mass_diagonal<model::TaskMomentLinear, model::TaskMomentAngular,
                                                    model::TaskMassLinear, model::TaskMassAngular>(Xf, Mf);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        worst_inverse = std::max(worst_inverse, std::abs(num::to_double(Xf(i, j)) - Xd(i, j)) / scale);
    for (int i = 0; i < 3; ++i) {
      const double el = std::abs(num::to_double(Lf.linear[i]) - Ld.linear[i]) / Ld.linear[i];
      const double ea = std::abs(num::to_double(Lf.angular[i]) - Ld.angular[i]) / Ld.angular[i];
      worst_lambda = std::max({worst_lambda, el, ea});
    }
  }
  std::printf("fixed vs double on %d configurations: J^-1 %.3g of its largest entry, diag Λ %.3g relative\n", used,
              worst_inverse, worst_lambda);
  EXPECT_GT(used, 10000);
  // Any elimination loses about cond(J) x its relative resolution: 100 x 4.8e-7 for J in Q10.21.
  EXPECT_LE(worst_inverse, 1e-4);
  EXPECT_LE(worst_lambda, 1e-3);  // M_E = k_M diag Λ is a tuning quantity: 0.1 % is ample
}

}  // namespace
}  // namespace cograsp::test
