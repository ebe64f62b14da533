// The scaling plan (docs/fixed-point-scaling.md) checked: the generic model runs on range probes
// that stand for the fixed-point formats, over states at the corners of the shipped robots' limits,
// and every quantity and every wide intermediate must stay within half of its format's range.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/support/chain_eval.hpp"
#include "tests/support/fixed_chain.hpp"
#include "tests/support/paper_limits.hpp"
#include "tests/support/range_probe.hpp"

namespace cograsp::test {
namespace {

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
    if (name != "Angle") {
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
