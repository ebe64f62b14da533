// The grasp-force regulation (firmware/control/grasp_force.hpp) on its own: the integral step against
// its closed form, the rate limit, the correction's bound, the internal (mean) error while carrying,
// nothing while neither pressing nor carrying, the paper's law (gain 0), and the fixed-point step
// against the double one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "firmware/control/control_formats.hpp"
#include "firmware/control/grasp_force.hpp"
#include "firmware/num/fixed_host.hpp"
#include "firmware/num/scalar_double.hpp"

namespace cograsp::control {
namespace {

using D = DoubleControl;
using F = FixedControl;

// The paper's task: k₁ = 1e4 N/m, 400 µs, 5 Hz, 0.25 m/s, 20 mm.
GraspForceConfig<D> double_config() {
  GraspForceConfig<D> c{};
  c.gain = 2 * M_PI * 5 * 400e-6 / 1e4;
  c.step_max = 0.25 * 400e-6;
  c.correction_max = 0.02;
  c.settle_tolerance = 5;
  c.settle_filter = 1 - std::exp(-2 * M_PI * 10 * 400e-6);
  return c;
}

GraspForceConfig<F> fixed_config(const GraspForceConfig<D>& d) {
  GraspForceConfig<F> c{};
  c.gain = num::to_fixed_as<F::ForceCorrectionGain>(d.gain);
  c.step_max = num::to_fixed_as<F::Model::Length>(d.step_max);
  c.correction_max = num::to_fixed_as<F::Model::Length>(d.correction_max);
  c.settle_tolerance = num::to_fixed_as<F::Model::Force>(d.settle_tolerance);
  c.settle_filter = num::to_fixed_as<F::Model::Real>(d.settle_filter);
  return c;
}

void steps(const GraspForceConfig<D>& c, int n, bool pressing, bool carrying, double f0, double f1,
           GraspForceState<D> (&s)[kRobots]) {
  const double planned[kRobots] = {100, 100}, measured[kRobots] = {f0, f1};
  for (int k = 0; k < n; ++k) grasp_force_step(c, pressing, carrying, planned, measured, s);
}

TEST(GraspForce, AConstantErrorIntegratesAtTheGain) {
  const auto c = double_config();
  GraspForceState<D> s[kRobots]{};
  steps(c, 100, true, false, 95, 104, s);  // 5 N and -4 N below the rate limit (g e = 6.3e-6 m)
  EXPECT_NEAR(s[0].penetration_correction, 100 * c.gain * 5, 1e-12);
  EXPECT_NEAR(s[1].penetration_correction, -100 * c.gain * 4, 1e-12);
  EXPECT_DOUBLE_EQ(s[0].force_error, 5);
  // The press is judged on the error low-passed at 10 Hz: after 100 cycles (40 ms) 1 − e^(−2.51).
  EXPECT_NEAR(s[0].settle_error, 5 * (1 - std::pow(1 - c.settle_filter, 100)), 1e-9);
  EXPECT_LT(s[0].settle_error, 5 * 0.95);
}

TEST(GraspForce, TheRateLimitBoundsEveryStep) {
  const auto c = double_config();
  GraspForceState<D> s[kRobots]{};
  steps(c, 10, true, false, 0, 100, s);  // 100 N: g e = 1.26e-4 m, above the 1e-4 m step
  EXPECT_NEAR(s[0].penetration_correction, 10 * c.step_max, 1e-15);
  EXPECT_GT(10 * c.gain * 100, s[0].penetration_correction);  // the limit did bind
  EXPECT_EQ(s[1].penetration_correction, 0.0);
}

TEST(GraspForce, TheCorrectionNeverLeavesItsBound) {
  const auto c = double_config();
  GraspForceState<D> s[kRobots]{};
  steps(c, 199, true, false, 0, 200, s);
  EXPECT_LT(s[0].penetration_correction, c.correction_max);
  steps(c, 1000, true, false, 0, 200, s);
  EXPECT_EQ(s[0].penetration_correction, c.correction_max);
  EXPECT_EQ(s[1].penetration_correction, -c.correction_max);
}

TEST(GraspForce, CarryingStepsBothPadsByTheInternalForceError) {
  const auto c = double_config();
  GraspForceState<D> s[kRobots]{};
  // The difference of the two errors is the object's inertia: not integrated while carrying ...
  steps(c, 100, false, true, 97, 103, s);
  EXPECT_EQ(s[0].penetration_correction, 0.0);
  EXPECT_EQ(s[1].penetration_correction, 0.0);
  // ... but the mean is, for both pads alike.
  steps(c, 100, false, true, 95, 99, s);
  EXPECT_NEAR(s[0].penetration_correction, 100 * c.gain * 3, 1e-12);
  EXPECT_EQ(s[0].penetration_correction, s[1].penetration_correction);
  // While pressing (the object on its support) each pad's own error counts.
  GraspForceState<D> p[kRobots]{};
  steps(c, 100, true, false, 97, 103, p);
  EXPECT_NEAR(p[0].penetration_correction, 100 * c.gain * 3, 1e-12);
  EXPECT_NEAR(p[1].penetration_correction, -100 * c.gain * 3, 1e-12);
}

TEST(GraspForce, NothingMovesOutsideThePressAndTheCarryOrWithThePapersLaw) {
  auto c = double_config();
  GraspForceState<D> s[kRobots]{};
  steps(c, 100, false, false, 0, 0, s);
  EXPECT_EQ(s[0].penetration_correction, 0.0);
  EXPECT_EQ(s[0].force_error, 100.0);  // the error is still measured
  c.gain = 0;
  steps(c, 100, true, false, 0, 0, s);
  steps(c, 100, false, true, 0, 0, s);
  EXPECT_EQ(s[0].penetration_correction, 0.0);
}

TEST(GraspForce, FixedPointFollowsTheDoubleStep) {
  const auto cd = double_config();
  const auto cf = fixed_config(cd);
  GraspForceState<D> sd[kRobots]{};
  GraspForceState<F> sf[kRobots]{};
  std::mt19937_64 rng(21);
  std::normal_distribution<double> noise(0, 30);
  double worst = 0;
  for (int k = 0; k < 5000; ++k) {
    const bool pressing = k < 2000, carrying = k >= 2500;
    const double planned[kRobots] = {100, 90}, measured[kRobots] = {100 + noise(rng), 90 + noise(rng)};
    F::Model::Force pf[kRobots], mf[kRobots];
    for (int r = 0; r < kRobots; ++r) {
      pf[r] = num::to_fixed_as<F::Model::Force>(planned[r]);
      mf[r] = num::to_fixed_as<F::Model::Force>(measured[r]);
    }
    // The double step sees the forces as the fixed one has them.
    const double pd[kRobots] = {num::to_double(pf[0]), num::to_double(pf[1])};
    const double md[kRobots] = {num::to_double(mf[0]), num::to_double(mf[1])};
    grasp_force_step(cd, pressing, carrying, pd, md, sd);
    grasp_force_step(cf, pressing, carrying, pf, mf, sf);
    for (int r = 0; r < kRobots; ++r)
      worst = std::max(worst, std::abs(num::to_double(sf[r].penetration_correction) - sd[r].penetration_correction));
  }
  // Each step rounds once to the Length LSB (3.7e-9 m), the gain is rounded to 4.7e-10 m/N (7e-4 of
  // it): over 5000 steps within 0.01 % of the 20 mm bound.
  EXPECT_LT(worst, 2e-6);
  std::printf("fixed vs double, worst |δ| difference over 5000 steps: %.3g m\n", worst);
}

}  // namespace
}  // namespace cograsp::control
