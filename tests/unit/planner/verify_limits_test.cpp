// `verify` on the failing side, limit by limit: the moderate paper plan, its trajectory unchanged,
// held against one limit made tighter until the plan uses 1.04 of it (velocity, acceleration, jerk,
// torque with its speed curve, power in plan.json; the normal-force band on either side and the
// friction coefficient in its scenario). Exactly that limit must fail, every other pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "planner_host/io/input_error.hpp"
#include "planner_host/io/number_text.hpp"
#include "planner_host/planner/plan_dir.hpp"
#include "planner_host/planner/verify.hpp"
#include "tests/support/scenario_edit.hpp"
#include "tests/support/scratch.hpp"

namespace cograsp::planner {
namespace {

constexpr double kTarget = 1.04;  // the use of the tightened limit

class VerifyLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* d = std::getenv("COGRASP_PLAN_DIR");
    if (!d) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
    source_ = d;
    nominal_ = verify_plan(source_);
    ASSERT_TRUE(nominal_.passed()) << format_verify_report(nominal_);
  }

  double use(const std::string& constraint) const {
    for (const LimitUse& u : nominal_.uses)
      if (u.constraint == constraint) return u.worst;
    ADD_FAILURE() << "no constraint '" << constraint << "'";
    return 0;
  }

  // A copy of the plan with plan.json edited (and its scenario replaced by `scenario` if given).
  std::string edited(const std::string& name, const std::function<void(nlohmann::json&)>& edit,
                     const std::string& scenario = "") const {
    const auto dir = test::scratch_path("cograsp_verify_" + name);
    std::filesystem::create_directories(dir);
    for (const char* f : {"trajectory.csv"}) {
      std::filesystem::copy_file(source_ + "/" + f, dir / f, std::filesystem::copy_options::overwrite_existing);
    }
    nlohmann::json plan;
    std::ifstream(source_ + "/plan.json") >> plan;
    edit(plan);
    if (!scenario.empty()) plan["scenario_file"] = scenario;
    std::ofstream(dir / "plan.json") << plan.dump(2);
    return dir.string();
  }

  // Exactly the constraints starting with `failing` fail, at about kTarget; all others pass.
  void expect_only(const std::string& dir, const std::string& failing) const {
    const VerifyReport r = verify_plan(dir);
    EXPECT_FALSE(r.passed()) << format_verify_report(r);
    int failed = 0;
    for (const LimitUse& u : r.uses) {
      const bool named = u.constraint.rfind(failing, 0) == 0;
      if (u.worst > 1.01) {
        ++failed;
        EXPECT_TRUE(named) << u.constraint << " fails too (" << u.worst << ")";
        // Scaled limits give kTarget to rounding; the band is placed from trajectory.csv's f_N while
        // verify recomputes f_N from the object's motion (about 0.05 N of a 20 N half band).
        EXPECT_NEAR(u.worst, kTarget, 0.01) << u.constraint;
      }
    }
    EXPECT_GE(failed, 1) << "nothing fails";
  }

  // Index of robot 'left' joint_n's limits in plan.json.
  static nlohmann::json& joint(nlohmann::json& plan, int j) { return plan["limits"]["joints"][j]; }

  std::string source_;
  VerifyReport nominal_;
};

