// Grasp kinetostatics (eqs. 11–22): the identities the paper states, checked numerically.
// The identities are exact: tolerances are rounding of double over a few products of unit-size
// entries (1e-14) or with lever arms and wrench sums (1e-12).
#include <gtest/gtest.h>

#include <random>

#include "planner_host/task/grasp.hpp"

namespace cograsp::task {
namespace {

class Grasp : public ::testing::Test {
 protected:
  std::mt19937 rng{5};
  Vec3e random_vec(double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    return {u(rng), u(rng), u(rng)};
  }
};

TEST_F(Grasp, NullSpaceAndPseudoinverseIdentities) {
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3e r1 = random_vec(0.3), r2 = random_vec(0.3);
    const auto W = grasp_matrix(r1, r2);
    const auto Wp = grasp_pseudoinverse(r1, r2);
    const auto V = grasp_null_space(r1, r2);
    const auto Vp = grasp_null_space_pseudoinverse(r1, r2);
    EXPECT_LT((W * V).cwiseAbs().maxCoeff(), 1e-14);                                             // W V = 0
    EXPECT_LT((W * Wp - Eigen::Matrix<double, 6, 6>::Identity()).cwiseAbs().maxCoeff(), 1e-14);  // W W# = I
    EXPECT_LT((Vp * V - Eigen::Matrix<double, 6, 6>::Identity()).cwiseAbs().maxCoeff(), 1e-14);  // V# V = I
    // The closed form (13) is the G-weighted pseudoinverse G Wᵀ (W G Wᵀ)⁻¹.
    const auto G = grasp_weighting();
    const Eigen::Matrix<double, 12, 6> Wg = G * W.transpose() * (W * G * W.transpose()).inverse();
    EXPECT_LT((Wg - Wp).cwiseAbs().maxCoeff(), 1e-12);
    // W# h_S has no internal component: V# W# = 0.
    EXPECT_LT((Vp * Wp).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST_F(Grasp, DistributionIsEqualAndInternalWrenchHasNoNetWrench) {
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3e r1 = random_vec(0.3), r2 = random_vec(0.3);
    Vec6 h_S;
    h_S << random_vec(50), random_vec(5);
    const auto h = distribute(h_S, r1, r2);
    EXPECT_LT((h[0].head<3>() - h[1].head<3>()).norm(), 1e-14);  // (19) equal forces
    Eigen::Matrix<double, 12, 1> h12;
    h12 << h[0], h[1];
    EXPECT_LT((grasp_matrix(r1, r2) * h12 - h_S).norm(), 1e-12);         // they make h_S
    EXPECT_LT((grasp_pseudoinverse(r1, r2) * h_S - h12).norm(), 1e-12);  // = W# h_S
    const Vec3e f_I = random_vec(100), m_I = random_vec(3);
    const auto hi = internal_wrenches(f_I, m_I, r1, r2);
    Eigen::Matrix<double, 12, 1> hi12;
    hi12 << hi[0], hi[1];
    EXPECT_LT((grasp_matrix(r1, r2) * hi12).norm(), 1e-12);  // no net wrench
    Vec6 hI;
    hI << f_I, m_I;
    EXPECT_LT((grasp_null_space(r1, r2) * hI - hi12).norm(), 1e-12);  // (21) = V h_I
  }
}

}  // namespace
}  // namespace cograsp::task
