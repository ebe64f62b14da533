// The grasp-force profile (task/grasp_force_profile.hpp) against an independent simulation of the
// normal direction: two admittance pads (6) with the paper scenario's k₁, ξ₁, k_M and a time-varying
// task mass, each pressing a floating object through the sil block's Kelvin-Voigt contact, their
// set-points the profile's penetrations. The simulated contact forces must be the planned f_N*;
// the paper's constant Δx0 and a profile made for the wrong pad must not be. And the profile's
// internal force is held against the tube it must keep.
#include "planner_host/task/grasp_force_profile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "planner_host/scenario/scenario.hpp"

namespace cograsp::task {
namespace {

constexpr double kPeriod = 400e-6;
constexpr double kObjectMass = 1.6;

GraspForceModel paper_model() {
  const scenario::Scenario s = scenario::load_scenario(COGRASP_SOURCE_DIR "/examples/paper_moderate.yaml");
  return grasp_force_model(s, s.admittance);
}

// A slow, smooth plan of 2 s: the object's share of f_N swings ±10 N in opposite directions on the
// two pads (the object accelerating along the normal), starting and ending at rest; |f_T| and the
// task mass vary too.
std::array<ContactSeries, 2> smooth_plan(const GraspForceModel& m, double swing_N = 10, double tangential_N = 20) {
  const std::size_t n = 5001;
  const double T = (n - 1) * kPeriod;
  std::array<ContactSeries, 2> c;
  for (int i = 0; i < 2; ++i)
    for (std::size_t k = 0; k < n; ++k) {
      const double t = k * kPeriod, s = std::sin(M_PI * t / T);
      const double share = swing_N * std::sin(2 * M_PI * t / T) * s * s;
      c[i].normal_N.push_back(m.internal_force_N + (i == 0 ? share : -share));
      c[i].tangential_N.push_back(tangential_N * (1 + 0.5 * s));
      c[i].task_mass_kg.push_back(6 + 2 * std::sin(2 * M_PI * t / T + i));
    }
  return c;
}

// The normal direction in the plan's frame (the admittance feeds the planned acceleration forward,
// so the pads' errors feel none of it): pad depths p_i beyond the planned faces, the object's
// displacement e towards pad 2, contact penetrations c_1 = p_1 − e, c_2 = p_2 + e. The object feels
// the contact forces less what the plan's forces did (its acceleration and weight). RK4, 8 steps per
// sample, set-points linear between samples. Returns the contact forces at every sample.
std::array<std::vector<double>, 2> simulate(const GraspForceModel& m, const std::array<ContactSeries, 2>& plan,
                                            const std::array<std::vector<double>, 2>& setpoint) {
  const std::size_t n = plan[0].normal_N.size();
  using State = std::array<double, 6>;  // p1, ṗ1, p2, ṗ2, e, ė
  const auto forces = [&](const State& x) {
    const double c1 = x[0] - x[4], dc1 = x[1] - x[5], c2 = x[2] + x[4], dc2 = x[3] + x[5];
    return std::array<double, 2>{std::max(0.0, m.contact_stiffness_N_m * c1 + m.contact_damping_N_s_m * dc1),
                                 std::max(0.0, m.contact_stiffness_N_m * c2 + m.contact_damping_N_s_m * dc2)};
  };
  const auto interp = [&](const std::vector<double>& v, std::size_t k, double u) {
    return k + 1 < n ? v[k] + u * (v[k + 1] - v[k]) : v[k];
  };
  const auto rate = [&](const State& x, std::size_t k, double u) {
    const std::array<double, 2> f = forces(x);
    State dx{};
    for (int i = 0; i < 2; ++i) {
      const double mass = m.k_M * interp(plan[i].task_mass_kg, k, u);
      const double d = 2 * m.damping_ratio * std::sqrt(m.stiffness_N_m * mass);
      const double p = x[2 * i], dp = x[2 * i + 1];
      dx[2 * i] = dp;
      dx[2 * i + 1] = (m.stiffness_N_m * (interp(setpoint[i], k, u) - p) - d * dp - f[i]) / mass;
    }
    const double planned = interp(plan[0].normal_N, k, u) - interp(plan[1].normal_N, k, u);
    dx[4] = x[5];
    dx[5] = ((f[0] - f[1]) - planned) / kObjectMass;
    return dx;
  };
  // At rest at the start: each pad where its force is the first sample's (the press has settled).
  State x{};
  for (int i = 0; i < 2; ++i) {
    const double f = m.stiffness_N_m * setpoint[i][0] / (1 + m.stiffness_N_m / m.contact_stiffness_N_m);
    x[2 * i] = f / m.contact_stiffness_N_m;
  }
  std::array<std::vector<double>, 2> out;
  const int sub = 8;
  const double h = kPeriod / sub;
  for (std::size_t k = 0; k < n; ++k) {
    const std::array<double, 2> f = forces(x);
    out[0].push_back(f[0]), out[1].push_back(f[1]);
    for (int j = 0; j < sub; ++j) {
      const double u = static_cast<double>(j) / sub;
      const auto add = [](const State& a, const State& b, double s) {
        State r;
        for (int i = 0; i < 6; ++i) r[i] = a[i] + s * b[i];
        return r;
      };
      const State k1 = rate(x, k, u), k2 = rate(add(x, k1, h / 2), k, u + 0.5 / sub);
      const State k3 = rate(add(x, k2, h / 2), k, u + 0.5 / sub), k4 = rate(add(x, k3, h), k, u + 1.0 / sub);
      for (int i = 0; i < 6; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
  }
  return out;
}

double worst_difference(const std::array<std::vector<double>, 2>& a, const std::array<std::vector<double>, 2>& b) {
  double w = 0;
  for (int i = 0; i < 2; ++i)
    for (std::size_t k = 0; k < a[i].size(); ++k) w = std::max(w, std::abs(a[i][k] - b[i][k]));
  return w;
}

TEST(GraspForceProfile, TheSimulatedNormalForceIsThePlannedOne) {
  const GraspForceModel m = paper_model();
  const auto plan = smooth_plan(m);
  const GraspForceProfile g = grasp_force_profile(m, kPeriod, plan);
  const auto f = simulate(m, plan, g.penetration_m);
  // The inversion sees the object's share smoothed over 10 ms: on this slow plan it leaves 0.05 N.
  EXPECT_LT(worst_difference(f, g.normal_N), 0.1);
}

TEST(GraspForceProfile, ThePapersConstantPenetrationMissesIt) {
  const GraspForceModel m = paper_model();
  const auto plan = smooth_plan(m);
  const GraspForceProfile g = grasp_force_profile(m, kPeriod, plan);
  const double dx0 = scenario::load_scenario(COGRASP_SOURCE_DIR "/examples/paper_moderate.yaml").contact.penetration_m;
  const std::array<std::vector<double>, 2> constant{std::vector<double>(plan[0].normal_N.size(), dx0),
                                                    std::vector<double>(plan[0].normal_N.size(), dx0)};
  // Δx0 = f_I0 / k₁ ignores the pad's compression (f / k_c): the force settles below f_N*.
  EXPECT_GT(worst_difference(simulate(m, plan, constant), g.normal_N), 1.0);
}

TEST(GraspForceProfile, APenetrationMadeForAnotherPadMissesIt) {
  const GraspForceModel m = paper_model();
  const auto plan = smooth_plan(m, 10);
  GraspForceModel soft = m;
  soft.contact_stiffness_N_m *= 0.5;
  const GraspForceProfile wrong = grasp_force_profile(soft, kPeriod, plan);
  EXPECT_GT(worst_difference(simulate(m, plan, wrong.penetration_m), grasp_force_profile(m, kPeriod, plan).normal_N),
            1.0);
}

// A plan made with 90 N: at rest the band binds both walls and the cone lies far inside, so the
// profile moves the grasp to the band's centre, and its worst margin grows from 10 to nearly 20 N.
TEST(GraspForceProfile, MovesAnOffCentreGraspToTheBandsCentre) {
  GraspForceModel m = paper_model();
  m.internal_force_N = 90;
  const auto plan = smooth_plan(m);
  const GraspForceProfile g = grasp_force_profile(m, kPeriod, plan);
  const double centre = 0.5 * (m.normal_force_min_N + m.normal_force_max_N);
  EXPECT_GT(g.blend, 0.9);
  EXPECT_NEAR(g.internal_N.front(), 90 + g.blend * (centre - 90), 1e-6);
  EXPECT_LT(g.constant_margins.band_N, 4);  // the plan's swing of 6.5 N from 90 N comes near 80 N
  EXPECT_GT(g.margins.band_N, g.constant_margins.band_N + 8);
}

// Whatever grasp force the plan was made with, the profile keeps a worst margin at least as large.
TEST(GraspForceProfile, NeverWorseThanTheConstantForce) {
  for (double f0 : {85.0, 100.0, 112.0}) {
    GraspForceModel m = paper_model();
    m.internal_force_N = f0;
    const GraspForceProfile g = grasp_force_profile(m, kPeriod, smooth_plan(m, 5));
    EXPECT_GE(g.margins.worst_N(), g.constant_margins.worst_N() - 1e-9) << f0;
  }
}

// A plan whose cone binds on one pad while it loses force: the constant f_I0 leaves its cone, the
// profile raises the internal force while that lasts and keeps a positive margin on both.
TEST(GraspForceProfile, RaisesTheInternalForceWhereTheConeNeedsIt) {
  const GraspForceModel m = paper_model();
  auto plan = smooth_plan(m, 15, 0);
  for (int i = 0; i < 2; ++i)
    for (std::size_t k = 0; k < plan[i].normal_N.size(); ++k)  // |f_T| = μ · 110 N on both pads mid-motion
      plan[i].tangential_N[k] = m.friction_coefficient * 110 * std::pow(std::sin(M_PI * k / 5000.0), 8);
  const GraspForceProfile g = grasp_force_profile(m, kPeriod, plan);
  EXPECT_LT(g.constant_margins.cone_N, 0);
  EXPECT_GT(g.margins.cone_N, 0);
  EXPECT_GT(g.margins.band_N, 0);
  EXPECT_GT(g.blend, 0.5);
  EXPECT_GT(*std::max_element(g.internal_N.begin(), g.internal_N.end()), m.internal_force_N + 2);
}

TEST(GraspForceProfile, RefusesSeriesOfDifferentLengths) {
  const GraspForceModel m = paper_model();
  auto plan = smooth_plan(m);
  plan[1].task_mass_kg.pop_back();
  EXPECT_THROW(grasp_force_profile(m, kPeriod, plan), std::invalid_argument);
  EXPECT_THROW(grasp_force_profile(m, 0, smooth_plan(m)), std::invalid_argument);
}

}  // namespace
}  // namespace cograsp::task