// verify's values, not only its verdicts, against the planner's own columns of trajectory.csv (joint
// rates from the path's derivatives and z; torques, power and contact forces from the coefficients):
// a verify that computed a constraint wrongly, by a constant factor say, would still pass the
// tightened limits below, since they are scaled by its own uses.
TEST_F(VerifyLimits, UsesAgreeWithThePlannersOwnColumns) {
  const Trajectory csv = read_trajectory(source_ + "/trajectory.csv");
  nlohmann::json plan;
  std::ifstream(source_ + "/plan.json") >> plan;
  const auto& joints = plan["limits"]["joints"];
  auto largest = [&](const std::string& column, const std::function<double(std::size_t, double)>& use) {
    const std::vector<double> x = csv.column(column);
    double m = 0;
    for (std::size_t i = 0; i < x.size(); ++i) m = std::max(m, use(i, x[i]));
    return m;
  };
  auto torque_limit = [](const nlohmann::json& l, double qd) {  // the curve, linear between its points
    const std::vector<double> v = l["torque_speed_rad_s"], t = l["torque_N_m"];
    const double a = std::abs(qd);
    if (a >= v.back()) return t.back();
    std::size_t k = 1;
    while (v[k] < a) ++k;
    return t[k - 1] + (t[k] - t[k - 1]) * (a - v[k - 1]) / (v[k] - v[k - 1]);
  };
  const std::vector<double> qd_r2_2 = csv.column("r2_qd2"), fN = csv.column("r1_fN");
  const double mu = 0.9 * std::tan(28 * M_PI / 180);
  auto ratio = [](double limit) { return [limit](std::size_t, double x) { return std::abs(x) / limit; }; };
  // Tolerances: ten times the differences measured (1e-5 velocity, 7.7e-4 jerk, where the
  // differences smooth its jumps; 2e-5 to 7e-5 for the others); for the acceleration (and the power,
  // whose inertial part follows it) the bound of verify's twice-applied central difference where
  // the jerk jumps, 2 J Δt / 3 (the plan's jerk switches sign at knots: 1.3e-3 of the limit, the
  // power 8.9e-4, measured).
  const double jerk_smear = 2 * joints[9]["jerk_rad_s3"].get<double>() * plan["period_s"].get<double>() / 3 /
                            joints[9]["acceleration_rad_s2"].get<double>();
  struct Expected {
    std::string constraint;
    double from_columns, tolerance;
  };
  const std::vector<Expected> expected = {
      {"velocity of robot 'right' joint_4", largest("r2_qd4", ratio(joints[9]["velocity_rad_s"])), 1e-4},
      {"acceleration of robot 'right' joint_4", largest("r2_qdd4", ratio(joints[9]["acceleration_rad_s2"])),
       jerk_smear},
      {"jerk of robot 'left' joint_6", largest("r1_qddd6", ratio(joints[5]["jerk_rad_s3"])), 5e-3},
      {"torque of robot 'right' joint_2",
       largest("r2_tau2", [&](std::size_t i, double x) { return std::abs(x) / torque_limit(joints[7], qd_r2_2[i]); }),
       5e-4},
      {"power of all robots",
       largest("power",
               [&](std::size_t, double x) {
                 const auto& w = plan["limits"]["power_W"];
                 return x >= 0 ? x / w[1].get<double>() : x / w[0].get<double>();
               }),
       jerk_smear},
      {"normal force at the contact of robot 'left'",
       largest("r1_fN", [](std::size_t, double x) { return std::abs(x - 100) / 20; }), 2e-4},
      {"friction cone at the contact of robot 'left'",
       largest("r1_fT", [&](std::size_t i, double x) { return x / (mu * fN[i]); }), 3e-4}};
  for (const Expected& e : expected) {
    const double v = use(e.constraint);
    std::printf("%-45s verify %.5f, planner %.5f\n", e.constraint.c_str(), v, e.from_columns);
    EXPECT_NEAR(v, e.from_columns, e.tolerance) << e.constraint;
  }
}

// Each joint limit kind: the joint with the largest use of it, its limit scaled to make that kTarget.
class VerifyJointLimits : public VerifyLimits {
 protected:
  void tighten(const char* key, int joint_index, const std::string& constraint) {
    const double u = use(constraint);
    expect_only(edited(key,
                       [&](nlohmann::json& p) {
                         joint(p, joint_index)[key] = joint(p, joint_index)[key].get<double>() * u / kTarget;
                       }),
                constraint);
  }
};

TEST_F(VerifyJointLimits, Velocity) {
  tighten("velocity_rad_s", 3, "velocity of robot 'left' joint_4");
}

TEST_F(VerifyJointLimits, Acceleration) {
  tighten("acceleration_rad_s2", 3, "acceleration of robot 'left' joint_4");
}

TEST_F(VerifyJointLimits, Jerk) {
  tighten("jerk_rad_s3", 2, "jerk of robot 'left' joint_3");
}

// The whole speed-dependent curve scaled: the use is the torque over the curve at the joint's speed.
TEST_F(VerifyLimits, TorqueUnderItsSpeedCurve) {
  const double u = use("torque of robot 'left' joint_3");
  expect_only(edited("torque",
                     [&](nlohmann::json& p) {
                       auto& t = joint(p, 2)["torque_N_m"];
                       for (auto& x : t) x = x.get<double>() * u / kTarget;
                     }),
              "torque of robot 'left' joint_3");
}

TEST_F(VerifyLimits, Power) {
  const double u = use("power of all robots");
  expect_only(edited("power",
                     [&](nlohmann::json& p) {
                       auto& w = p["limits"]["power_W"];
                       w = {w[0].get<double>() * u / kTarget, w[1].get<double>() * u / kTarget};
                     }),
              "power of all robots");
}

