#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include "app/commands.hpp"
#include "app/plots.hpp"
#include "planner_host/io/input_error.hpp"
#include "sim/bench/sil_bench.hpp"
#include "sim/campaign/campaign.hpp"

namespace cograsp::cli {
namespace {

// "S:I", the campaign seed and the run index, as the uncertainties of that run.
// With --geometric-error, the run of a campaign made with that --geometric-error.
sim::SilOptions sweep_run_options(const std::string& scenario, const std::string& text, double geometric_error_m) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos || !is_whole_number(text.substr(0, colon)) || !is_whole_number(text.substr(colon + 1)))
    throw io::InputError("--sweep-run: '" + text + "': expected SEED:RUN, e.g. 1:17");
  return campaign::sweep_run_options(scenario, std::stoull(text.substr(0, colon)), std::stoull(text.substr(colon + 1)),
                                     geometric_error_m);
}

}  // namespace

void add_sil_command(CLI::App& app, Commands& commands) {
  struct Options {
    std::string scenario, plan, out;
    double hold = 0.3;
    double time_limit = 3600;
    double integration_tolerance = 1e-6;
    double geometric_error = -1;
    std::int64_t error_seed = static_cast<std::int64_t>(sim::kDefaultErrorSeed);
    bool plots = true;
    bool record = false;
    bool json = false;
    double friction = -1, mass = -1;
    std::vector<double> drive_fault;
    std::string sweep_run;
    std::string grasp_control;
    std::string plant;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "sil", "Run a plan's table on the firmware controller against the simulated robots, object and contacts");
  cmd->add_option("SCENARIO", o->scenario, "Scenario file (must be the plan's)")->required();
  cmd->add_option("--plan", o->plan, "Plan directory with table.bin (cograsp plan, cograsp table compile)")->required();
  cmd->add_option("--out", o->out, "Output directory: sil.csv, summary.json")->required();
  cmd->add_option("--hold", o->hold, "Seconds simulated after the table's end")
      ->capture_default_str()
      ->check(non_negative());
  cmd->add_option("--geometric-error", o->geometric_error,
                  "Metres the simulated robots are off their model (bases; joints by a tenth); "
                  "default: the scenario's sil.geometric_error_m")
      ->check(non_negative());
  cmd->add_option("--error-seed", o->error_seed,
                  "Seed that draws the geometric errors' directions (the same seed, the same robots)")
      ->capture_default_str()
      ->check(non_negative());
  cmd->add_option("--friction", o->friction,
                  "What if: the contacts' own friction coefficient (default: the scenario's, without the "
                  "planner's safety factor)")
      ->check(non_negative());
  cmd->add_option("--object-mass", o->mass, "What if: the object's mass in kg, its inertia scaled with it")
      ->check(positive());
  cmd->add_option("--drive-fault", o->drive_fault,
                  "What if: drive ROBOT JOINT (1-based) reports a fault from T seconds of simulated time on")
      ->expected(3);
  CLI::Option* sweep_run = cmd->add_option(
      "--sweep-run", o->sweep_run,
      "S:I: run I of the campaign of seed S (cograsp sweep), its uncertainties drawn from the scenario's sweep "
      "block as the campaign drew them");
  for (const char* other : {"--error-seed", "--friction", "--object-mass"}) sweep_run->excludes(cmd->get_option(other));
  cmd->add_option("--grasp-control", o->grasp_control,
                  "How the controller holds the grasp force: paper (constant virtual penetration) or regulated "
                  "(default: the scenario's grasp_control)")
      ->check(CLI::IsMember({"paper", "regulated"}));
  cmd->add_option("--plant", o->plant,
                  "The simulated robots: ideal (commands applied at once, rigid joints) or realistic (a cycle of "
                  "latency, the drives' torque loops, elastic gears; default: the scenario's sil.plant)")
      ->check(CLI::IsMember({"ideal", "realistic"}));
  cmd->add_option("--integration-tolerance", o->integration_tolerance,
                  "The integrator's relative tolerance; its absolute ones scale with it (smaller: a reference run "
                  "to check that results have converged)")
      ->capture_default_str()
      ->check(finite_number(
          [](double x) { return x >= sim::kIntegrationToleranceMin && x <= sim::kIntegrationToleranceMax; },
          "from 1e-12 to 1e-4"));
  cmd->add_option("--time-limit", o->time_limit, "Wall-clock seconds the run may take before it gives up (exit 2)")
      ->capture_default_str()
      ->check(positive());
  cmd->add_flag("!--no-plots", o->plots, "Skip sil.png");
  cmd->add_flag("--json", o->json, "Print only the summary, as JSON (summary.json's content)");
  cmd->add_flag("--record", o->record,
                "Also write replay.bin: the controller's configuration, inputs and outputs of every cycle "
                "(cograsp replay, the Cortex-M replay image)");
  cmd->callback([&commands, o] {
    commands.action = [o] {
      const planner::PlanDirectory plan = planner::read_plan_directory(o->plan);
      sim::SilOptions opt;
      if (!o->sweep_run.empty())
        opt = sweep_run_options(o->scenario, o->sweep_run, o->geometric_error);
      else {
        opt.geometric_error_m = o->geometric_error;
        opt.error_seed = static_cast<std::uint64_t>(o->error_seed);
      }
      opt.hold_s = o->hold;
      opt.wall_time_limit_s = o->time_limit;
      opt.integration_tolerance = o->integration_tolerance;
      opt.record_replay = o->record;
      if (!o->grasp_control.empty())
        opt.grasp_control =
            o->grasp_control == "paper" ? scenario::GraspControlLaw::paper : scenario::GraspControlLaw::regulated;
      if (!o->plant.empty())
        opt.plant = o->plant == "ideal" ? scenario::PlantModel::ideal : scenario::PlantModel::realistic;
      if (o->friction >= 0) opt.friction_coefficient = o->friction;
      if (o->mass > 0) opt.object_mass_kg = o->mass;
      if (!o->drive_fault.empty()) {
        const auto& f = o->drive_fault;
        if (f[0] != 1 && f[0] != 2) throw io::input_error("--drive-fault", 0, "ROBOT", "must be 1 or 2");
        if (f[1] < 1 || f[1] > 6 || f[1] != std::floor(f[1]))
          throw io::input_error("--drive-fault", 0, "JOINT", "must be a joint 1 to 6");
        if (!(f[2] >= 0)) throw io::input_error("--drive-fault", 0, "T", "must be a time >= 0 s");
        opt.drive_fault = {static_cast<int>(f[0]) - 1, static_cast<int>(f[1]) - 1, f[2]};
      }
      planner::require_plan_scenario(o->scenario, plan);
      require_output_directory(
          o->out, {"sil.csv", "summary.json", "replay.bin", "sil.png"},
          {o->scenario, o->plan + "/plan.json", o->plan + "/trajectory.csv", o->plan + "/table.bin"});
      opt.progress = [](const std::string& m) { std::cerr << "sil: " << m << '\n'; };
      try {
        sim::SilResult r = sim::run_sil(plan, opt);
        if (!o->sweep_run.empty()) r.summary["sweep_run"] = o->sweep_run;
        sim::write_sil(o->out, r);
        if (o->plots && !write_sil_plots(o->out)) std::cerr << "sil: warning: no plots (python3-matplotlib?)\n";
        std::cout << r.summary.dump(2) << '\n';
        if (!o->json) std::cout << "-> " << o->out << "/sil.csv, " << o->out << "/summary.json\n";
        return r.held ? 0 : 1;
      } catch (const io::InputError&) {
        throw;  // exit 2, with the file named
      } catch (const std::runtime_error& e) {
        std::cerr << "cograsp sil: error: " << e.what() << '\n';
        return 1;
      }
    };
  });
}

}  // namespace cograsp::cli
