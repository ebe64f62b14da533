// The cubic fan against the direct check: for states and end values like those DP3 tries, the fan's
// verdict equals Problem::feasible at every checkpoint of Segment::cubic (with z > 0 there), except
// where the end value lies on the edge of the feasible set to rounding.
// The minorant equals the curve at its speed to rounding (1e-9 relative).
#include <gtest/gtest.h>

#include <random>

#include "planner_host/planner/cubic_fan.hpp"
#include "planner_host/planner/plan_task.hpp"
#include "planner_host/planner/reachability.hpp"
#include "tests/support/robots.hpp"

namespace cograsp::planner {
namespace {

bool direct(const Problem& p, int k, const ZState& from, double z_end, bool jerk) {
  const Segment seg = Segment::cubic(from, z_end, p.h());
  for (int c = 1; c <= p.N_ch; ++c) {
    const ZState x = seg.at(c * p.h() / p.N_ch);
    if (!(x.z > 0) || !p.feasible(p.sample(k, c), x.z, x.dz, x.ddz, jerk)) return false;
  }
  return true;
}

// The constraint most violated along the cubic (for the tally of what decided).
Kind deciding(const Problem& p, int k, const ZState& from, double z_end, bool jerk) {
  const Segment seg = Segment::cubic(from, z_end, p.h());
  Ratio w{-INFINITY, Kind::velocity, 0};
  for (int c = 1; c <= p.N_ch; ++c) {
    const ZState x = seg.at(c * p.h() / p.N_ch);
    const Ratio r = p.worst(p.sample(k, c), x.z, x.dz, x.ddz, jerk);
    if (r.value > w.value) w = r;
  }
  return w.kind;
}

struct Tally {
  int feasible = 0, infeasible = 0, on_an_edge = 0;
  std::array<int, 7> infeasible_by_kind{};  // by Kind
};

// Random states near the second-order optimum (z below it, z' admissible, z'' within the jerk
// limit's reach) and end values across DP3's window around the continuation's prediction.
Tally compare(const Problem& p, bool jerk, int trials, unsigned seed) {
  const SecondOrderResult bound = solve_second_order(p);
  EXPECT_TRUE(bound.feasible);
  CubicFan fan(p, jerk);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Tally t;
  const double h = p.h();
  for (int n = 0; n < trials; ++n) {
    const int k = 1 + static_cast<int>(u(rng) * (p.N_s - 3));
    const Sample& x = p.sample(k, 0);
    const double z = (0.3 + 0.7 * u(rng)) * bound.z[k * p.N_ch];
    const Interval I = admissible_dz(p, x, z);
    if (I.empty() || !std::isfinite(I.lo) || !std::isfinite(I.hi)) continue;
    double Z2 = INFINITY;
    for (int j = 0; j < p.n_joints; ++j)
      if (std::abs(x.joints[j].dq) > 1e-9)
        Z2 = std::min(Z2, 2 * p.limits[j].jerk / (std::abs(x.joints[j].dq) * std::sqrt(z)));
    // Half the states anywhere in that range (mostly the jerk decides), half riding the optimum
    // with little z'' (where torque, power, normal force and the cone decide).
    const bool riding = n % 2 == 1;
    const double slope = (bound.z[k * p.N_ch + 1] - bound.z[k * p.N_ch]) * (p.N_s - 1) * p.N_ch;
    const ZState from = riding
                            ? ZState{bound.z[k * p.N_ch] * (0.97 + 0.03 * u(rng)), slope, (2 * u(rng) - 1) * 0.05 * Z2}
                            : ZState{z, I.lo + u(rng) * (I.hi - I.lo), (2 * u(rng) - 1) * Z2};
    const double pred = from.z + from.dz * h + 0.5 * from.ddz * h * h;
    const double w = riding ? 0.05 * from.z : (std::abs(from.ddz) + Z2) * h * h / 3;
    // The constraints proven over the affine bounds alone, over all the end values tried, or over
    // the middle half of them (the others are then checked in full).
    const double tried = n % 3 == 0 ? INFINITY : n % 3 == 1 ? w : 0.5 * w;
    fan.aim(k, from, {pred - tried, pred + tried});
    for (int m = 0; m < 20; ++m) {
      const double z_end = pred + (2 * u(rng) - 1) * w;
      const bool want = direct(p, k, from, z_end, jerk), got = fan.feasible(z_end);
      if (got != want) {
        // Only where the direct verdict itself changes within a relative 1e-9 of the end value.
        const bool edge = direct(p, k, from, z_end * (1 + 1e-9), jerk) != want ||
                          direct(p, k, from, z_end * (1 - 1e-9), jerk) != want;
        EXPECT_TRUE(edge) << "k " << k << " z " << z << " z' " << from.dz << " z'' " << from.ddz << " z_end " << z_end
                          << ": fan " << got << ", direct " << want;
        ++t.on_an_edge;
      }
      ++(want ? t.feasible : t.infeasible);
      if (!want) ++t.infeasible_by_kind[static_cast<int>(deciding(p, k, from, z_end, jerk))];
      if (want) {
        EXPECT_TRUE(z_end >= fan.affine_bounds().lo && z_end <= fan.affine_bounds().hi);
      }
    }
  }
  return t;
}

// Each constraint that should matter decided some of the infeasible verdicts, so that leaving its
// check out of the fan would show.
void expect_decided_by(const Tally& t, std::initializer_list<Kind> kinds) {
  for (Kind k : kinds) EXPECT_GT(t.infeasible_by_kind[static_cast<int>(k)], 100) << kind_name(k);
}

const Problem& paper_fast() {
  static const Problem p = load_plan_task(test::source_path("examples/paper_fast.yaml"))->problem(102, 10);
  return p;
}

TEST(CubicFan, AgreesWithTheDirectCheckOnThePaperScenario) {
  const Tally t = compare(paper_fast(), true, 3000, 1);
  // Both verdicts common, so that the comparison has something to compare.
  EXPECT_GT(t.feasible, 5000);
  EXPECT_GT(t.infeasible, 5000);
  EXPECT_LE(t.on_an_edge, 3);
  expect_decided_by(t, {Kind::velocity, Kind::acceleration, Kind::jerk, Kind::power, Kind::friction_cone});
}

// The paper's fast motion rides velocity, power and the friction cone; with its torque curves
// lowered and the normal-force band narrowed, torque and normal force decide as well.
TEST(CubicFan, AgreesWithTheDirectCheckWhereTorqueAndNormalForceDecide) {
  Problem p = paper_fast();
  for (JointLimit& l : p.limits) {
    std::vector<double> T = l.torque.torque();
    for (double& t : T) t *= 0.45;
    l.torque = TorqueCurve(l.torque.speed(), T);
  }
  p.normal_min = 95, p.normal_max = 104;
  const Tally t = compare(p, true, 3000, 3);
  EXPECT_GT(t.feasible, 5000);
  EXPECT_LE(t.on_an_edge, 3);
  expect_decided_by(t, {Kind::torque, Kind::normal_force});
}

TEST(CubicFan, AgreesWithTheDirectCheckWithoutJerkLimits) {
  const Tally t = compare(paper_fast(), false, 1000, 2);
  EXPECT_GT(t.feasible, 2000);
  EXPECT_GT(t.infeasible, 1000);
  EXPECT_LE(t.on_an_edge, 1);
  expect_decided_by(t, {Kind::velocity, Kind::power, Kind::friction_cone});
}

// The fast path's torque line lies below the curve up to its speed and meets it there: on the
// shipped drive curves (flat, then falling) and on random piecewise-linear ones.
TEST(TorqueMinorant, LiesBelowTheCurveUpToItsSpeedAndMeetsItThere) {
  std::vector<TorqueCurve> curves;
  for (const JointLimit& l : paper_fast().limits) curves.push_back(l.torque);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 50; ++n) {
    std::vector<double> v{0}, T{50 + 300 * u(rng)};
    for (int k = 0; k < 4; ++k) v.push_back(v.back() + 0.1 + 3 * u(rng)), T.push_back(10 + 300 * u(rng));
    curves.emplace_back(v, T);
  }
  for (const TorqueCurve& c : curves)
    for (const double speed : {0.5 * c.speed().back(), 0.9 * c.speed().back(), 1.3 * c.speed().back()}) {
      const TorqueMinorant m = torque_minorant(c, speed);
      EXPECT_NEAR(m.at_rest - m.slope * speed, c.at(speed), 1e-9 * c.at(speed));
      for (int i = 0; i <= 1000; ++i) {
        const double v = speed * i / 1000;
        EXPECT_GE(c.at(v) - (m.at_rest - m.slope * v), -1e-9 * c.at(v)) << "at " << v;
      }
      // The tightest line through that point touches the curve at a breakpoint before it too.
      double closest = INFINITY;
      for (std::size_t k = 0; k < c.speed().size() && c.speed()[k] < speed; ++k)
        closest = std::min(closest, c.torque()[k] - (m.at_rest - m.slope * c.speed()[k]));
      EXPECT_LT(closest, 1e-9 * c.at(0)) << "speed " << speed;
    }
  EXPECT_EQ(torque_minorant(TorqueCurve(), 1.0).at_rest, INFINITY);
}

}  // namespace
}  // namespace cograsp::planner
