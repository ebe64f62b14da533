#include <iostream>
#include <memory>

#include "planner_host/cli/commands.hpp"
#include "planner_host/io/input_error.hpp"
#include "sim/bench/sil_bench.hpp"

namespace cograsp::cli {

void add_sil_command(CLI::App& app, Commands& commands) {
  struct Options {
    std::string scenario, plan, out;
    double hold = 0.3;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "sil", "Run a plan's table on the firmware controller against the simulated robots, object and contacts");
  cmd->add_option("SCENARIO", o->scenario, "Scenario file (must be the plan's)")->required();
  cmd->add_option("--plan", o->plan, "Plan directory with table.bin (cograsp plan, cograsp table compile)")->required();
  cmd->add_option("--out", o->out, "Output directory: sil.csv, summary.json")->required();
  cmd->add_option("--hold", o->hold, "Seconds simulated after the table's end")->capture_default_str();
  cmd->callback([&commands, o] {
    commands.action = [o] {
      const planner::PlanDirectory plan = planner::read_plan_directory(o->plan);
      sim::SilOptions opt;
      opt.hold_s = o->hold;
      opt.progress = [](const std::string& m) { std::cerr << "sil: " << m << '\n'; };
      try {
        const sim::SilResult r = sim::run_sil(plan, opt);
        sim::write_sil(o->out, r);
        std::cout << r.summary.dump(2) << "\n-> " << o->out << "/sil.csv, " << o->out << "/summary.json\n";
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
