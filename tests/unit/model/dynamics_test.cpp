// RNEA, the mass matrix (CRBA) and Λ of the generic model (double instantiation), held against each
// other and against independent recomputations.
// Tolerances: the identities hold exactly, so the bounds are rounding of double over sums of a few
// dozen terms (1e-12 to 1e-9, relative to the matrices' size); against central differences
// (1e-7, 1e-6) they bound the differences' truncation error, O(h²) with h = 1e-5.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/chain_eval.hpp"

namespace cograsp::test {
namespace {

const V3 kNoGravity = V3::zero();

class Dynamics : public ::testing::TestWithParam<std::tuple<const char*, robot::DriveModel>> {
 protected:
  void SetUp() override {
    robot_ = std::string(std::get<0>(GetParam())) == "racer3" ? racer3() : puma560();
    chain_ = robot::make_chain<6>(robot_, std::get<1>(GetParam()));
  }
  robot::RobotDescription robot_;
  Chain6 chain_{};
  std::mt19937 rng_{11};
};

double max_abs(const Mat6& M) {
  double m = 0;
  for (const auto& row : M)
    for (double x : row) m = std::max(m, std::abs(x));
  return m;
}

TEST_P(Dynamics, MassMatrixIsSymmetricPositiveDefinite) {
  for (int trial = 0; trial < 200; ++trial) {
    const Mat6 M = mass(chain_, random_configuration(rng_, robot_));
    // Cholesky succeeds with positive pivots iff M is SPD.
    Mat6 L{};
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) EXPECT_NEAR(M[i][j], M[j][i], 1e-12 * max_abs(M));
      for (int j = 0; j <= i; ++j) {
        double s = M[i][j];
        for (int k = 0; k < j; ++k) s -= L[i][k] * L[j][k];
        if (i == j) {
          ASSERT_GT(s, 0.0) << "pivot " << i << " at trial " << trial;
          L[i][i] = std::sqrt(s);
        } else {
          L[i][j] = s / L[j][j];
        }
      }
    }
  }
}

TEST_P(Dynamics, ColumnsOfMassMatrixAreRneaOfUnitAccelerations) {
  for (int trial = 0; trial < 100; ++trial) {
    const Vec6 q = random_configuration(rng_, robot_);
    const Mat6 M = mass(chain_, q);
    for (int j = 0; j < 6; ++j) {
      Vec6 e{};
      e[j] = 1.0;
      const Vec6 col = rnea(chain_, q, Vec6{}, e, kNoGravity);
      for (int i = 0; i < 6; ++i) EXPECT_NEAR(M[i][j], col[i], 1e-12 * (1 + max_abs(M)));
    }
  }
}

TEST_P(Dynamics, RneaIsMassMatrixTimesAccelerationPlusBias) {
  for (int trial = 0; trial < 200; ++trial) {
    const Vec6 q = random_configuration(rng_, robot_);
    const Vec6 qd = random_vector(rng_, 3.0);
    const Vec6 qdd = random_vector(rng_, 30.0);
    const Mat6 M = mass(chain_, q);
    const Vec6 tau = rnea(chain_, q, qd, qdd);
    Vec6 bias{};
    model::bias_forces(chain_, fk(chain_, q).local,
                       model::RneaInput<Q, 6>{q, qd, qdd, {0, 0, -9.81}, {V3::zero(), V3::zero()}}, bias);
    for (int i = 0; i < 6; ++i) {
      double Mqdd = 0;
      for (int j = 0; j < 6; ++j) Mqdd += M[i][j] * qdd[j];
      EXPECT_NEAR(tau[i], Mqdd + bias[i], 1e-9 * (1 + std::abs(tau[i])));
    }
  }
}

