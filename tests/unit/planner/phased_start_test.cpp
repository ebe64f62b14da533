// The phased start (segment.hpp, segment_phased_start.cpp) against its definition: the end state it
// was asked for, the path jerk of each phase, its time against an independent integration of
// dσ/√z, the plain opening as its special case, and the refusals.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "planner_host/planner/segment.hpp"

namespace cograsp::planner {
namespace {

constexpr double J = 1000, h = 0.5;

// ∫ dσ / √z over [a, b] (z > 0 there, steep near a) by the midpoint rule on n panels in u, with
// σ = a + (b - a) u².
double time_between(const Segment& s, double a, double b, int n) {
  double t = 0;
  for (int i = 0; i < n; ++i) {
    const double u = (i + 0.5) / n;
    t += 2 * (b - a) * u / n / std::sqrt(s.at(a + (b - a) * u * u).z);
  }
  return t;
}

TEST(PhasedStart, MeetsTheEndStateWithTwoPhasesOfConstantJerk) {
  // Out of rest at a0 = 4, to ṡ = 1.5 with s̈ = 1 at σ = h: the acceleration falls, as friction
  // makes it on a torque-limited line.
  const ZState end{1.5 * 1.5, 2 * 1.0, 0};
  for (const double split : {0.25, 0.5, 0.75}) {
    Segment s;
    ASSERT_TRUE(Segment::phased_start(end, h, J, 4.0, split, s)) << split;
    EXPECT_TRUE(s.phased());
    EXPECT_EQ(s.shape(), Segment::Shape::start);
    EXPECT_NEAR(s.opening_acceleration(), 4.0, 1e-12);
    EXPECT_NEAR(s.phase_split(), split, 1e-12);
    const ZState e = s.end();
    EXPECT_NEAR(e.z, end.z, 1e-9);
    EXPECT_NEAR(e.dz, end.dz, 1e-7);
    // The ramp's end (t1 = a0 / J) and the switch between the phases: the path jerk is J, then
    // constant on each side of the switch, and z, z' are continuous there.
    std::array<double, 5> jumps{};
    ASSERT_EQ(s.jumps(jumps), 2);
    const double t1 = 4.0 / J;
    EXPECT_NEAR(jumps[0], J * t1 * t1 * t1 / 6, 1e-15);
    EXPECT_EQ(s.path_jerk(0.5 * jumps[0]), J);
    const double j2 = s.path_jerk(0.5 * (jumps[0] + jumps[1])), j3 = s.path_jerk(0.5 * (jumps[1] + h));
    EXPECT_EQ(s.path_jerk(jumps[0] + 0.1 * (jumps[1] - jumps[0])), j2);
    EXPECT_EQ(s.path_jerk(jumps[1] + 0.9 * (h - jumps[1])), j3);
    EXPECT_LT(j2 + j3, 0);  // the acceleration falls from 4 to 1 overall
    const ZState a = s.at(jumps[1] * (1 - 1e-9)), b = s.at(jumps[1] * (1 + 1e-9));
    EXPECT_NEAR(a.z, b.z, 1e-8);
    EXPECT_NEAR(a.dz, b.dz, 1e-6);
    // Its time, exact from the phases, against dσ/√z integrated past the ramp (√z ~ σ^(2/3) there).
    const double sigma1 = jumps[0];
    EXPECT_NEAR(s.duration(), s.time_to(sigma1) + time_between(s, sigma1, h, 20000), 1e-7 * s.duration());
    EXPECT_NEAR(s.time_to(sigma1), t1, 1e-12);
    for (double x = 0.01; x < h; x += 0.037) EXPECT_NEAR(s.sigma_at_time(s.time_to(x)), x, 1e-12);
  }
}

TEST(PhasedStart, AnEndOnTheOpeningsLineIsThePlainOpening) {
  // The double-S opening to z_end: a ramp to a1, then a1 held. Asked for its own end state and a1,
  // the phased start's jerks vanish and its time is the opening's.
  const Segment opening = Segment::start(2.0, h, J);
  ASSERT_LT(opening.junction(), h);
  const double a1 = opening.opening_acceleration();
  Segment s;
  ASSERT_TRUE(Segment::phased_start(opening.end(), h, J, a1, 0.5, s));
  EXPECT_NEAR(s.duration(), opening.duration(), 1e-12 * opening.duration());
  EXPECT_NEAR(s.path_jerk(0.5 * h), 0.0, 1e-6);
  EXPECT_NEAR(s.at(0.7 * h).z, opening.at(0.7 * h).z, 1e-10);
}

TEST(PhasedStart, RefusesWhatItCannotMake) {
  Segment s;
  const ZState end{2.25, 2.0, 0};
  EXPECT_FALSE(Segment::phased_start({0, 0, 0}, h, J, 4.0, 0.5, s));  // no speed to reach
  EXPECT_FALSE(Segment::phased_start(end, h, J, 0.0, 0.5, s));        // no opening acceleration
  EXPECT_FALSE(Segment::phased_start(end, h, 0.0, 4.0, 0.5, s));      // no jerk
  EXPECT_FALSE(Segment::phased_start(end, h, J, 4.0, 0.0, s));        // a split outside (0, 1)
  EXPECT_FALSE(Segment::phased_start(end, h, J, 4.0, 1.0, s));
  EXPECT_FALSE(Segment::phased_start(end, h, J, 60.0, 0.5, s));  // the ramp alone passes the speed
}

}  // namespace
}  // namespace cograsp::planner
