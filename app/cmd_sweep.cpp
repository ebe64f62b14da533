#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "app/commands.hpp"
#include "app/plots.hpp"
#include "planner_host/io/input_error.hpp"
#include "sim/campaign/campaign_files.hpp"
#include "sim/campaign/campaign_summary.hpp"

namespace cograsp::cli {
namespace {

const std::vector<std::string> kOutputs = {"campaign.json", "runs.csv",     "envelope.csv",
                                           "timing.csv",    "summary.json", "sweep.png"};

// A whole number written as one (CLI11 would take "-1" for an unsigned option, as 2^64 - 1).
CLI::Validator whole_number(std::uint64_t max) {
  return CLI::Validator(
      [max](std::string& text) -> std::string {
        if (is_whole_number(text) && std::stoull(text) <= max) return {};
        return text + ": must be a whole number from 0 to " + std::to_string(max);
      },
      "WHOLE NUMBER");
}

// "K/M", two whole numbers (campaign::plan_campaign holds them to 1 <= K <= M).
void parse_shard(const std::string& text, campaign::CampaignSpec& spec) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos || text.size() > 20 || !is_whole_number(text.substr(0, slash)) ||
      !is_whole_number(text.substr(slash + 1)))
    throw io::InputError("--shard: '" + text + "': expected K/M, e.g. 3/8");
  spec.shard = std::stoi(text.substr(0, slash)), spec.shards = std::stoi(text.substr(slash + 1));
}

// One line on stderr, rewritten: runs done, held so far, the time left at the pace so far.
campaign::Progress progress_line() {
  const auto t0 = std::chrono::steady_clock::now();
  auto shown = std::make_shared<std::uint64_t>(0);  // per mille last shown: a log file is not flooded
  return [t0, shown](std::uint64_t done, std::uint64_t total, std::uint64_t held) {
    const std::uint64_t per_mille = 1000 * done / total;
    if (done > 1 && done < total && per_mille == *shown) return;
    *shown = per_mille;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double left = s / static_cast<double>(done) * static_cast<double>(total - done);
    std::fprintf(stderr, "\rsweep: %llu/%llu runs, %llu held (%.1f %%), %.0f s left   ",
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total),
                 static_cast<unsigned long long>(held), 100.0 * static_cast<double>(held) / static_cast<double>(done),
                 left);
    if (done == total) std::fprintf(stderr, "\n");
  };
}

void report(const std::string& out, const campaign::Campaign& c, bool plots, bool json) {
  campaign::write_campaign(out, c);
  if (plots && !write_sweep_plots(out)) std::cerr << "sweep: warning: no plots (python3-matplotlib?)\n";
  const nlohmann::json s = campaign::campaign_summary(c);
  if (json) {
    std::cout << s.dump(2) << '\n';
    return;
  }
  const auto& h = s["held"];
  const auto& b = s["in_band"];
  std::printf("%llu runs: held %.1f %% (95 %% interval %.1f ... %.1f %%), in band %.1f %% (%.1f ... %.1f %%)\n",
              static_cast<unsigned long long>(s["runs"].get<std::uint64_t>()), 100 * h["fraction"].get<double>(),
              100 * h["wilson95"][0].get<double>(), 100 * h["wilson95"][1].get<double>(),
              100 * b["fraction"].get<double>(), 100 * b["wilson95"][0].get<double>(),
              100 * b["wilson95"][1].get<double>());
  std::cout << "-> " << out << "/runs.csv, " << out << "/summary.json\n";
}

}  // namespace

void add_sweep_command(CLI::App& app, Commands& commands) {
  struct Options {
    std::string scenario, plan, out, shard = "1/1";
    std::uint64_t runs = 0, seed = 1;
    int jobs = 0;
    double hold = 0.3, geometric_error = -1;
    bool plots = true, json = false;
    std::vector<std::string> merge_dirs;
    std::string merge_out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("sweep",
                         "A robustness campaign: many SIL runs of one plan, each with its uncertainties drawn from the "
                         "scenario's sweep block by (seed, run index)");
  cmd->add_option("SCENARIO", o->scenario, "Scenario file (must be the plan's)");
  cmd->add_option("--plan", o->plan, "Plan directory with table.bin");
  cmd->add_option("--runs", o->runs, "Runs in the campaign (indices 0 .. N-1)")->check(whole_number(1ULL << 40));
  cmd->add_option("--out", o->out, "Output directory: runs.csv, summary.json, envelope.csv, sweep.png");
  cmd->add_option("--seed", o->seed, "Campaign seed: run i's uncertainties depend on (seed, i) only")
      ->capture_default_str()
      ->check(whole_number(~std::uint64_t{0} >> 1));
  cmd->add_option("--jobs", o->jobs, "Runs at a time (default: every core)")->check(CLI::Range(1, 1024));
  cmd->add_option("--shard", o->shard, "Only share K of M of the run indices (i % M == K - 1): K/M")
      ->capture_default_str();
  cmd->add_option("--hold", o->hold, "Seconds simulated after the table's end, every run")
      ->capture_default_str()
      ->check(non_negative());
  cmd->add_option("--geometric-error", o->geometric_error,
                  "Metres of geometric error in every run (directions still drawn per run); default: the sweep "
                  "block's distribution")
      ->check(non_negative());
  cmd->add_flag("!--no-plots", o->plots, "Skip sweep.png");
  cmd->add_flag("--json", o->json, "Print only the summary, as JSON");
  CLI::App* merge = cmd->add_subcommand("merge", "Join the shards of one campaign into what a single run gives");
  merge->add_option("DIRS", o->merge_dirs, "The shards' output directories")->required();
  merge->add_option("--out", o->merge_out, "Output directory of the merged campaign")->required();
  merge->add_flag("!--no-plots", o->plots, "Skip sweep.png");
  cmd->callback([&commands, o, merge] {
    commands.action = [o, merge] {
      if (merge->parsed()) {
        std::vector<campaign::Campaign> shards;
        for (const std::string& d : o->merge_dirs) shards.push_back(campaign::read_campaign(d));
        const campaign::Campaign m = campaign::merge_campaigns(o->merge_dirs, shards);
        require_output_directory(o->merge_out, kOutputs, {});
        report(o->merge_out, m, o->plots, o->json);
        return 0;
      }
      if (o->scenario.empty() || o->plan.empty() || o->out.empty() || o->runs == 0)
        throw io::InputError("sweep: give SCENARIO, --plan, --runs and --out (or: sweep merge DIRS --out OUT)");
      campaign::CampaignSpec spec;
      spec.scenario_file = o->scenario, spec.plan_dir = o->plan, spec.runs = o->runs, spec.seed = o->seed;
      spec.hold_s = o->hold, spec.geometric_error_m = o->geometric_error;
      spec.jobs = o->jobs > 0 ? o->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      parse_shard(o->shard, spec);
      campaign::Campaign c = campaign::plan_campaign(spec);
      require_output_directory(o->out, kOutputs, {o->scenario, o->plan + "/table.bin"});
      campaign::run_campaign(spec, c, progress_line());
      report(o->out, c, o->plots, o->json);
      return 0;
    };
  });
}

}  // namespace cograsp::cli
