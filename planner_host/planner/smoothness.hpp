// How smooth a planned motion is, measured on its controller samples: the total variation of each
// joint's jerk (what a drive turns into vibration) and the sign changes of the path jerk s⃛.
#pragma once

#include <vector>

#include "planner_host/planner/plan.hpp"

namespace cograsp::planner {

// The joint jerk (eq. 2) as q''' ṡ³ + 3 q'' ṡ s̈ + q' s⃛: exact also at rest.
inline double joint_jerk(const JointMotion& p, int j, const ProfileSample& x) {
  const double rz = x.sdot;
  return p.dddq[j] * x.z * rz + 3 * p.ddq[j] * rz * x.sddot + p.dq[j] * x.sdddot;
}

struct Smoothness {
  std::vector<double> jerk_variation_rad_s3;  // per joint, Σ |Δ q⃛| over the samples
  double jerk_variation_in_limits = 0;        // Σ over joints of their variation over their jerk limit
  int path_jerk_sign_changes = 0;             // ignoring |s⃛| below 1e-6 of its largest value
};

Smoothness measure_smoothness(PlanTask& task, const Problem& problem, const std::vector<ProfileSample>& samples);

}  // namespace cograsp::planner
