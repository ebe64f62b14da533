// The linearised contact loop (task/contact_loop.hpp) and the choice of the normal axis made with it
// (task/admittance_choice.hpp): a closed form where the robot is a stiff direct drive, the damping
// the paper's racer3 loses with a lighter normal axis down to instability, and the choice's verdicts
// on both sides.
#include "planner_host/task/contact_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "planner_host/task/admittance_choice.hpp"
#include "planner_host/task/task_model.hpp"

namespace cograsp::task {
namespace {

struct Racer3 {
  scenario::Scenario scenario = scenario::load_scenario(COGRASP_SOURCE_DIR "/examples/paper_fast.yaml");
  TaskModel model{scenario};
  std::array<DriveLoop, 6> drives() const {
    std::array<DriveLoop, 6> d{};
    for (int j = 0; j < 6; ++j) {
      const robot::DriveData& dd = model.robot(0).setup().robot.joints[static_cast<std::size_t>(j)].drive;
      d[static_cast<std::size_t>(j)] = {dd.gear_stiffness_N_m_per_rad, dd.gear_damping_N_m_s_per_rad, 800};
    }
    return d;
  }
  ContactLoop loop(double s, const std::array<DriveLoop, 6>& d, const ContactLoopParameters& p) const {
    return ContactLoop(model.robot(0).chain(), d, model.configuration(s)[0], model.robot(0).initial_q(), p);
  }
};

const Racer3& racer3() {
  static const Racer3 r;
  return r;
}

scenario::AdmittanceSettings normal_mass(double k_M) {
  scenario::AdmittanceSettings a;
  a.k_M[0] = k_M;
  return a;
}

// The least damped pole between 20 and 100 Hz: where the gears ring against the pad.
Mode contact_mode(const std::vector<std::complex<double>>& poles) {
  Mode worst{INFINITY, 0};
  for (const auto s : poles) {
    const Mode m = mode_of(s);
    if (m.frequency_hz > 20 && m.frequency_hz < 100 && m.damping_ratio < worst.damping_ratio) worst = m;
  }
  return worst;
}

// With gears a thousand times stiffer, a torque loop of 100 kHz, no latency, no sensor filter, no
// regulation and no friction, the robot does what the admittance asks, and the normal axis on the
// pad is m₁ s² + (d₁ + c) s + (k₁ + k_c) = 0 (the controller's semi-implicit Euler and the torque's
// zero-order hold move it by a few per cent at 400 µs; the gears, overdamped, do not ring).
TEST(ContactLoop, AStiffDirectDriveHasTheAdmittancesContactPole) {
  std::array<DriveLoop, 6> stiff = racer3().drives();
  for (DriveLoop& d : stiff) d = {d.gear_stiffness_N_m_per_rad * 1e3, d.gear_damping_N_m_s_per_rad * 1e3, 1e5};
  ContactLoopParameters p;
  p.latency = false, p.ft_filter_hz = 1e9, p.regulation_bandwidth_hz = 0;
  p.tangential_stiffness_N_m = 0, p.tangential_damping_N_s_m = 0;
  const ContactLoop loop = racer3().loop(0.0, stiff, p);
  scenario::AdmittanceSettings a;
  a.xi[0] = 0.5;  // a clearly oscillating pole (ζ ≈ 0.2), not the paper's near-critical pair
  const double m = a.k_M[0] * loop.task_mass_kg(0), d = 2 * a.xi[0] * std::sqrt(a.K_E[0] * m);
  const double b = d + p.contact_damping_N_s_m, k = a.K_E[0] + p.contact_stiffness_N_m;
  const std::complex<double> expected = (-b + std::sqrt(std::complex<double>(b * b - 4 * m * k))) / (2 * m);
  double nearest = INFINITY;
  for (const auto s : loop.poles(a)) nearest = std::min(nearest, std::abs(s - expected));
  EXPECT_LT(nearest, 0.03 * std::abs(expected)) << "expected " << expected;
  // Not a coincidence of some other pole: the same loop with half the pad stiffness misses it.
  p.contact_stiffness_N_m /= 2;
  const ContactLoop softer = racer3().loop(0.0, stiff, p);
  double other = INFINITY;
  for (const auto s : softer.poles(a)) other = std::min(other, std::abs(s - expected));
  EXPECT_GT(other, 0.1 * std::abs(expected));
}

// The realistic plant rings at 40 Hz, the gears against the pad: the paper's axis keeps it damped by
// 0.1, a lighter normal axis less, and k_M,1 0.25 is unstable (the SIL's limit cycle at 45 Hz).
TEST(ContactLoop, ALighterNormalAxisRingsAndTooLightIsUnstable) {
  const ContactLoop loop = racer3().loop(0.0, racer3().drives(), ContactLoopParameters{});
  const Mode paper = contact_mode(loop.poles(normal_mass(1.0)));
  const Mode lighter = contact_mode(loop.poles(normal_mass(0.6)));
  const Mode unstable = contact_mode(loop.poles(normal_mass(0.25)));
  EXPECT_NEAR(paper.frequency_hz, 40, 5);
  EXPECT_GT(paper.damping_ratio, 0.09);
  EXPECT_LT(lighter.damping_ratio, paper.damping_ratio - 0.02);
  EXPECT_GT(lighter.damping_ratio, 0.05);
  EXPECT_LT(unstable.damping_ratio, 0);
}

TEST(AdmittanceChoice, KeepsDampingJudgesOnlyPolesItAddsOrWorsens) {
  const std::complex<double> gear{-0.04 * 1900, 1900}, contact{-0.10 * 250, 250};
  const std::vector<std::complex<double>> scenario{gear, contact};
  EXPECT_TRUE(keeps_damping(scenario, scenario, 0.06));                          // the robot's own 0.04
  EXPECT_TRUE(keeps_damping({gear, {-0.07 * 250, 250}}, scenario, 0.06));        // moved, still above
  EXPECT_FALSE(keeps_damping({gear, {-0.05 * 250, 250}}, scenario, 0.06));       // moved below ζ_min
  EXPECT_FALSE(keeps_damping({{-0.02 * 1900, 1900}, contact}, scenario, 0.06));  // the own pole worse
}

// The choice on the racer3 along the fast plan's path: the lightest axis whose ringing stays above
// ζ_min (0.6, the one the SIL measured best on the paper plans), a lighter one on gears twice as
// stiff, the paper's own where the gears are half as stiff (measured in the SIL: docs/controller.md).
TEST(AdmittanceChoice, TheLightestNormalAxisTheGearsKeepDamped) {
  const auto choose = [](double gear_scale) {
    std::array<DriveLoop, 6> d = racer3().drives();
    for (DriveLoop& x : d)
      x = {x.gear_stiffness_N_m_per_rad * gear_scale, x.gear_damping_N_m_s_per_rad * std::sqrt(gear_scale), 800};
    std::vector<ContactLoop> loops;
    for (const double s : {0.0, 0.5, 1.0}) loops.push_back(racer3().loop(s, d, ContactLoopParameters{}));
    return choose_admittance(loops, scenario::AdmittanceSettings{});
  };
  const AdmittanceChoice paper = choose(1.0), stiff = choose(2.0), soft = choose(0.5);
  EXPECT_DOUBLE_EQ(paper.admittance.k_M[0], 0.6);
  EXPECT_GE(paper.mode.damping_ratio, kAdmittanceDampingMin);
  EXPECT_NEAR(paper.drift_factor, std::sqrt(0.6), 1e-12);
  for (int i = 1; i < 6; ++i) EXPECT_EQ(paper.admittance.k_M[i], 1.0);
  EXPECT_EQ(paper.admittance.xi[0], 4.0);
  EXPECT_LT(stiff.admittance.k_M[0], 0.5);
  EXPECT_DOUBLE_EQ(soft.admittance.k_M[0], 1.0);
  EXPECT_THROW(choose_admittance({}, scenario::AdmittanceSettings{}), std::invalid_argument);
}

// Under the paper's law the regulation is off and its δ a constant: the loop has no pole at s = 0
// (no damping ratio would describe it) and the choice is made on the rest, the same gear ringing.
TEST(AdmittanceChoice, WithoutTheRegulationTheChoiceStands) {
  ContactLoopParameters paper_law;
  paper_law.regulation_bandwidth_hz = 0;
  const ContactLoop loop = racer3().loop(0.0, racer3().drives(), paper_law);
  const auto poles = loop.poles(scenario::AdmittanceSettings{});
  for (const auto s : poles) EXPECT_GT(std::abs(s), 1.0) << s;
  EXPECT_EQ(poles.size() + 1, racer3().loop(0.0, racer3().drives(), ContactLoopParameters{}).poles({}).size());
  std::vector<ContactLoop> loops;
  for (const double s : {0.0, 0.5, 1.0}) loops.push_back(racer3().loop(s, racer3().drives(), paper_law));
  const AdmittanceChoice c = choose_admittance(loops, scenario::AdmittanceSettings{});
  EXPECT_LT(c.admittance.k_M[0], 1.0);
  EXPECT_GE(c.mode.damping_ratio, kAdmittanceDampingMin);
}

}  // namespace
}  // namespace cograsp::task
