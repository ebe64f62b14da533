#include "app/replay_check.hpp"

#include <algorithm>
#include <chrono>

#include "planner_host/io/files.hpp"
#include "planner_host/io/input_error.hpp"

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

// The controller over the whole recording, booted as the image boots it; per cycle: `per_cycle`.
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

void open_replay(const std::string& recording_file, const std::string& table_file, Replay& r) {
  r.recording = io::read_bytes(recording_file);
  r.table = io::read_bytes(table_file);
  const app::ReplayError e = r.view.open(r.recording.data(), r.recording.size());
  if (e != app::ReplayError::ok) throw io::input_error(recording_file, 0, "", app::describe(e));
  r.view.config(r.config);
  r.table_status = control::open_table(r.config, r.table.data(), r.table.size(), r.table_view, &r.table_finding);
}

ReplayComparison replay_and_compare(const Replay& r) {
  ReplayComparison c;
  run(r,
      [&](control::FixedController& controller, const control::FixedCycleInputs& in, control::FixedCycleOutputs& out) {
        controller.step(in, out);
        control::FixedCycleOutputs recorded{};
        r.view.outputs(controller.cycle() - 1, recorded);
        if (!same(out, recorded) && c.differing++ == 0) c.first_difference = controller.cycle() - 1;
        char line[app::kReplayLineSize];
        c.lines.append(line, app::format_replay_line(controller, out, line));
      });
  return c;
}

CycleTiming time_cycles(const Replay& r, long cycles) {
  if (cycles <= 0 || r.view.cycles() == 0) return {};
  std::vector<float> ns;
  ns.reserve(static_cast<std::size_t>(cycles));
  while (static_cast<long>(ns.size()) < cycles)
    run(r, [&](control::FixedController& c, const control::FixedCycleInputs& in, control::FixedCycleOutputs& out) {
      if (static_cast<long>(ns.size()) >= cycles) return;
      const auto t0 = std::chrono::steady_clock::now();
      c.step(in, out);
      const auto t1 = std::chrono::steady_clock::now();
      ns.push_back(static_cast<float>(std::chrono::duration<double, std::nano>(t1 - t0).count()));
    });
  std::vector<float> sorted = ns;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  return {sorted[sorted.size() / 2] * 1e-3, *std::max_element(ns.begin(), ns.end()) * 1e-3};
}

}  // namespace cograsp::cli
