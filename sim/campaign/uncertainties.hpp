// What a campaign varies from run to run: the scenario's `sweep:` block, one distribution per
// uncertain quantity of the SIL plant and its sensors (defaults in docs/sil.md), and the draw of
// run i's values from (campaign seed, i) alone.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "planner_host/io/yaml_reader.hpp"
#include "planner_host/scenario/scenario.hpp"
#include "sim/bench/sil_bench.hpp"
#include "sim/campaign/run_random.hpp"

namespace cograsp::campaign {

// A fixed value, uniform on [a, b] or normal with mean a and standard deviation b; a draw below
// `floor` (the quantity's physical bound) is taken as the floor.
struct Distribution {
  enum class Kind { fixed, uniform, normal } kind = Kind::fixed;
  double a = 0, b = 0;
  double floor = -INFINITY;
  double draw(RunRandom& random) const;
  std::string text() const;  // as the scenario would write it
};

// One uncertain quantity: its name in the sweep block and runs.csv, and its distribution.
struct Uncertainty {
  std::string name;
  Distribution distribution;
  // Independent draws, each a column named with its suffix (one per drive of both robots for the
  // torque scale error, per axis for the centre of mass); none: one draw, named as the quantity.
  std::vector<std::string> suffixes{};
  int count() const { return suffixes.empty() ? 1 : static_cast<int>(suffixes.size()); }
  std::vector<std::string> columns() const;
};

struct Uncertainties {
  std::vector<Uncertainty> quantities;  // in draw order (runs.csv's columns)
  std::vector<std::string> columns() const;
  std::string text() const;  // every quantity with its distribution: what a campaign's identity holds
};

// The scenario's sweep block over the defaults drawn around its own values; throws io::InputError
// naming the key for an unknown quantity or distribution, a negative spread or an empty range.
Uncertainties read_uncertainties(const io::YamlNode& scenario_root, const scenario::Scenario& grasp);

// The quantity `name` fixed at `value` (a campaign at one geometric error, say).
void fix(Uncertainties& u, const std::string& name, double value);

// Run i's values, in the order of `quantities`, and the seeds of its geometric errors and noise.
struct RunDraw {
  std::uint64_t run = 0;
  std::uint64_t error_seed = 0, noise_seed = 0;
  std::vector<double> values;
};
RunDraw draw_run(const Uncertainties& u, std::uint64_t campaign_seed, std::uint64_t run);

// The SIL options of a drawn run.
sim::SilOptions sil_options(const Uncertainties& u, const RunDraw& draw);

}  // namespace cograsp::campaign
