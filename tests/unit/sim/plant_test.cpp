// The plant on its own: free fall, conservation of energy without friction and damping (rigid and
// elastic joints), a robot holding itself on strained gears, the drives' torque lag, and a slip that
// starts exactly where the friction cone says.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "planner_host/control/controller_setup.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/planner/plan_admittance.hpp"
#include "planner_host/planner/plan_dir.hpp"
#include "sim/bench/initial_state.hpp"
#include "sim/bench/sensor_models.hpp"
#include "sim/bench/sil_bench.hpp"
#include "sim/plant/integrator.hpp"
#include "tests/support/scratch.hpp"

namespace cograsp::sim {
namespace {

// The paper's robots from the moderate scenario as the SIL bench builds them, at their initial
// configuration, and the box far from the pads (no contact) unless placed.
PlantSetup paper_setup(const planner::PlanScenario& s, scenario::PlantModel model = scenario::PlantModel::ideal) {
  PlantSetup p = plant_setup(s, model);
  for (auto& r : p.robots) r.joint_torque_limit.fill(1e6);  // zero torque is commanded anyway
  return p;
}

std::vector<double> initial_state(const planner::PlanScenario& s, Vec3 object_at, bool elastic = false) {
  std::vector<double> y(elastic ? Plant::kElasticStates : Plant::kRigidStates, 0.0);
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j) {
      y[r * Plant::kRobotStates + j] = s.robot(r).setup().initial_q_rad[j];
      if (elastic) y[Plant::kMotors + r * Plant::kRobotStates + j] = s.robot(r).setup().initial_q_rad[j];
    }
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

// The same with elastic joints: the rotors' kinetic energy and the gears' strain join the sum.
TEST(Plant, EnergyIsConservedWithElasticJoints) {
  PlantSetup setup = paper_setup(scenario(), scenario::PlantModel::realistic);
  for (auto& r : setup.robots) {
    for (auto& d : r.chain.drives) d.viscous = d.coulomb_positive = d.coulomb_negative = 0;
    r.gear_damping_N_m_s_per_rad.fill(0);
  }
  Plant plant(setup);
  ASSERT_EQ(plant.state_count(), Plant::kElasticStates);
  std::vector<double> y0 = initial_state(scenario(), {0, 2.0, 1.0}, true);
  for (int j = 0; j < 6; ++j) y0[Plant::kMotors + j] += 1e-3;  // gears strained: the joints ring
  Integrator integ(plant, y0, 1e-9);
  const double e0 = plant.energy(integ.state());
  std::vector<RootEvent> events;
  double worst = 0, swing = 0;
  for (int n = 1; n <= 100; ++n) {
    integ.advance_to(0.0002 * n, events);  // 20 ms: the wrist links ring at up to 15 kHz
    worst = std::max(worst, std::abs(plant.energy(integ.state()) - e0));
    swing = std::max(swing, std::abs(integ.state()[Plant::kMotors] - integ.state()[0] - 1e-3));
  }
  EXPECT_LT(worst, 1e-5 * std::abs(e0) + 1e-4) << "E0 = " << e0;
  EXPECT_GT(swing, 1e-4) << "the gear strain must move";
}

// On strained gears (θ − q = g(q) / K) and with the holding torques applied, the robots stay where
// they are; with unstrained gears they sag by about g(q) / K before the damping settles them.
TEST(Plant, ElasticRobotsHoldOnStrainedGears) {
  const PlantSetup setup = paper_setup(scenario(), scenario::PlantModel::realistic);
  const Plant plant(setup);
  std::vector<double> y0 = initial_state(scenario(), {0, 2.0, 1.0}, true);
  const auto tau = holding_torques(plant, y0.data());
  std::vector<double> strained = y0;
  double sag = 0;
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j) {
      const double d = tau[r][j] / setup.robots[r].gear_stiffness_N_m_per_rad[j];
      strained[Plant::kMotors + r * Plant::kRobotStates + j] += d;
      sag = std::max(sag, std::abs(d));
    }
  ASSERT_GT(sag, 1e-4);  // 30 N m on 4e4 N m/rad
  for (const auto* start : {&strained, &y0}) {
    Plant p(setup);
    p.set_applied_torques(tau, 0);
    Integrator integ(p, *start);
    std::vector<RootEvent> events;
    integ.advance_to(0.05, events);
    double moved = 0;
    for (int r = 0; r < 2; ++r)
      for (int j = 0; j < 6; ++j)
        moved = std::max(moved, std::abs(integ.state()[r * Plant::kRobotStates + j] - y0[r * Plant::kRobotStates + j]));
    if (start == &strained)
      EXPECT_LT(moved, 1e-7);
    else
      EXPECT_GT(moved, 0.2 * sag);
  }
}

// The drive's first-order torque loop: a step of the command reaches 1 − 1/e of it after 1/ω, and
// the joint acceleration does not jump with the command as on the ideal plant.
TEST(Plant, DrivesApplyAStepThroughTheirTorqueLoop) {
  const PlantSetup setup = paper_setup(scenario(), scenario::PlantModel::realistic);
  const double w = 2 * M_PI * setup.robots[0].torque_bandwidth_hz[0];
  ASSERT_EQ(setup.robots[0].torque_bandwidth_hz[0], 800.0);
  Plant plant(setup);
  std::array<std::array<double, 6>, 2> zero{}, step{};
  step[0][0] = 10;
  plant.set_applied_torques(zero, 0.1);
  plant.set_joint_torques(step, 0.1);
  EXPECT_NEAR(plant.applied_torque(0, 0, 0.1), 0.0, 1e-12);
  EXPECT_NEAR(plant.applied_torque(0, 0, 0.1 + 1 / w), 10 * (1 - std::exp(-1.0)), 1e-9);
  EXPECT_NEAR(plant.applied_torque(0, 0, 0.2), 10.0, 1e-9);
  const std::vector<double> y = initial_state(scenario(), {0, 2.0, 1.0}, true);
  std::vector<double> before(y.size()), after(y.size());
  Plant held(setup);
  held.set_applied_torques(zero, 0.1);
  held.derivatives(0.1, y.data(), before.data());
  plant.derivatives(0.1, y.data(), after.data());
  EXPECT_EQ(after[Plant::kMotors + 6], before[Plant::kMotors + 6]) << "no jump at the step";
  plant.derivatives(0.1 + 5 / w, y.data(), after.data());
  EXPECT_GT(after[Plant::kMotors + 6] - before[Plant::kMotors + 6],
            0.99 * 10 / setup.robots[0].chain.drives[0].rotor_inertia);
}

// The realistic plant takes the gears from the drive files: a file without a joint's stiffness is
// refused naming the key, and the same scenario still makes an ideal plant.
TEST(Plant, TheRealisticPlantNeedsEveryGearStiffness) {
  const std::string dir = test::scratch_path("cograsp_plant_gears").string();
  std::filesystem::create_directories(dir);
  std::ifstream drives_in(COGRASP_SOURCE_DIR "/examples/robots/racer3.drives.yaml");
  std::ofstream drives_out(dir + "/racer3.drives.yaml");
  for (std::string line; std::getline(drives_in, line);)
    if (line.find("gear_stiffness_N_m_per_rad") == std::string::npos) drives_out << line << "\n";
  drives_out.close();
  std::ifstream scenario_in(COGRASP_SOURCE_DIR "/examples/paper_moderate.yaml");
  std::ofstream scenario_out(dir + "/scenario.yaml");
  for (std::string line; std::getline(scenario_in, line);) {
    if (const std::size_t p = line.find(" robots/racer3.urdf"); p != std::string::npos)
      line.replace(p, 19, " " COGRASP_SOURCE_DIR "/examples/robots/racer3.urdf");
    if (const std::size_t p = line.find(" robots/racer3.drives.yaml"); p != std::string::npos)
      line.replace(p, 26, " " + dir + "/racer3.drives.yaml");
    scenario_out << line << "\n";
  }
  scenario_out.close();
  const planner::PlanScenario s(dir + "/scenario.yaml");
  EXPECT_NO_THROW(plant_setup(s, scenario::PlantModel::ideal));
  try {
    plant_setup(s, scenario::PlantModel::realistic);
    FAIL() << "a realistic plant without gear stiffness";
  } catch (const io::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("racer3.drives.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("joints.joint_1.gear_stiffness_N_m_per_rad"), std::string::npos) << what;
  }
  EXPECT_TRUE(plant_setup(scenario(), scenario::PlantModel::realistic).elastic_joints);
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

// The planner's contact loop (task/contact_loop.hpp) models this plant and this controller: its
// defaults must be theirs, and the pads' friction comes from the scenario for both.
TEST(ContactLoopParameters, AreTheSilPlantsAndTheControllersOwn) {
  const task::ContactLoopParameters loop;
  EXPECT_EQ(loop.ft_filter_hz, SensorSettings{}.ft_filter_hz);
  EXPECT_EQ(loop.position_bandwidth_hz, control_setup::ControllerSettings{}.position_bandwidth_hz);
  EXPECT_TRUE(loop.latency);
  const planner::PlanScenario s(COGRASP_SOURCE_DIR "/examples/paper_fast.yaml");
  const scenario::Scenario& g = *s.grasp();
  const task::ContactLoopParameters p = planner::contact_loop_parameters(g);
  const PlantSetup plant = plant_setup(s, scenario::PlantModel::realistic);
  EXPECT_EQ(p.tangential_stiffness_N_m, plant.contact.friction.sigma0_per_m * g.contact.grasp_force_N);
  EXPECT_EQ(p.tangential_damping_N_s_m, plant.contact.friction.sigma1_s_per_m * g.contact.grasp_force_N);
  EXPECT_EQ(p.contact_stiffness_N_m, plant.contact.stiffness_N_m);
  EXPECT_EQ(p.contact_damping_N_s_m, plant.contact.damping_N_s_m);
  EXPECT_EQ(p.regulation_bandwidth_hz, g.grasp_control.bandwidth_hz);
  EXPECT_EQ(LuGre{}.sigma0_per_m, g.sil.bristle_stiffness_per_m);  // the scenario's default is LuGre's
  EXPECT_EQ(LuGre{}.sigma1_s_per_m, g.sil.bristle_damping_s_per_m);
}

}  // namespace
}  // namespace cograsp::sim
