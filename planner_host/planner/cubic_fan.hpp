// All the cubics that DP3 tries from one state over one grid interval (section V.C), as one family.
// The cubic that continues (z, z', z'') at s_k and ends at z_e is, at every checkpoint, affine in
// z_e: (z, z', z'')(σ) = base(σ) + z_e (σ³, 3σ², 6σ) / h³. So the constraints that are affine in
// (z, z') — the joint velocity (as z below the velocity-limit curve), the joint acceleration (32),
// the normal force (36) — bound z_e to one interval, found once per state, and the others (jerk
// (33), torque (34), power (35), the friction cone (37)) keep their linear parts per checkpoint as
// a + b z_e: one end value then costs a square root and a few multiply-adds per constraint and
// checkpoint instead of evaluating every constraint anew. Same verdicts as Problem::feasible at
// the checkpoints of Segment::cubic (to rounding); DP3 spends most of its time here.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "planner_host/planner/interval.hpp"
#include "planner_host/planner/problem.hpp"
#include "planner_host/planner/segment.hpp"

namespace cograsp::planner {

class CubicFan {
 public:
  CubicFan(const Problem& problem, bool check_jerk);

  // The cubics that continue `from` over grid interval k (from s_k to s_{k+1}).
  void aim(int k, const ZState& from);
  // The end values that the affine constraints allow at every checkpoint (empty: none).
  const Interval& affine_bounds() const { return bounds_; }
  // True when the cubic to z_end meets every constraint at the interval's N_ch checkpoints, with
  // z > 0 there.
  bool feasible(double z_end) const;

 private:
  struct Affine {  // a + b z_e
    double a = 0, b = 0;
    double at(double z_end) const { return a + b * z_end; }
  };
  // Per joint, all kMaxJoints of them: a fixed size that Eigen evaluates in SIMD registers; the
  // joints beyond n_joints hold zeros against infinite limits.
  using Joints = Eigen::Array<double, kMaxJoints, 1>;
  // One checkpoint, by constraint and joint.
  struct Checkpoint {
    Affine z;
    Joints jerk_a = Joints::Zero(), jerk_b = Joints::Zero();      // the joint jerk over √z
    Joints torque_a = Joints::Zero(), torque_b = Joints::Zero();  // the torque without its √z term,
    Joints torque_d = Joints::Zero();                             // which is torque_d √z
    Affine power;                                                 // power = power √z + power_z z
    double power_z = 0;
    std::array<Affine, kMaxContacts> normal{}, tangential1{}, tangential2{};
  };
  bool torque_holds_on_its_curve(int c, double z_end, double rz) const;  // the slow path

  const Problem& p_;
  Joints jerk_limit_ = Joints::Constant(INFINITY);  // infinite when jerk is not checked
  // Within the torque curve's minorant (torque_at_rest_ - torque_slope_ √z at a sample) a torque
  // needs no look-up of its curve.
  Joints torque_at_rest_ = Joints::Constant(INFINITY);
  std::vector<Joints> torque_slope_;      // per sample: the minorant's slope times |q'|
  std::vector<double> z_velocity_limit_;  // at every sample
  std::vector<Checkpoint> checkpoints_;   // c = 1 .. N_ch at index c - 1
  int first_sample_ = 0;                  // of grid point k
  Interval bounds_{1, -1};
};

}  // namespace cograsp::planner
