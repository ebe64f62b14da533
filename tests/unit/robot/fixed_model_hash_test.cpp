// The model hash a table and the controller must agree on: it sees every parameter as the firmware
// holds it, so a change the fixed-point formats can represent changes it, and one below their
// resolution (Length: 2^-28 m) does not; the order of the robots matters.
#include <gtest/gtest.h>

#include <cmath>

#include "planner_host/robot/fixed_chain.hpp"
#include "tests/support/robots.hpp"

namespace cograsp::robot {
namespace {

constexpr double kLengthLsb = 1.0 / (1 << 28);  // m, FixedQuantities::Length

test::Chain6 chain(const RobotDescription& r) {
  return make_chain<6>(r, DriveModel::with_drives);
}

std::uint64_t hash_of(const test::Chain6& a, const test::Chain6& b) {
  const PlacedChain robots[2] = {{a, {0, 0, -9.81}}, {b, {0, 0, -9.81}}};
  return fixed_model_hash(robots);
}

TEST(FixedModelHash, ChangesWithEveryRepresentableParameterChange) {
  const test::Chain6 racer = chain(test::racer3()), puma = chain(test::puma560());
  const std::uint64_t h = hash_of(racer, puma);
  EXPECT_EQ(hash_of(racer, puma), h);
  EXPECT_NE(hash_of(puma, racer), h);
  test::Chain6 moved = racer;
  moved.joints[3].origin.y += 4 * kLengthLsb;
  EXPECT_NE(hash_of(moved, puma), h);
  test::Chain6 heavier = racer;
  heavier.bodies[2].mass *= 1.001;
  EXPECT_NE(hash_of(heavier, puma), h);
  const PlacedChain tilted[2] = {{racer, {0.1, 0, -9.81}}, {puma, {0, 0, -9.81}}};
  EXPECT_NE(fixed_model_hash(tilted), h);
}

TEST(FixedModelHash, IgnoresWhatTheFirmwareCannotRepresent) {
  const test::Chain6 racer = chain(test::racer3()), puma = chain(test::puma560());
  test::Chain6 nudged = racer;
  // Moved to the middle of its raw value's rounding interval: the same raw value, a different double.
  const double raw = std::round(nudged.joints[3].origin.y / kLengthLsb);
  nudged.joints[3].origin.y = (raw + 0.25) * kLengthLsb;
  ASSERT_NE(nudged.joints[3].origin.y, racer.joints[3].origin.y);
  EXPECT_EQ(hash_of(nudged, puma), hash_of(racer, puma));
}

}  // namespace
}  // namespace cograsp::robot