// The Coriolis matrix from Christoffel symbols of finite-difference ∂M/∂q: C q̇ must equal RNEA's
// velocity terms, and Ṁ - 2C must be skew-symmetric.
TEST_P(Dynamics, CoriolisFromMassMatrixMatchesRneaAndMdotMinus2CIsSkew) {
  const double h = 1e-6;
  for (int trial = 0; trial < 40; ++trial) {
    const Vec6 q = random_configuration(rng_, robot_);
    const Vec6 qd = random_vector(rng_, 3.0);
    std::array<Mat6, 6> dM{};  // dM[k] = ∂M/∂q_k
    for (int k = 0; k < 6; ++k) {
      Vec6 qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      const Mat6 Mp = mass(chain_, qp), Mm = mass(chain_, qm);
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) dM[k][i][j] = (Mp[i][j] - Mm[i][j]) / (2 * h);
    }
    Mat6 C{}, Mdot{};
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        for (int k = 0; k < 6; ++k) {
          C[i][j] += 0.5 * (dM[k][i][j] + dM[j][i][k] - dM[i][j][k]) * qd[k];
          Mdot[i][j] += dM[k][i][j] * qd[k];
        }
    Vec6 coriolis = rnea(chain_, q, qd, Vec6{}, kNoGravity);
    for (int i = 0; i < 6; ++i) coriolis[i] -= model::drive_friction(chain_.drives[i], qd[i]);  // not part of C
    const double scale = 1 + max_abs(Mdot);
    for (int i = 0; i < 6; ++i) {
      double Cqd = 0;
      for (int j = 0; j < 6; ++j) {
        Cqd += C[i][j] * qd[j];
        const double Nij = Mdot[i][j] - 2 * C[i][j], Nji = Mdot[j][i] - 2 * C[j][i];
        EXPECT_NEAR(Nij, -Nji, 1e-7 * scale);
      }
      EXPECT_NEAR(coriolis[i], Cqd, 1e-7 * scale);
    }
    // Power balance: q̇ᵀ Ṁ q̇ = 2 q̇ᵀ C q̇.
    double lhs = 0, rhs = 0;
    for (int i = 0; i < 6; ++i) {
      lhs += qd[i] * coriolis[i] * 2;
      for (int j = 0; j < 6; ++j) rhs += qd[i] * Mdot[i][j] * qd[j];
    }
    EXPECT_NEAR(lhs, rhs, 1e-6 * (1 + std::abs(rhs)));
  }
}

// M = Σ m J_cᵀ J_c + J_ωᵀ Θ J_ω over the links, with each link's COM Jacobian formed from FK: an
// independent recomputation of the composite rigid body algorithm.
TEST_P(Dynamics, MassMatrixMatchesSumOverLinkJacobians) {
  for (int trial = 0; trial < 50; ++trial) {
    const Vec6 q = random_configuration(rng_, robot_);
    const auto k = fk(chain_, q);
    Mat6 M{};
    for (int b = 0; b < 6; ++b) {
      const auto& body = chain_.bodies[b];
      const V3 com = k.frame[b].origin + k.frame[b].rotation * body.com;
      const auto Theta = num::mul<double>(num::mul<double>(k.frame[b].rotation, body.inertia_com),
                                          num::transpose(k.frame[b].rotation));
      std::array<V3, 6> Jc{}, Jw{};
      for (int j = 0; j <= b; ++j) {
        Jw[j] = model::joint_axis(chain_, k, j);
        Jc[j] = num::cross(Jw[j], com - k.frame[j].origin);
      }
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) M[i][j] += body.mass * num::dot(Jc[i], Jc[j]) + num::dot(Jw[i], Theta * Jw[j]);
    }
    for (int i = 0; i < 6; ++i) M[i][i] += chain_.drives[i].rotor_inertia;
    const Mat6 crba = mass(chain_, q);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) EXPECT_NEAR(crba[i][j], M[i][j], 1e-12 * (1 + max_abs(M)));
  }
}

TEST_P(Dynamics, ToolWrenchAddsJacobianTransposeTimesWrench) {
  for (int trial = 0; trial < 100; ++trial) {
    const Vec6 q = random_configuration(rng_, robot_);
    const Vec6 qd = random_vector(rng_, 2.0);
    const Vec6 qdd = random_vector(rng_, 10.0);
    const V3 f{30.0 * (trial % 3 - 1), 12.0, -40.0};
    const V3 m{1.5, -2.0, 0.7 * (trial % 5)};
    const auto k = fk(chain_, q);
    // The wrench in tool coordinates for RNEA; Jᵀ h needs it in base coordinates.
    const model::ToolWrench<Q> w{num::transpose_times(k.tool.rotation, f), num::transpose_times(k.tool.rotation, m)};
    const Vec6 with = rnea(chain_, q, qd, qdd, {0, 0, -9.81}, w);
    const Vec6 without = rnea(chain_, q, qd, qdd);
    const auto J = jac(chain_, q);
    for (int j = 0; j < 6; ++j)
      EXPECT_NEAR(with[j] - without[j], num::dot(J.linear[j], f) + num::dot(J.angular[j], m),
                  1e-9 * (1 + std::abs(with[j])));
  }
}

