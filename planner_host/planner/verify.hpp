// `cograsp verify DIR`: re-checks a plan's trajectory.csv independently of the planner's
// coefficient tables. Joint velocities, accelerations and jerks by central differences of q(t) (the
// jerk's stencil (q[i+3] - 3 q[i+1] + 3 q[i-1] - q[i-3]) / 8Δt³ turns a rounding r of q into at most
// r / Δt³, which is reported and taken off);
// torques by RNEA at those, plus the grasp wrench from the object's motion (its pose along the path
// at s(t), differentiated in time, through the Newton–Euler equations and the wrench distribution
// 19–22); contact forces from the same wrenches; joint positions against their ranges. Reports the
// worst use of every limit.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cograsp::planner {

struct LimitUse {
  std::string constraint;  // e.g. "torque of robot 'left' joint_3"
  double worst = 0;        // largest value / limit
  double at_t = 0;
};

struct VerifyReport {
  std::vector<LimitUse> uses;  // one per constraint kind and robot
  double worst = 0;
  // What the rounding of q in trajectory.csv can add to the jerk from third differences, at most
  // (rad/s³, and as a share of that joint's limit): the jerk's use counts only what lies beyond it.
  double jerk_rounding_rad_s3 = 0, jerk_rounding_of_limit = 0;
  // plan.json's jerk_scale (cograsp plan --jerk-scale): the jerks are judged against the scenario's
  // own limits all the same, and the report says so.
  double jerk_scale = 1;
  bool passed() const { return worst <= 1.01; }  // the planner's checkpoints leave up to 1 %
};

// Throws io::InputError for a missing or malformed plan directory.
VerifyReport verify_plan(const std::string& dir);
std::string format_verify_report(const VerifyReport& r);
// The same as JSON: passed, worst, uses (constraint, worst, at_t), the jerk's rounding.
nlohmann::json verify_report_json(const VerifyReport& r);

}  // namespace cograsp::planner
