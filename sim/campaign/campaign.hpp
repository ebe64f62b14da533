// A robustness campaign (`cograsp sweep`): many SIL runs of one plan, run i with the uncertain
// quantities drawn from (campaign seed, i) alone, in parallel, one shard of the indices or all; and
// what they found, row by row, as runs.csv holds it. Shards of one campaign merge into what a single
// run of it gives, byte for byte (docs/sil.md).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/campaign/uncertainties.hpp"

namespace cograsp::campaign {

struct CampaignSpec {
  std::string scenario_file, plan_dir;
  std::uint64_t runs = 0;  // indices 0 .. runs - 1
  std::uint64_t seed = 1;
  int shard = 1, shards = 1;  // this share: the indices i with i % shards == shard - 1
  int jobs = 1;               // runs at a time
  double hold_s = 0.3;
  double geometric_error_m = -1;  // >= 0: every run's geometric error this large (the sweep block's otherwise)
};

// What one run found, from its SIL summary: every value a deterministic function of (seed, i).
struct RunRow {
  RunDraw draw;
  bool held = false, in_band = false;
  std::string fault, final_mode;
  std::array<double, 2> fN_min{}, fN_max{};  // over the carried part; NaN when never released
  double out_of_band_s = 0, slip_max_m = 0, object_pose_error_max_m = 0;
};

// f_N of every run binned over time (bins of kEnvelopeBin_s from the start): the lowest and highest
// per contact, NaN where no run reached.
inline constexpr double kEnvelopeBin_s = 0.004;
struct Envelope {
  std::vector<std::array<double, 4>> bins;  // r1 min, r1 max, r2 min, r2 max
  void add(const Envelope& other);
};

struct Campaign {
  nlohmann::json identity;  // scenario, plan, seed, runs, uncertainties: what shards must share
  Uncertainties uncertainties;
  std::vector<RunRow> rows;  // in run order
  Envelope envelope;
  std::vector<std::array<double, 3>> timing;  // run, wall s, realtime factor (not deterministic)
};

// The campaign's identity and uncertainties from its scenario and plan, no run made; throws
// io::InputError for a bad sweep block, a plan of another scenario or a shard outside 1..M.
Campaign plan_campaign(const CampaignSpec& spec);

// Every run of this shard; `progress(done, total, held)` after each (from the worker threads, one
// at a time). The calling thread asks `keep_going()` every 0.1 s while the runs go on: false stops
// them after the runs under way, and run_campaign returns false (the campaign incomplete).
using Progress = std::function<void(std::uint64_t done, std::uint64_t total, std::uint64_t held)>;
bool run_campaign(const CampaignSpec& spec, Campaign& campaign, const Progress& progress = {},
                  const std::function<bool()>& keep_going = {});

// One run alone, as the campaign makes it (`cograsp sil ... --sweep-run S:i`).
// geometric_error_m as in CampaignSpec.
sim::SilOptions sweep_run_options(const std::string& scenario_file, std::uint64_t seed, std::uint64_t run,
                                  double geometric_error_m = -1);

}  // namespace cograsp::campaign
