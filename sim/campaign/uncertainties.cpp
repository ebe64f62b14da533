#include "sim/campaign/uncertainties.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "planner_host/io/input_error.hpp"
#include "planner_host/io/number_text.hpp"

namespace cograsp::campaign {
namespace {

using io::YamlNode;
using Kind = Distribution::Kind;

Distribution uniform(double lo, double hi, double floor) {
  return {Kind::uniform, lo, hi, floor};
}
Distribution normal(double mean, double sd, double floor) {
  return {Kind::normal, mean, sd, floor};
}

std::vector<std::string> per_drive() {
  std::vector<std::string> out;
  for (int i = 0; i < 12; ++i) {
    std::string s = "_r";  // appended: GCC 12 reports a false -Wrestrict for chained operator+
    out.push_back(s.append(std::to_string(i / 6 + 1)).append("_j").append(std::to_string(i % 6 + 1)));
  }
  return out;
}

// The defaults, around the scenario's own values (docs/sil.md gives the reasons).
std::vector<Uncertainty> defaults(const scenario::Scenario& g) {
  const double mu = g.contact.physical_friction_coefficient, m = g.object.mass_kg;
  const double k = g.sil.contact_stiffness_N_m, noise = g.sil.ft_noise_N;
  return {{"geometric_error_m", uniform(0, 0.002, 0)},
          {"friction_coefficient", normal(mu, 0.1 * mu, 0)},
          {"object_mass_kg", normal(m, 0.02 * m, 0.01 * m)},
          {"object_inertia_scale", normal(1, 0.05, 0.1)},
          {"contact_stiffness_N_m", normal(k, 0.2 * k, 0.05 * k)},
          {"ft_bias_N", uniform(0, 3, -INFINITY)},
          {"ft_noise_N", uniform(0.5 * noise, 1.5 * noise, 0)},
          {"ft_scale_error", normal(0, 0.01, -0.5)},
          {"encoder_noise_counts", uniform(0, 2, 0)},
          {"torque_scale_error", normal(0, 0.02, -0.5), per_drive()},
          {"torque_ripple", uniform(0, 0.02, 0)},
          {"com_offset_m", {Kind::fixed, 0, 0, -INFINITY}, {"_x", "_y", "_z"}},
          {"lost_frame_every_cycles", {Kind::fixed, 0, 0, 0}}};
}

// A number (fixed), {uniform: [lo, hi]} with lo <= hi, or {normal: [mean, sd]} with sd >= 0.
// Values below the quantity's physical bound are refused where they are written (a fixed value, a
// uniform range's low end); a normal's tail below it is drawn as the bound.
Distribution read_distribution(const YamlNode& n, double floor) {
  const auto at_least_floor = [floor](const YamlNode& v, double x) {
    if (!(x >= floor)) throw v.error("must be >= " + io::shortest_text(floor) + " (its physical bound)");
  };
  if (n.raw().IsScalar()) {
    at_least_floor(n, n.as_double());
    return {Kind::fixed, n.as_double(), 0, floor};
  }
  n.expect_keys({"uniform", "normal"});
  const std::vector<std::string> keys = n.keys();
  if (keys.size() != 1)
    throw n.error("expected one distribution: a number, {uniform: [lo, hi]} or {normal: [mean, sd]}");
  const YamlNode p = n[keys[0]];
  const std::vector<double> v = p.as_doubles(2);
  if (keys[0] == "uniform") {
    if (!(v[0] <= v[1])) throw p.error("expected [lo, hi] with lo <= hi");
    at_least_floor(p.at(0), v[0]);
    return uniform(v[0], v[1], floor);
  }
  if (!(v[1] >= 0)) throw p.at(1).error("a standard deviation must be >= 0");
  return normal(v[0], v[1], floor);
}

}  // namespace

double Distribution::draw(RunRandom& random) const {
  double x = a;
  if (kind == Kind::uniform) x = a + (b - a) * random.uniform01();
  if (kind == Kind::normal) x = a + b * random.normal();
  return std::max(x, floor);
}

std::string Distribution::text() const {
  if (kind == Kind::fixed) return io::shortest_text(a);
  return std::string(kind == Kind::uniform ? "uniform [" : "normal [")
      .append(io::shortest_text(a))
      .append(", ")
      .append(io::shortest_text(b))
      .append("]");
}

std::vector<std::string> Uncertainty::columns() const {
  if (suffixes.empty()) return {name};
  std::vector<std::string> out;
  for (const std::string& s : suffixes) out.push_back(name + s);
  return out;
}

std::vector<std::string> Uncertainties::columns() const {
  std::vector<std::string> out;
  for (const Uncertainty& q : quantities)
    for (const std::string& c : q.columns()) out.push_back(c);
  return out;
}

std::string Uncertainties::text() const {
  std::string out;
  for (const Uncertainty& q : quantities) out.append(q.name).append(": ").append(q.distribution.text()).append("\n");
  return out;
}

Uncertainties read_uncertainties(const YamlNode& root, const scenario::Scenario& grasp) {
  Uncertainties u{defaults(grasp)};
  if (!root.has("sweep")) return u;
  const YamlNode s = root["sweep"];
  s.expect_keys({"geometric_error_m", "friction_coefficient", "object_mass_kg", "object_inertia_scale",
                 "contact_stiffness_N_m", "ft_bias_N", "ft_noise_N", "ft_scale_error", "encoder_noise_counts",
                 "torque_scale_error", "torque_ripple", "com_offset_m", "lost_frame_every_cycles"});  // defaults()'s
  for (Uncertainty& q : u.quantities)
    if (s.has(q.name)) q.distribution = read_distribution(s[q.name], q.distribution.floor);
  return u;
}

void fix(Uncertainties& u, const std::string& name, double value) {
  for (Uncertainty& q : u.quantities)
    if (q.name == name) q.distribution = {Kind::fixed, value, 0, q.distribution.floor};
}

RunDraw draw_run(const Uncertainties& u, std::uint64_t campaign_seed, std::uint64_t run) {
  RunRandom random(campaign_seed, run);
  RunDraw d;
  d.run = run;
  d.error_seed = random.bits();
  d.noise_seed = random.bits();
  for (const Uncertainty& q : u.quantities)
    for (int i = 0; i < q.count(); ++i) d.values.push_back(q.distribution.draw(random));
  return d;
}

sim::SilOptions sil_options(const Uncertainties& u, const RunDraw& d) {
  std::map<std::string, const double*> at;
  std::size_t k = 0;
  for (const Uncertainty& q : u.quantities) at[q.name] = &d.values[k], k += static_cast<std::size_t>(q.count());
  sim::SilOptions o;
  o.error_seed = d.error_seed;
  o.sensors.noise_seed = d.noise_seed;
  o.geometric_error_m = *at["geometric_error_m"];
  o.friction_coefficient = *at["friction_coefficient"];
  o.object_mass_kg = *at["object_mass_kg"];
  o.object_inertia_scale = *at["object_inertia_scale"];
  o.contact_stiffness_N_m = *at["contact_stiffness_N_m"];
  o.sensors.ft_bias_N = *at["ft_bias_N"];
  o.ft_noise_N = *at["ft_noise_N"];
  o.sensors.ft_scale_error = *at["ft_scale_error"];
  o.sensors.encoder_noise_counts = *at["encoder_noise_counts"];
  for (int i = 0; i < 12; ++i) o.torque_scale_error[i / 6][i % 6] = at["torque_scale_error"][i];
  o.torque_ripple = *at["torque_ripple"];
  o.com_offset_m = {at["com_offset_m"][0], at["com_offset_m"][1], at["com_offset_m"][2]};
  // A whole number of cycles; the losses' devices drawn from the noise seed's neighbour.
  o.lost_frame_every = static_cast<std::uint32_t>(std::min(std::round(*at["lost_frame_every_cycles"]), 1e9));
  o.lost_frame_seed = d.noise_seed ^ 0x6c6f7374ULL;
  return o;
}

}  // namespace cograsp::campaign