TEST_P(Dynamics, TaskSpaceMassMatrixInvertsToJacobianTimesInverseMassTimesJacobianTranspose) {
  // Λ⁻¹ = J M⁻¹ Jᵀ, so Λ (J M⁻¹ Jᵀ) = I; M⁻¹ Jᵀ comes from an independent solve of M X = Jᵀ.
  for (int trial = 0; trial < 100; ++trial) {
    const Vec6 q = random_configuration(rng_, robot_);
    const auto J = model::jacobian_matrix<double>(jac(chain_, q));
    const Mat6 M = mass(chain_, q);
    num::Matrix<double, 6, 6> Jinv{}, Lambda{};
    const double pivot = model::inverse_jacobian(J, Jinv);
    model::task_space_mass_matrix(Jinv, M, Lambda);
    const auto diagonal = model::task_space_mass_diagonal<double, double, double, double>(Jinv, M);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(diagonal.linear[i], Lambda(i, i), 1e-9 * std::abs(Lambda(i, i)));
      EXPECT_NEAR(diagonal.angular[i], Lambda(i + 3, i + 3), 1e-9 * std::abs(Lambda(i + 3, i + 3)));
    }
    if (pivot < 1e-3) continue;  // too close to a singularity for a meaningful comparison
    num::Matrix<double, 6, 6> Mm{}, X{};
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) Mm(i, j) = M[i][j], X(i, j) = J(j, i);
    num::lu_solve(Mm, X);           // X = M⁻¹ Jᵀ
    num::Matrix<double, 6, 6> A{};  // J M⁻¹ Jᵀ
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        for (int k = 0; k < 6; ++k) A(i, j) += J(i, k) * X(k, j);
    // Rounding grows with ‖Λ‖‖J M⁻¹ Jᵀ‖ (the wrist's tiny inertias make both large); a wrong Λ
    // would be off by O(1).
    double nL = 0, nA = 0;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) nL = std::max(nL, std::abs(Lambda(i, j))), nA = std::max(nA, std::abs(A(i, j)));
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        double p = 0;
        for (int k = 0; k < 6; ++k) p += Lambda(i, k) * A(k, j);
        EXPECT_NEAR(p, i == j ? 1.0 : 0.0, 1e-12 * nL * nA) << "trial " << trial;
      }
    for (int i = 0; i < 6; ++i) EXPECT_GT(Lambda(i, i), 0.0);
  }
}

TEST_P(Dynamics, GravityTorqueIsMinusGradientOfPotentialEnergy) {
  // Potential V(q) = -Σ m gᵀ c(q); its gradient by finite differences is the holding torque.
  const double h = 1e-6;
  auto potential = [&](const Vec6& q) {
    const auto k = fk(chain_, q);
    double V = 0;
    for (int b = 0; b < 6; ++b)
      V += chain_.bodies[b].mass * 9.81 * (k.frame[b].origin + k.frame[b].rotation * chain_.bodies[b].com).z;
    return V;
  };
  for (int trial = 0; trial < 100; ++trial) {
    const Vec6 q = random_configuration(rng_, robot_);
    const Vec6 g = rnea(chain_, q, Vec6{}, Vec6{});
    for (int j = 0; j < 6; ++j) {
      Vec6 qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      EXPECT_NEAR(g[j], (potential(qp) - potential(qm)) / (2 * h), 1e-6 * (1 + std::abs(g[j])));
    }
  }
}

TEST(DriveFriction, ViscousAndAsymmetricCoulombReferredToJointSide) {
  const robot::RobotDescription r = puma560();
  const Chain6 c = robot::make_chain<6>(r, robot::DriveModel::with_drives);
  const Chain6 rigid = robot::make_chain<6>(r, robot::DriveModel::rigid_bodies);
  const Vec6 q{0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  for (double speed : {-2.0, 2.0}) {
    Vec6 qd{};
    qd.fill(speed);
    const Vec6 with = rnea(c, q, qd, Vec6{}), without = rnea(rigid, q, qd, Vec6{});
    for (int j = 0; j < 6; ++j) {
      const auto& d = r.joints[j].drive;
      const double G = d.gear_ratio;
      const double coulomb = (speed > 0 ? d.coulomb_positive_N_m : d.coulomb_negative_N_m) * std::abs(G);
      EXPECT_NEAR(with[j] - without[j], d.viscous_N_m_s_per_rad * G * G * speed + coulomb, 1e-9);
    }
  }
  // At rest: no Coulomb torque, and rotor inertia J_m G² acts on the joint acceleration.
  Vec6 e{};
  e[1] = 1.0;
  const Vec6 rest = rnea(c, q, Vec6{}, e, kNoGravity), rest_rigid = rnea(rigid, q, Vec6{}, e, kNoGravity);
  EXPECT_NEAR(rest[1] - rest_rigid[1], 200e-6 * 107.815 * 107.815, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, Dynamics,
                         ::testing::Combine(::testing::Values("racer3", "puma560"),
                                            ::testing::Values(robot::DriveModel::rigid_bodies,
                                                              robot::DriveModel::with_drives)),
                         [](const auto& p) {
                           return std::string(std::get<0>(p.param)) +
                                  (std::get<1>(p.param) == robot::DriveModel::with_drives ? "_drives" : "_rigid");
                         });

}  // namespace
}  // namespace cograsp::test
