// All the cubics that DP3 tries from one state over one grid interval (section V.C), as one family.
// The cubic that continues (z, z', z'') at s_k and ends at z_e is, at every checkpoint, affine in
// z_e: (z, z', z'')(σ) = base(σ) + z_e (σ³, 3σ², 6σ) / h³. So the constraints that are affine in
// (z, z') — the joint velocity (as z below the velocity-limit curve), the joint acceleration (32),
// the normal force (36) — bound z_e to one interval, found once per state, and the others (jerk
// (33), torque (34), power (35), the friction cone (37)) keep their linear parts per checkpoint as
// a + b z_e: one end value then costs a square root and a few multiply-adds per constraint and
// checkpoint instead of evaluating every constraint anew. Over the range of end values DP3 will try
// from the state, interval bounds of those parts show which constraints cannot fail at which
// checkpoint; those are then skipped. Same verdicts as Problem::feasible at the checkpoints of
// Segment::cubic (to rounding); DP3 spends most of its time here.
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

  // The cubics that continue `from` over grid interval k (from s_k to s_{k+1}), to end values that
  // will mostly lie in `tried`: over it (within the affine bounds) the fan bounds each checkpoint's
  // constraints by interval arithmetic, and those that hold for every end value there are not
  // evaluated for end values there. Outside it every constraint is evaluated.
  void aim(int k, const ZState& from, const Interval& tried = {-INFINITY, INFINITY});
  // The end values that the affine constraints allow at every checkpoint (empty: none).
  const Interval& affine_bounds() const { return bounds_; }
  // True when the cubic to z_end meets every constraint at the interval's N_ch checkpoints, with
  // z > 0 there.
  bool feasible(double z_end) const;

 private:
  // Per joint, all kMaxJoints of them: a fixed size that Eigen evaluates in SIMD registers; the
  // joints beyond n_joints hold zeros against infinite limits.
  using Joints = Eigen::Array<double, kMaxJoints, 1>;
  // A quantity linear in the cubic's start state and its end value: r · (z, z', z'') + b z_e + c,
  // for one value or per joint. The base cubic (z_e = 0) is itself linear in the start state, so
  // r, b and c depend only on the interval and the checkpoint, not on the state (`enter`).
  template <class T>
  struct Linear {
    std::array<T, 3> r;  // responses to the start state's z, z', z''
    T b, c;
    T base(const ZState& s) const { return r[0] * s.z + r[1] * s.dz + r[2] * s.ddz + c; }
  };
  using LinearJoints = Linear<Joints>;
  // One checkpoint: what holds for every state of the interval, then (a, at the last aim) the
  // values at z_e = 0 for the present state; a quantity is then a + b z_e.
  struct Checkpoint {
    Linear<double> z;
    LinearJoints acceleration, jerk, torque;  // jerk over √z; torque without its √z term,
    Joints torque_d, torque_slope;            // which is torque_d √z; its line's slope times |q'|
    // The acceleration bounds z_e to [(-L - a) / b, (L - a) / b] with L = ±limit by the sign of b
    // (1/b kept); where b = 0 to nothing (L infinite), but then |a| <= limit must hold (`flat`).
    Joints acceleration_signed_limit, acceleration_inverse;
    bool flat = false;
    Linear<double> power;  // power over √z without its z term,
    double power_z = 0;    // which is power_z z
    std::array<Linear<double>, kMaxContacts> normal, tangential1, tangential2;
    double z_velocity_limit = 0, mu[kMaxContacts] = {};
    double z_a = 0, power_a = 0;
    Joints jerk_a, torque_a;
    std::array<double, kMaxContacts> normal_a{}, tangential1_a{}, tangential2_a{};
    // Which constraints must be evaluated for end values within proven_ (the others hold there).
    bool jerk_open = true, torque_open = true, power_open = true, cone_open = true;
  };
  void prove(Checkpoint& x, const Interval& W) const;
  void enter(int k);
  bool torque_holds_on_its_curve(int c, double z_end, double rz) const;  // the slow path

  const Problem& p_;
  Joints acceleration_limit_ = Joints::Constant(INFINITY);
  Joints jerk_limit_ = Joints::Constant(INFINITY);  // infinite when jerk is not checked
  // Within a line below the torque curve (torque_at_rest_ - slope |q̇|) a torque needs no look-up
  // of its curve.
  Joints torque_at_rest_ = Joints::Constant(INFINITY), torque_line_slope_ = Joints::Zero();
  std::vector<Checkpoint> checkpoints_;  // c = 1 .. N_ch at index c - 1
  int k_ = -1;                           // the interval entered
  Interval bounds_{1, -1};
  Interval proven_{1, -1};  // the tried end values within the bounds
};

}  // namespace cograsp::planner
