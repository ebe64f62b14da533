// The time-optimal path-following problem (30)–(37) in the form the solvers take: the coefficients
// of every constraint at the samples s_k + c h / N_ch (grid points and checkpoints), and the limits.
// Built from a cooperative-grasping task (both robots, the object, the contacts) or from a single
// robot's joint-space path. With z = ṡ², every constraint at a sample is a function of
// (z, z', z'') only; `ratios` returns each one's use of its limit (<= 1: satisfied).
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace cograsp::planner {

constexpr int kMaxJoints = 12;
constexpr int kMaxContacts = 2;

// Each constraint splits into parts linear in (z, z', z'') (the `_linear` functions, no constant
// term), constants and factors of √z: DP3's cubic fan (cubic_fan.hpp) evaluates the linear parts
// once per state and end-value direction, everything else evaluates them directly.
struct JointCoefficients {
  double dq = 0, ddq = 0, dddq = 0;           // q', q'', q''' (31)–(33)
  double a_Q = 0, b_Q = 0, c_Q = 0, d_Q = 0;  // Q = a_Q z' + b_Q z + c_Q + d_Q √z (34)
  // The joint acceleration q'' z + q' z' / 2 (32), and the joint jerk (33) over √z.
  double acceleration(double z, double dz) const { return ddq * z + 0.5 * dq * dz; }
  double jerk_over_rz(double z, double dz, double ddz) const { return dddq * z + 1.5 * ddq * dz + 0.5 * dq * ddz; }
  double torque_linear(double z, double dz) const { return a_Q * dz + b_Q * z; }
  // With rz = √z passed in: the DP evaluates many constraints at one z.
  double torque(double z, double dz, double rz) const { return torque_linear(z, dz) + c_Q + d_Q * rz; }
};

struct ContactCoefficients {
  double a_N = 0, b_N = 0, c_N = 0;                                   // f_N = a_N z' + b_N z + c_N (36)
  double a_T1 = 0, b_T1 = 0, c_T1 = 0, a_T2 = 0, b_T2 = 0, c_T2 = 0;  // tangential components
  double mu = 0;                                                      // the cone (37) from these and μ
  double normal_linear(double z, double dz) const { return a_N * dz + b_N * z; }
  double tangential1_linear(double z, double dz) const { return a_T1 * dz + b_T1 * z; }
  double tangential2_linear(double z, double dz) const { return a_T2 * dz + b_T2 * z; }
  double normal(double z, double dz) const { return normal_linear(z, dz) + c_N; }
  double tangential(double z, double dz) const {
    const double t1 = tangential1_linear(z, dz) + c_T1, t2 = tangential2_linear(z, dz) + c_T2;
    return std::sqrt(t1 * t1 + t2 * t2);
  }
};

struct Sample {
  double s = 0;
  std::array<JointCoefficients, kMaxJoints> joints{};
  double a_P = 0, b_P = 0, c_P = 0, d_P = 0;  // P = (a_P z' + b_P z + c_P) √z + d_P z (35)
  double power_linear(double z, double dz) const { return a_P * dz + b_P * z; }
  double power(double z, double dz, double rz) const { return (power_linear(z, dz) + c_P) * rz + d_P * z; }
  std::array<ContactCoefficients, kMaxContacts> contacts{};
};

// A motor characteristic: the torque limit as a piecewise-linear function of |q̇|. The slopes are
// kept, since DP3 evaluates the limit in its innermost loop.
class TorqueCurve {
 public:
  TorqueCurve() = default;                                             // no torque limit
  TorqueCurve(std::vector<double> speed, std::vector<double> torque);  // speeds ascending from 0
  double at(double qd) const;
  bool empty() const { return speed_.empty(); }
  const std::vector<double>& speed() const { return speed_; }
  const std::vector<double>& torque() const { return torque_; }

 private:
  std::vector<double> speed_, torque_, slope_;
};

// A line below a torque curve at speeds up to `speed`: T(v) >= at_rest - slope v there, equal at
// `speed` (the tightest such line through that point). A torque within it needs no look-up of the
// curve; for the usual curve, flat and then falling, it is the chord from rest to `speed`.
struct TorqueMinorant {
  double at_rest = INFINITY, slope = 0;  // infinite: no torque limit
};
TorqueMinorant torque_minorant(const TorqueCurve& curve, double speed);

struct JointLimit {
  std::string robot, joint;
  double velocity = 0, acceleration = 0, jerk = 0;  // > 0
  TorqueCurve torque;
};

// What limits a constraint: for reports and the infeasibility message.
enum class Kind { velocity, acceleration, jerk, torque, power, normal_force, friction_cone };
const char* kind_name(Kind k);

struct Ratio {
  double value = 0;  // use of the limit: |x| / limit, or for the cone |f_T| / (μ f_N)
  Kind kind = Kind::velocity;
  int index = 0;  // joint or contact
};

struct Problem {
  int n_joints = 0;
  int n_contacts = 0;
  std::vector<JointLimit> limits;  // n_joints
  bool has_power = false;
  double power_min = 0, power_max = 0;
  double normal_min = 0, normal_max = 0;
  std::vector<std::string> contact_names;
  int N_s = 0, N_ch = 0;
  std::vector<Sample> samples;  // (N_s - 1) N_ch + 1, at s = i / ((N_s - 1) N_ch)

  double h() const { return 1.0 / (N_s - 1); }
  const Sample& sample(int k, int c) const { return samples[k * N_ch + c]; }  // grid point k, checkpoint c

  // The largest z that (31) allows at a sample (the velocity-limit curve).
  double z_velocity_limit(const Sample& x) const;
  // True when every constraint holds at (z, z', z'') (early exit on the first violation).
  bool feasible(const Sample& x, double z, double dz, double ddz, bool check_jerk = true) const;
  // The largest use of a limit and which constraint it is.
  Ratio worst(const Sample& x, double z, double dz, double ddz, bool with_jerk = true) const;
  // Every constraint's value and limit at (z, z', z'') in a fixed order, constraint_count() of them
  // (value <= limit: satisfied): what the refinement linearises, one constraint at a time. A value
  // is the magnitude of a signed quantity (|q̈|, |τ|, |P|, |f_N - mid|, ...) or a norm;
  // `other_limit` receives the limit of the other sign (-value >= -other_limit never binds for a
  // norm), which a linearisation needs where the quantity may change its sign.
  int constraint_count(bool with_jerk = true) const;
  void constraint_values(const Sample& x, double z, double dz, double ddz, bool with_jerk, double* value, double* limit,
                         double* other_limit = nullptr) const;
  // Describes a constraint for messages: "torque of robot 'left' joint_3".
  std::string describe(const Ratio& r) const;
};

}  // namespace cograsp::planner
