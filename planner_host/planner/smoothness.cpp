#include "planner_host/planner/smoothness.hpp"

#include <algorithm>
#include <cmath>

namespace cograsp::planner {

Smoothness measure_smoothness(PlanTask& task, const Problem& p, const std::vector<ProfileSample>& samples) {
  const int R = task.robots(), n = task.robot(0).joints();  // every robot has n joints
  Smoothness m;
  m.jerk_variation_rad_s3.assign(n * R, 0.0);
  std::vector<double> last(n * R, 0.0);
  double largest = 0;
  for (const ProfileSample& x : samples) largest = std::max(largest, std::abs(x.sdddot));
  int sign = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const PathState st = task.at(samples[i].s);
    for (int r = 0; r < R; ++r)
      for (int j = 0; j < n; ++j) {
        const double q3 = joint_jerk(st.robots[r], j, samples[i]);
        if (i) m.jerk_variation_rad_s3[n * r + j] += std::abs(q3 - last[n * r + j]);
        last[n * r + j] = q3;
      }
    const double sj = samples[i].sdddot;
    const int now = std::abs(sj) <= 1e-6 * largest ? 0 : (sj > 0 ? 1 : -1);
    if (now && sign && now != sign) ++m.path_jerk_sign_changes;
    if (now) sign = now;
  }
  for (int k = 0; k < n * R && k < p.n_joints; ++k)
    m.jerk_variation_in_limits += m.jerk_variation_rad_s3[k] / p.limits[k].jerk;
  return m;
}

}  // namespace cograsp::planner
