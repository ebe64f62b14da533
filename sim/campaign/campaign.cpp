#include "sim/campaign/campaign.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "planner_host/io/files.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/planner/plan_dir.hpp"
#include "planner_host/scenario/joint_scenario.hpp"
#include "tables/format/crc32.hpp"

namespace cograsp::campaign {
namespace {

std::string crc_of_file(const std::string& file) {
  const std::vector<std::uint8_t> b = io::read_bytes(file);
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", tables::crc32(b.data(), b.size()));
  return hex;
}

double number_or_nan(const nlohmann::json& j) {
  return j.is_number() ? j.get<double>() : NAN;
}

// The row of a run from its SIL summary.
RunRow row_of(const RunDraw& draw, const sim::SilResult& r) {
  const nlohmann::json& s = r.summary;
  RunRow row;
  row.draw = draw;
  row.held = r.held;
  row.fault = s.at("fault").get<std::string>();
  row.final_mode = s.at("final_mode").get<std::string>();
  for (int i = 0; i < 2; ++i) {
    row.fN_min[i] = number_or_nan(s.at("contacts")[i].at("fN_min"));
    row.fN_max[i] = number_or_nan(s.at("contacts")[i].at("fN_max"));
  }
  row.out_of_band_s = s.at("fN_out_of_bounds_s").get<double>();
  row.in_band = std::isfinite(row.fN_min[0]) && row.out_of_band_s == 0;
  row.slip_max_m = s.at("slip_max_m").get<double>();
  row.object_pose_error_max_m = s.at("object_pose_error_max_m").get<double>();
  return row;
}

Envelope envelope_of(const std::vector<sim::SilSample>& samples) {
  Envelope e;
  for (const sim::SilSample& x : samples) {
    const auto bin = static_cast<std::size_t>(std::floor(x.t / kEnvelopeBin_s + 1e-9));
    if (bin >= e.bins.size()) e.bins.resize(bin + 1, {NAN, NAN, NAN, NAN});
    auto& b = e.bins[bin];
    for (int i = 0; i < 2; ++i) {
      b[2 * i] = std::isnan(b[2 * i]) ? x.fN[i] : std::min(b[2 * i], x.fN[i]);
      b[2 * i + 1] = std::isnan(b[2 * i + 1]) ? x.fN[i] : std::max(b[2 * i + 1], x.fN[i]);
    }
  }
  return e;
}

}  // namespace

void Envelope::add(const Envelope& other) {
  if (other.bins.size() > bins.size()) bins.resize(other.bins.size(), {NAN, NAN, NAN, NAN});
  for (std::size_t k = 0; k < other.bins.size(); ++k)
    for (int c = 0; c < 4; ++c) {
      const double x = other.bins[k][c];
      double& y = bins[k][c];
      if (std::isnan(x)) continue;
      y = std::isnan(y) ? x : (c % 2 == 0 ? std::min(y, x) : std::max(y, x));
    }
}

Campaign plan_campaign(const CampaignSpec& spec) {
  if (spec.shards < 1 || spec.shard < 1 || spec.shard > spec.shards)
    throw io::InputError("--shard: '" + std::to_string(spec.shard) + "/" + std::to_string(spec.shards) +
                         "': expected K/M with 1 <= K <= M");
  if (spec.runs < 1) throw io::InputError("--runs: at least one run");
  if (scenario::scenario_mode(spec.scenario_file) != "cooperative_grasp")
    throw io::input_error(spec.scenario_file, 0, "mode", "a sweep runs the SIL bench: a cooperative grasp is needed");
  Campaign c;
  const scenario::Scenario grasp = scenario::load_scenario(spec.scenario_file);
  c.uncertainties = read_uncertainties(io::YamlNode::load_file(spec.scenario_file), grasp);  // before the plan
  if (spec.geometric_error_m >= 0) fix(c.uncertainties, "geometric_error_m", spec.geometric_error_m);
  const planner::PlanDirectory plan = planner::read_plan_directory(spec.plan_dir);
  planner::require_plan_scenario(spec.scenario_file, plan);  // the same bytes: `grasp` is the plan's
  c.identity = {{"format", "cograsp sweep 1"},
                {"scenario", grasp.name},
                {"scenario_crc32", crc_of_file(spec.scenario_file)},
                {"table_crc32", crc_of_file(spec.plan_dir + "/table.bin")},
                {"seed", spec.seed},
                {"runs", spec.runs},
                {"hold_s", spec.hold_s},
                {"fN_band_N", {grasp.contact.normal_force_min_N, grasp.contact.normal_force_max_N}},
                {"uncertainties", c.uncertainties.text()}};
  return c;
}

bool run_campaign(const CampaignSpec& spec, Campaign& c, const Progress& progress,
                  const std::function<bool()>& keep_going) {
  const planner::PlanDirectory plan = planner::read_plan_directory(spec.plan_dir);
  const planner::PlanScenario scenario(plan);  // read once, shared (read-only) by the workers
  std::vector<std::uint64_t> mine;
  for (std::uint64_t i = static_cast<std::uint64_t>(spec.shard - 1); i < spec.runs;
       i += static_cast<std::uint64_t>(spec.shards))
    mine.push_back(i);
  std::vector<RunRow> rows(mine.size());
  std::vector<Envelope> envelopes(mine.size());
  std::vector<std::array<double, 3>> timing(mine.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex m;
  std::uint64_t done = 0, held = 0;
  const auto worker = [&] {
    for (std::size_t k; !stop && (k = next++) < mine.size();) {
      const RunDraw draw = draw_run(c.uncertainties, spec.seed, mine[k]);
      sim::SilOptions opt = sil_options(c.uncertainties, draw);
      opt.hold_s = spec.hold_s;
      try {
        const sim::SilResult r = sim::run_sil(plan, scenario, opt);
        rows[k] = row_of(draw, r);
        envelopes[k] = envelope_of(r.samples);
        timing[k] = {static_cast<double>(mine[k]), r.summary.at("wall_s").get<double>(),
                     r.summary.at("realtime_factor").get<double>()};
      } catch (const std::exception& e) {  // a run that cannot start (a pad that cannot reach its face)
        rows[k].draw = draw;
        rows[k].fault = std::string("run failed: ") + e.what();
        rows[k].fN_min = rows[k].fN_max = {NAN, NAN};
        timing[k] = {static_cast<double>(mine[k]), NAN, NAN};
      }
      const std::lock_guard<std::mutex> lock(m);
      held += rows[k].held;
      if (progress) progress(++done, mine.size(), held);
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::max(1, spec.jobs); ++t) threads.emplace_back(worker);
  while (keep_going && !stop) {
    {
      const std::lock_guard<std::mutex> lock(m);
      if (done == mine.size()) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!keep_going()) stop = true;
  }
  for (std::thread& t : threads) t.join();
  if (stop) return false;
  c.rows = std::move(rows);
  c.timing = std::move(timing);
  for (const Envelope& e : envelopes) c.envelope.add(e);
  return true;
}

sim::SilOptions sweep_run_options(const std::string& scenario_file, std::uint64_t seed, std::uint64_t run,
                                  double geometric_error_m) {
  const scenario::Scenario grasp = scenario::load_scenario(scenario_file);
  Uncertainties u = read_uncertainties(io::YamlNode::load_file(scenario_file), grasp);
  if (geometric_error_m >= 0) fix(u, "geometric_error_m", geometric_error_m);
  return sil_options(u, draw_run(u, seed, run));
}

}  // namespace cograsp::campaign