// The band [lo, hi] placed so that the plan's smallest (or largest) f_N, from trajectory.csv, uses
// kTarget of the half band on its side and the other side stays well inside.
class VerifyNormalForce : public VerifyLimits {
 protected:
  std::string band_scenario(const std::string& name, bool low) const {
    const Trajectory csv = read_trajectory(source_ + "/trajectory.csv");
    double fmin = INFINITY, fmax = -INFINITY;
    for (const char* c : {"r1_fN", "r2_fN"})
      for (const double f : csv.column(c)) fmin = std::min(fmin, f), fmax = std::max(fmax, f);
    const double half = fmax - fmin;
    const double mid = low ? fmin + kTarget * half : fmax - kTarget * half;
    const std::string band =
        "normal_force_N: {min: " + std::to_string(mid - half) + ", max: " + std::to_string(mid + half) + "}";
    return test::edited_scenario("examples/paper_moderate.yaml", name, {{"normal_force_N: {min: 80, max: 120}", band}});
  }
};

TEST_F(VerifyNormalForce, BelowItsBand) {
  expect_only(edited(
                  "normal_low", [](nlohmann::json&) {}, band_scenario("verify_normal_low", true)),
              "normal force at the contact");
}

TEST_F(VerifyNormalForce, AboveItsBand) {
  expect_only(edited(
                  "normal_high", [](nlohmann::json&) {}, band_scenario("verify_normal_high", false)),
              "normal force at the contact");
}

// The left robot's joint_3 moved by a constant offset in trajectory.csv until it uses kTarget of its
// URDF range (the task model keeps planned paths inside their ranges, so the plan must be edited):
// its rates are unchanged, and what else the offset moves (gravity torques, the tool's pose) stays
// inside its limits.
TEST_F(VerifyLimits, JointRange) {
  const Trajectory csv = read_trajectory(source_ + "/trajectory.csv");
  const int col = csv.column_index("r1_q3");
  const double lower = -2.704, upper = 1.57;  // racer3.urdf joint_3
  const double mid = 0.5 * (lower + upper), half = 0.5 * (upper - lower);
  double far = 0;  // the plan's q farthest below the middle
  for (const auto& row : csv.rows) far = std::min(far, row[col] - mid);
  const double offset = -kTarget * half - far;  // moves the farthest point to kTarget below
  const std::string dir = edited("range", [](nlohmann::json&) {});
  std::ofstream out(dir + "/trajectory.csv");
  for (std::size_t k = 0; k < csv.header.size(); ++k) out << (k ? "," : "") << csv.header[k];
  out << "\n";
  for (const auto& row : csv.rows) {
    for (std::size_t k = 0; k < row.size(); ++k)
      out << (k ? "," : "") << io::shortest_text(row[k] + (static_cast<int>(k) == col ? offset : 0.0));
    out << "\n";
  }
  out.close();
  expect_only(dir, "range of robot 'left' joint_3");
}

// plan.json's limits are checked before use, each refusal naming its key (a torque curve of
// mismatched lengths read past its buffer, no joints at all passed vacuously).
TEST_F(VerifyLimits, RefusesLimitsItCannotUse) {
  struct Bad {
    const char* name;
    std::function<void(nlohmann::json&)> edit;
    const char* key;
  };
  const std::vector<Bad> bad = {
      {"curve", [](nlohmann::json& p) { p["limits"]["joints"][2]["torque_N_m"].erase(0); }, "limits.joints[2]"},
      {"no_joints", [](nlohmann::json& p) { p["limits"]["joints"] = nlohmann::json::array(); }, "limits.joints"},
      {"power", [](nlohmann::json& p) { p["limits"]["power_W"] = {1200}; }, "limits.power_W"},
      {"jerk_scale", [](nlohmann::json& p) { p["jerk_scale"] = 0; }, "jerk_scale"},
      {"velocity", [](nlohmann::json& p) { p["limits"]["joints"][0]["velocity_rad_s"] = -1; },
       "limits.joints[0].velocity_rad_s"}};
  for (const Bad& b : bad) {
    try {
      verify_plan(edited(std::string("bad_") + b.name, b.edit));
      ADD_FAILURE() << b.name << ": accepted";
    } catch (const io::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(b.key), std::string::npos) << b.name << ": " << e.what();
    }
  }
  EXPECT_NO_THROW(verify_plan(edited("good", [](nlohmann::json&) {})));
}

TEST_F(VerifyLimits, FrictionCone) {
  const double u = use("friction cone at the contact of robot 'left'");
  const double mu = 0.9 * std::tan(28 * M_PI / 180) * u / kTarget;
  const std::string scenario = test::edited_scenario("examples/paper_moderate.yaml", "verify_cone",
                                                     {{"friction: {friction_angle_deg: 28, safety_factor: 0.9}",
                                                       "friction: {coefficient: " + std::to_string(mu) + "}"}});
  expect_only(edited(
                  "cone", [](nlohmann::json&) {}, scenario),
              "friction cone at the contact of robot 'left'");
}

}  // namespace
}  // namespace cograsp::planner
