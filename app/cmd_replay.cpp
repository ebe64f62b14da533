// `cograsp replay`: a SIL recording (cograsp sil --record) through the host build of the firmware
// controller. Prints one line per cycle, the same lines the Cortex-M image prints for the same
// recording, checks the commands against the recorded ones, and can time the cycle on the host.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.hpp"
#include "app/replay_check.hpp"
#include "planner_host/control/table_refusal.hpp"
#include "planner_host/io/files.hpp"
#include "planner_host/io/finite_json.hpp"

namespace cograsp::cli {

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
                  "Also time this many controller cycles (the recording over and over) and report median and max; "
                  "at most 10^8 (0.4 GB of timings)")
      ->check(CLI::Range(0L, 100000000L));
  cmd->add_option("--timing-json", o->timing_json, "Write the timing figures to this JSON file");
  cmd->callback([&commands, o] {
    commands.action = [o] {
      auto r = std::make_unique<Replay>();
      open_replay(o->recording, o->table, *r);
      if (r->table_status != tables::TableError::ok)
        std::cerr << "replay: " << o->table << ": the controller refuses the table: "
                  << control_setup::describe_table_refusal(r->table_status, r->table_finding, r->config.period_us)
                  << " (replaying its refusal)\n";

      const ReplayComparison c = replay_and_compare(*r);
      if (o->out.empty())
        std::cout << c.lines;
      else
        io::write_file_atomically(o->out, c.lines);
      std::cerr << "replay: " << r->view.cycles() << " cycles, " << c.differing << " differ from the recording";
      if (c.differing) std::cerr << " (first: cycle " << c.first_difference << ")";
      std::cerr << '\n';

      if (o->timing_cycles > 0) {
        const CycleTiming t = time_cycles(*r, o->timing_cycles);
        std::fprintf(stderr, "replay: host cycle (both robots) over %ld cycles: median %.2f us, max %.2f us\n",
                     o->timing_cycles, t.median_us, t.max_us);
        if (!o->timing_json.empty()) {
          const nlohmann::json j{{"cycles", o->timing_cycles}, {"median_us", t.median_us}, {"max_us", t.max_us}};
          io::write_file_atomically(o->timing_json, io::finite_dump(j, o->timing_json));
        }
      }
      return c.differing == 0 ? 0 : 1;
    };
  });
}

}  // namespace cograsp::cli
