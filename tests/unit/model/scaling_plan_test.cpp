// The scaling plan (docs/fixed-point-scaling.md) checked: the generic model runs on range probes
// that stand for the fixed-point formats, over states at the corners of the shipped robots' limits,
// and every quantity and every wide intermediate must stay within half of its format's range.
#include <gtest/gtest.h>

#include <cstdio>

#include "planner_host/robot/fixed_chain.hpp"
#include "tests/support/chain_eval.hpp"
#include "tests/support/paper_limits.hpp"
#include "tests/support/range_probe.hpp"

namespace cograsp::test {
namespace {

using namespace cograsp::robot;  // the chain conversions

using PQ = ProbeQuantities;

// Extreme states: angles anywhere in the joint range, velocities and accelerations at ± their limits
// (the corners of the box, where the products that build up along the chain are largest), a tool
// wrench at ± the F/T sensor's scale (500 N, 50 N m: above the JR3 67M25A3's rated range).
void exercise(const robot::RobotDescription& r, const std::array<double, 6>& velocity,
              const std::array<double, 6>& acceleration, int samples) {
  const auto chain = convert_chain<PQ>(robot::make_chain<6>(r, robot::DriveModel::with_drives));
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> coin(0, 1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int s = 0; s < samples; ++s) {
    model::RneaInput<PQ, 6> in{};
    for (int j = 0; j < 6; ++j) {
      const auto& l = r.joints[j].limits;
      in.q[j] = PQ::Angle::make(std::uniform_real_distribution<double>(l.lower_rad, l.upper_rad)(rng));
      in.qd[j] = PQ::AngularVelocity::make((coin(rng) ? 1 : -1) * velocity[j]);
      in.qdd[j] = PQ::AngularAcceleration::make((coin(rng) ? 1 : -1) * acceleration[j]);
    }
    in.gravity = {PQ::LinearAcceleration{0}, PQ::LinearAcceleration{0}, PQ::LinearAcceleration::make(-9.81)};
    in.tool_wrench = {{PQ::Force::make(500 * u(rng)), PQ::Force::make(500 * u(rng)), PQ::Force::make(500 * u(rng))},
                      {PQ::Torque::make(50 * u(rng)), PQ::Torque::make(50 * u(rng)), PQ::Torque::make(50 * u(rng))}};
    model::ChainKinematics<PQ, 6> k{};
    model::forward_kinematics(chain, in.q, k);
    model::Jacobian<PQ, 6> J{};
    model::jacobian(chain, k, J);
    model::jdot_qdot(chain, k, in.qd);
    model::JointVector<PQ::Torque, 6> tau{};
    model::rnea(chain, k.local, in, tau);
    model::JointMatrix<PQ::Inertia, 6> M{};
    model::mass_matrix(chain, k.local, M);
  }
}

TEST(ScalingPlan, EveryQuantityKeepsAFactorOfTwoOfHeadroom) {
  reset_range_records();
  const robot::RobotDescription racer = racer3(), puma = puma560();
  exercise(racer, kTable1Velocity, table1_acceleration(), 50'000);
  // The Puma 560's set has no limits; its URDF placeholders (3 rad/s) and 100 rad/s² stand in.
  std::array<double, 6> puma_velocity{}, puma_acceleration{};
  puma_velocity.fill(3.0);
  puma_acceleration.fill(100.0);
  exercise(puma, puma_velocity, puma_acceleration, 20'000);

  std::printf("%-22s %4s %14s %14s %8s\n", "quantity", "Q", "max |value|", "range", "use");
  for (const auto& [name, rec] : range_records()) {
    std::printf("%-22s %4d %14.6g %14.6g %7.3f%%\n", name.c_str(), rec->fraction_bits, rec->max_abs, rec->range(),
                100 * rec->use());
    // Angles are inputs only (the model computes none): they are bounded by the joint limits below.
    // Real holds rotation entries, sin, cos and unit axes, at most 1 by construction: its format
    // (±1.25, fixed_quantities.hpp) is sized for that bound plus rounding, not for a factor of two.
    if (name == "Real") {
      EXPECT_LE(rec->max_abs, 1.0 + 1e-9) << "a dimensionless value above 1";
    } else if (name != "Angle") {
      EXPECT_LE(rec->use(), 0.5) << name << " uses " << 100 * rec->use() << " % of its range";
    }
  }
  const double angle_range = std::ldexp(1.0, 31 - FQ::Angle::fraction_bits);
  for (const auto* r : {&racer, &puma})
    for (const auto& j : r->joints) {
      EXPECT_LT(j.limits.upper_rad, angle_range) << r->name << " " << j.name;
      EXPECT_GT(j.limits.lower_rad, -angle_range) << r->name << " " << j.name;
    }
  EXPECT_GE(range_records().size(), 15u);  // every quantity and the wide products were exercised
}

}  // namespace
}  // namespace cograsp::test

namespace cograsp::test {
namespace {

// Worst-case bounds by the triangle inequality along the chain, for any state within the limits:
// |ω_k| <= Σ_{i<=k} v_i, |α_k| <= Σ_{i<=k} a_i + Σ_{i<j<=k} v_i v_j, |a_ck| <= g + (|α_k| + |ω_k|^2) R_k
// with R_k >= |c_k| the COM's distance from the base origin (sum of the joint offsets and |com|),
// forces Σ_{k>=i} m_k |a_ck| + the tool force, and the moment about joint i's origin
// Σ_{k>=i} (L_ik m_k |a_ck| + |Θ_k α_k| + |ω_k x Θ_k ω_k|) + tool terms, with L_ik the chain length
// from joint i to the COM of link k.
struct Bounds {
  double angular_velocity = 0, angular_acceleration = 0, linear_velocity = 0, linear_acceleration = 0, force = 0,
         torque = 0;
};

Bounds analytic_bounds(const Chain6& c, const std::array<double, 6>& v, const std::array<double, 6>& a,
                       double tool_force, double tool_moment) {
  Bounds b;
  double w = 0, alpha = 0, sum_v = 0, offsets = 0;
  std::array<double, 6> R{}, acc{}, rot{};
  for (int k = 0; k < 6; ++k) {
    offsets += std::sqrt(num::dot(c.joints[k].origin, c.joints[k].origin));
    alpha += a[k] + sum_v * v[k];
    sum_v += v[k];
    w = sum_v;
    R[k] = offsets + std::sqrt(num::dot(c.bodies[k].com, c.bodies[k].com));
    acc[k] = 9.81 + (alpha + w * w) * R[k];
    double I = 0;  // largest row sum of the COM inertia: bounds |Θ x| / |x|
    for (const auto& row : c.bodies[k].inertia_com.m)
      I = std::max(I, std::abs(row[0]) + std::abs(row[1]) + std::abs(row[2]));
    rot[k] = I * alpha + w * I * w;
    b.linear_velocity = std::max(b.linear_velocity, w * R[k]);
  }
  const double R_tool = offsets + std::sqrt(num::dot(c.tool.origin, c.tool.origin));
  b.angular_velocity = w;
  b.angular_acceleration = alpha;
  b.linear_acceleration = 9.81 + (alpha + w * w) * R_tool;
  b.linear_velocity = std::max(b.linear_velocity, w * R_tool);
  std::array<double, 7> along{};  // along[k]: chain length from the base to joint k's origin (k = 6: the tool)
  for (int k = 0; k < 6; ++k)
    along[k + 1] = along[k] + (k + 1 < 6 ? std::sqrt(num::dot(c.joints[k + 1].origin, c.joints[k + 1].origin))
                                         : std::sqrt(num::dot(c.tool.origin, c.tool.origin)));
  b.force = tool_force;
  for (int k = 0; k < 6; ++k) b.force += c.bodies[k].mass * acc[k];
  for (int i = 0; i < 6; ++i) {
    double n = tool_moment + (along[6] - along[i]) * tool_force;
    for (int k = i; k < 6; ++k)
      n += (along[k] - along[i] + std::sqrt(num::dot(c.bodies[k].com, c.bodies[k].com))) * c.bodies[k].mass * acc[k] +
           rot[k];
    b.torque = std::max(b.torque, n);
  }
  return b;
}

TEST(ScalingPlan, AnalyticWorstCaseBoundsFitTheFormats) {
  const Chain6 c = robot::make_chain<6>(racer3(), robot::DriveModel::with_drives);
  const Bounds b =
      analytic_bounds(c, kTable1Velocity, table1_acceleration(), 500 * std::sqrt(3.0), 50 * std::sqrt(3.0));
  const auto range = [](int bits) { return std::ldexp(1.0, 31 - bits); };
  std::printf(
      "analytic bounds (Racer 3, Table I): |ω| %.4g rad/s, |α| %.4g rad/s², |v| %.4g m/s, |a| %.4g m/s², "
      "|f| %.4g N, |n| %.4g N m\n",
      b.angular_velocity, b.angular_acceleration, b.linear_velocity, b.linear_acceleration, b.force, b.torque);
  EXPECT_LT(b.angular_velocity, range(FQ::AngularVelocity::fraction_bits));
  EXPECT_LT(b.angular_acceleration, range(FQ::AngularAcceleration::fraction_bits));
  EXPECT_LT(b.linear_velocity, range(FQ::LinearVelocity::fraction_bits));
  EXPECT_LT(b.linear_acceleration, range(FQ::LinearAcceleration::fraction_bits));
  EXPECT_LT(b.force, range(FQ::Force::fraction_bits));
  EXPECT_LT(b.torque, range(FQ::Torque::fraction_bits));
}

}  // namespace
}  // namespace cograsp::test
