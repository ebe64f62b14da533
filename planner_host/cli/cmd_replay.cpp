// `cograsp replay`: a SIL recording (cograsp sil --record) through the host build of the firmware
// controller. Prints one line per cycle, the same lines the Cortex-M image prints for the same
// recording, checks the commands against the recorded ones, and can time the cycle on the host.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "firmware/app/replay.hpp"
#include "planner_host/cli/commands.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/planner/plan.hpp"
#include "tables/compiler/table_compiler.hpp"

namespace cograsp::cli {
namespace {

bool same(const control::FixedCycleOutputs& a, const control::FixedCycleOutputs& b) {
  for (int r = 0; r < control::kRobots; ++r)
    for (int j = 0; j < control::kJoints; ++j) {
      const auto &x = a.drives[r][j], &y = b.drives[r][j];
      if (x.enable != y.enable || x.quick_stop != y.quick_stop || x.torque.raw != y.torque.raw) return false;
    }
  return true;
}

struct Replay {
  std::vector<std::uint8_t> recording, table;
  app::ReplayView view;
  control::FixedControllerConfig config{};
  tables::TableView table_view;
  tables::TableError table_status = tables::TableError::ok;
};

// The controller over the whole recording; per cycle: the line, and whether it matched.
template <class PerCycle>
void run(const Replay& r, PerCycle&& per_cycle) {
  const tables::TableInterpolator interp(r.table_view);
  control::FixedController controller(r.config, interp);
  controller.boot(r.table_status);
  for (std::uint32_t n = 0; n < r.view.cycles(); ++n) {
    control::FixedCycleInputs in{};
    r.view.inputs(n, in);
    control::FixedCycleOutputs out{};
    per_cycle(controller, in, out);
  }
}

}  // namespace

void add_replay_command(CLI::App& app, Commands& commands) {
  struct Options {
    std::string recording, table, out, timing_json;
    long timing_cycles = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "Replay a SIL recording (cograsp sil --record) through the host build of the firmware controller");
  cmd->add_option("RECORDING", o->recording, "replay.bin from cograsp sil --record")->required();
  cmd->add_option("--table", o->table, "The table the recording was made with (the plan's table.bin)")->required();
  cmd->add_option("--out", o->out, "Write the per-cycle lines here instead of stdout");
  cmd->add_option("--timing-cycles", o->timing_cycles,
                  "Also time this many controller cycles (the recording over and over) and report median and max")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--timing-json", o->timing_json, "Write the timing figures to this JSON file");
  cmd->callback([&commands, o] {
    commands.action = [o] {
      auto r = std::make_unique<Replay>();
      r->recording = tables::read_table_file(o->recording);  // plain bytes; throws InputError
      r->table = tables::read_table_file(o->table);
      const app::ReplayError e = r->view.open(r->recording.data(), r->recording.size());
      if (e != app::ReplayError::ok) throw io::input_error(o->recording, 0, "", app::describe(e));
      r->view.config(r->config);
      r->table_status = control::open_table(r->config, r->table.data(), r->table.size(), r->table_view);
      if (r->table_status != tables::TableError::ok)
        std::cerr << "replay: " << o->table
                  << ": the controller refuses the table: " << tables::describe(r->table_status)
                  << " (replaying its refusal)\n";

      std::string lines;
      std::uint32_t differing = 0, first_difference = 0;
      run(*r, [&](control::FixedController& c, const control::FixedCycleInputs& in, control::FixedCycleOutputs& out) {
        c.step(in, out);
        control::FixedCycleOutputs recorded{};
        r->view.outputs(c.cycle() - 1, recorded);
        if (!same(out, recorded) && differing++ == 0) first_difference = c.cycle() - 1;
        char line[app::kReplayLineSize];
        lines.append(line, app::format_replay_line(c, out, line));
      });
      if (o->out.empty())
        std::cout << lines;
      else
        planner::write_file_atomically(o->out, lines);
      std::cerr << "replay: " << r->view.cycles() << " cycles, " << differing << " differ from the recording";
      if (differing) std::cerr << " (first: cycle " << first_difference << ")";
      std::cerr << '\n';

      if (o->timing_cycles > 0) {
        std::vector<float> ns;
        ns.reserve(static_cast<std::size_t>(o->timing_cycles));
        while (static_cast<long>(ns.size()) < o->timing_cycles)
          run(*r,
              [&](control::FixedController& c, const control::FixedCycleInputs& in, control::FixedCycleOutputs& out) {
                if (static_cast<long>(ns.size()) >= o->timing_cycles) return;
                const auto t0 = std::chrono::steady_clock::now();
                c.step(in, out);
                const auto t1 = std::chrono::steady_clock::now();
                ns.push_back(static_cast<float>(std::chrono::duration<double, std::nano>(t1 - t0).count()));
              });
        std::vector<float> sorted = ns;
        std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
        const double median = sorted[sorted.size() / 2];
        const double max = *std::max_element(ns.begin(), ns.end());
        std::fprintf(stderr, "replay: host cycle (both robots) over %ld cycles: median %.2f us, max %.2f us\n",
                     o->timing_cycles, median * 1e-3, max * 1e-3);
        if (!o->timing_json.empty()) {
          const nlohmann::json j{{"cycles", o->timing_cycles}, {"median_us", median * 1e-3}, {"max_us", max * 1e-3}};
          planner::write_file_atomically(o->timing_json, j.dump(2) + "\n");
        }
      }
      return differing == 0 ? 0 : 1;
    };
  });
}

}  // namespace cograsp::cli
