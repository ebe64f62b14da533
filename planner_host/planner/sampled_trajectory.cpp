#include "planner_host/planner/sampled_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "planner_host/io/number_text.hpp"
#include "planner_host/planner/smoothness.hpp"

namespace cograsp::planner {
namespace {

// Segment k, which starts at t_seg, at time t; `at_end`: at rest at s = 1, the row stamped t_out.
ProfileSample sample_in(const SpeedProfile& prof, std::size_t k, double t_seg, double t, double t_out, bool at_end) {
  const Segment& seg = prof.segments[k];
  const double sigma = std::clamp(seg.sigma_at_time(t - t_seg), 0.0, seg.length());
  ZState z = seg.at(sigma);
  if (at_end) z = {0, 0, 0};
  const double s = std::min(1.0, prof.segment_start[k] + sigma);
  const double jerk = at_end ? seg.path_jerk(seg.length()) : seg.path_jerk(sigma);
  return {t_out, at_end ? 1.0 : s, std::sqrt(std::max(z.z, 0.0)), 0.5 * z.dz, jerk, z.z, z.dz, z.ddz};
}

}  // namespace

std::vector<ProfileSample> sample_profile(const SpeedProfile& prof, double period) {
  std::vector<ProfileSample> out;
  const int n = static_cast<int>(std::ceil(prof.duration_s / period - 1e-9));
  std::size_t k = 0;
  double t_seg = 0;  // time at the beginning of segment k
  for (int i = 0; i <= n; ++i) {
    const double t = std::min(i * period, prof.duration_s);
    while (k + 1 < prof.segments.size() && t > t_seg + prof.segments[k].duration())
      t_seg += prof.segments[k++].duration();
    out.push_back(sample_in(prof, k, t_seg, t, i * period, i == n));
  }
  return out;
}

std::vector<ProfileSample> sample_profile_slowed(const SpeedProfile& prof, double period, double factor) {
  if (factor == 1) return sample_profile(prof, period);
  // The profile's own samples factor times as dense, each then stamped factor times later.
  std::vector<ProfileSample> out = sample_profile(prof, period / factor);
  const double f2 = factor * factor;
  for (ProfileSample& x : out) {
    x.t *= factor;
    x.sdot /= factor, x.sddot /= f2, x.sdddot /= f2 * factor;
    x.z /= f2, x.dz /= f2, x.ddz /= f2;
  }
  return out;
}

ProfileSample profile_at(const SpeedProfile& prof, double t) {
  const double tc = std::clamp(t, 0.0, prof.duration_s);
  std::size_t k = 0;
  double t_seg = 0;  // summed as sample_profile sums it, so both agree at the controller's samples
  while (k + 1 < prof.segments.size() && tc > t_seg + prof.segments[k].duration())
    t_seg += prof.segments[k++].duration();
  return sample_in(prof, k, t_seg, tc, t, t >= prof.duration_s);
}

TrajectoryLayout trajectory_layout(const PlanTask& task) {
  return {task.robots(), task.robot(0).joints(), task.has_contacts()};
}

void append_trajectory_row(const PathState& st, const ProfileSample& x, bool contacts, std::vector<double>& row) {
  // Nothing non-finite is written: a value that is not stops the plan, naming it, s and t.
  const auto put = [&](double v, const char* what) {
    if (!std::isfinite(v)) {
      char m[160];
      std::snprintf(m, sizeof m, "trajectory.csv: %s is %g at s = %.6g, t = %.6g s", what, v, x.s, x.t);
      throw std::runtime_error(m);
    }
    row.push_back(v);
  };
  const double z = x.z, dz = x.dz, rz = std::sqrt(z);
  put(x.t, "t"), put(x.s, "s"), put(x.sdot, "sdot"), put(x.sddot, "sddot");
  int first = 0;  // of the robot's joints in the coefficients
  for (const JointMotion& jp : st.robots) {
    const int n = jp.joints;
    for (int j = 0; j < n; ++j) put(jp.q[j], "q");
    for (int j = 0; j < n; ++j) put(jp.dq[j] * rz, "qd");
    for (int j = 0; j < n; ++j) put(jp.ddq[j] * z + 0.5 * jp.dq[j] * dz, "qdd");
    for (int j = 0; j < n; ++j) put(joint_jerk(jp, j, x), "qddd");
    for (int j = 0; j < n; ++j) put(st.coefficients.joints[first + j].torque(z, dz, rz), "tau");
    first += n;
  }
  const Sample& c = st.coefficients;
  put(c.power(z, dz, rz), "power");
  if (contacts)
    for (std::size_t rb = 0; rb < st.robots.size(); ++rb) {
      put(c.contacts[rb].normal(z, dz), "fN");
      put(c.contacts[rb].tangential(z, dz), "fT");
    }
}

TrajectoryTable sample_trajectory(PlanTask& task, const std::vector<ProfileSample>& samples,
                                  const std::function<void(const Sample&, const ProfileSample&)>& visit) {
  TrajectoryTable table;
  table.layout = trajectory_layout(task);
  table.header = table.layout.header();
  table.values.reserve(samples.size() * table.header.size());
  for (const ProfileSample& x : samples) {
    const PathState st = task.at(x.s);
    append_trajectory_row(st, x, task.has_contacts(), table.values);
    if (visit) visit(st.coefficients, x);
  }
  return table;
}

std::string trajectory_csv(const TrajectoryTable& table) {
  std::string csv;
  const std::size_t columns = table.header.size();
  for (std::size_t i = 0; i < columns; ++i) csv.append(i ? "," : "").append(table.header[i]);
  csv.append("\n");
  for (std::size_t i = 0; i < table.values.size(); ++i) {
    csv.append(io::shortest_text(table.values[i]));
    csv.append((i + 1) % columns ? "," : "\n");
  }
  return csv;
}

}  // namespace cograsp::planner
