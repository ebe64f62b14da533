// A plan in time: its speed profile sampled at any time, and the joints' motion, torques, power and
// contact forces at those samples, as trajectory.csv has them and the Python module returns them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "planner_host/planner/dp3.hpp"
#include "planner_host/planner/plan_dir.hpp"
#include "planner_host/planner/plan_task.hpp"

namespace cograsp::planner {

// One trajectory sample at time t of a profile.
struct ProfileSample {
  double t, s, sdot, sddot, sdddot, z, dz, ddz;
};

// The profile at the controller period, from rest to rest.
std::vector<ProfileSample> sample_profile(const SpeedProfile& profile, double period);
// The profile slowed down `factor` times (>= 1) at the controller period: the same path, every time
// derivative of s divided by the factor's power (a robot's speed override of 1/factor).
std::vector<ProfileSample> sample_profile_slowed(const SpeedProfile& profile, double period, double factor);
// The profile at any time t in [0, duration] (beyond it: at rest at s = 1).
ProfileSample profile_at(const SpeedProfile& profile, double t);

// The columns of a TrajectoryLayout (plan_dir.hpp), row after row.
struct TrajectoryTable {
  TrajectoryLayout layout;
  std::vector<std::string> header;
  std::vector<double> values;  // samples() x header.size(), row-major
  std::size_t samples() const { return header.empty() ? 0 : values.size() / header.size(); }
};

// The columns of a task's trajectory.csv.
TrajectoryLayout trajectory_layout(const PlanTask& task);

// Appends one row: the path state at x.s combined with x's time derivatives of s. Throws
// std::runtime_error naming the quantity, s and t when a value is not finite.
void append_trajectory_row(const PathState& state, const ProfileSample& x, bool contacts, std::vector<double>& row);

// Every sample through task.at (in increasing s, as the inverse kinematics wants it); `visit` sees
// each sample's constraint coefficients as well.
TrajectoryTable sample_trajectory(PlanTask& task, const std::vector<ProfileSample>& samples,
                                  const std::function<void(const Sample&, const ProfileSample&)>& visit = {});

// trajectory.csv's text: every number in its shortest exact form, since verify differentiates q
// three times and ten digits left a rounding noise of several rad/s³ in its jerk at 400 µs.
std::string trajectory_csv(const TrajectoryTable& table);

}  // namespace cograsp::planner
