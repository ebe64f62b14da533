// The plant on its own: free fall, conservation of energy without friction and damping, and a slip
// that starts exactly where the friction cone says.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "planner_host/planner/plan_dir.hpp"
#include "sim/bench/sil_bench.hpp"
#include "sim/plant/integrator.hpp"

namespace cograsp::sim {
namespace {

// The paper's robots from the moderate scenario as the SIL bench builds them, at their initial
// configuration, and the box far from the pads (no contact) unless placed.
PlantSetup paper_setup(const planner::PlanScenario& s) {
  PlantSetup p = plant_setup(s);
  for (auto& r : p.robots) r.joint_torque_limit.fill(1e6);  // zero torque is commanded anyway
  return p;
}

std::vector<double> initial_state(const planner::PlanScenario& s, Vec3 object_at) {
  std::vector<double> y(Plant::kStates, 0.0);
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j) y[r * Plant::kRobotStates + j] = s.robot(r).setup().initial_q_rad[j];
  for (int k = 0; k < 3; ++k) y[Plant::kObject + k] = object_at[k];
  y[Plant::kObject + 3] = 1;  // identity quaternion
  return y;
}

const planner::PlanScenario& scenario() {
  static const planner::PlanScenario s(COGRASP_SOURCE_DIR "/examples/paper_moderate.yaml");
  return s;
}

TEST(Plant, AReleasedObjectFallsAtGravity) {
  PlantSetup setup = paper_setup(scenario());
  Plant plant(setup);
  // Hold the robots still against gravity is not needed here: only the box is looked at.
  Integrator integ(plant, initial_state(scenario(), {0, 2.0, 1.0}));  // far from both pads
  std::vector<RootEvent> events;
  integ.advance_to(0.3, events);
  EXPECT_TRUE(events.empty());
  const double z = integ.state()[Plant::kObject + 2], vz = integ.state()[Plant::kObject + 9];
  EXPECT_NEAR(vz, -9.81 * 0.3, 1e-6);
  EXPECT_NEAR(z, 1.0 - 0.5 * 9.81 * 0.09, 1e-6);
}

TEST(Plant, EnergyIsConservedWithoutFrictionAndDamping) {
  PlantSetup setup = paper_setup(scenario());
  for (auto& r : setup.robots)
    for (auto& d : r.chain.drives) d.viscous = d.coulomb_positive = d.coulomb_negative = 0;
  Plant plant(setup);
  std::vector<double> y0 = initial_state(scenario(), {0, 2.0, 1.0});
  for (int k = 0; k < 3; ++k) y0[Plant::kObject + 10 + k] = 2.0 + k;  // a tumbling box
  y0[Plant::kObject + 7] = 0.5;
  Integrator integ(plant, y0, 1e-10);
  const double e0 = plant.energy(integ.state());
  std::vector<RootEvent> events;
  double worst = 0;
  for (int n = 1; n <= 50; ++n) {
    integ.advance_to(0.01 * n, events);  // the robots fall and swing under gravity with zero torque
    worst = std::max(worst, std::abs(plant.energy(integ.state()) - e0));
  }
  EXPECT_LT(worst, 1e-5 * std::abs(e0) + 1e-4) << "E0 = " << e0;
}

// A block pressed on a plane with f_N, pulled by a tangential load that grows slowly: it sticks
// (moving only by the bristles' elastic deflection, below μ/σ0) until the load passes μ f_N, and
// slides from there. The integration is explicit with a step far below the bristle time constants.
TEST(LuGre, SlipStartsExactlyWhereTheLoadPassesMuTimesTheNormalForce) {
  const LuGre friction;
  const double fN = 100, m = 1.6, ramp = 20;  // N, kg, N/s
  const double dt = 1e-6;
  double x = 0, v = 0, z = 0, load_at_slip = -1;
  for (double t = 0; t < 4 && load_at_slip < 0; t += dt) {
    const double load = ramp * t;
    const double rate = friction.bristle_rate(z, v, std::abs(v));
    const double f = friction.force(fN, z, rate);
    v += dt * (load + f) / m;
    x += dt * v;
    z += dt * rate;
    if (v > 1e-3) load_at_slip = load;  // sliding at 1 mm/s
  }
  const double limit = friction.mu * fN;
  std::printf("slides at a load of %.3f N, mu f_N = %.3f N\n", load_at_slip, limit);
  EXPECT_NEAR(load_at_slip, limit, 0.01 * limit) << "slides at " << load_at_slip << " N, μ f_N = " << limit;
  EXPECT_LT(x, 5e-3) << "no creep before the limit";
}

TEST(LuGre, StuckContactHoldsWithoutCreepBelowTheLimit) {
  const LuGre friction;
  const double fN = 100, m = 1.6, load = 0.95 * friction.mu * fN, dt = 1e-6;
  double x = 0, v = 0, z = 0, x_at_1s = 0;
  for (int n = 0; n < 2000000; ++n) {  // 2 s; the load comes as a step at t = 0
    const double rate = friction.bristle_rate(z, v, std::abs(v));
    v += dt * (load + friction.force(fN, z, rate)) / m;
    x += dt * v;
    z += dt * rate;
    if (n == 999999) x_at_1s = x;
  }
  // The step makes the block jump a little while the bristles load up; then it stands: the bristles
  // carry the load at σ0 f_N z = load, and nothing creeps in the second second.
  EXPECT_NEAR(friction.sigma0_per_m * fN * z, load, 1e-6 * load);
  EXPECT_LT(std::abs(x - x_at_1s), 1e-9);
  EXPECT_LT(std::abs(v), 1e-9);
  EXPECT_LT(x, 1e-3);
}

}  // namespace
}  // namespace cograsp::sim
