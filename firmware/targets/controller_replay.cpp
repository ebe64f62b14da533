// The controller image's replay runner (mps2-an500 Cortex-M7, mps2-an386 Cortex-M4): the SIL
// recording linked into the image goes cycle by cycle through the fixed-point controller, with the
// table linked in as const data. Each cycle's drive commands leave through semihosting as the line
// `cograsp replay` prints on the host for the same recording; the cycle's SysTick count is kept
// for the timing report printed at the end (lines starting with '#', not part of the comparison).
#include <cstdint>

#include "firmware/app/replay.hpp"
#include "firmware/app/text.hpp"
#include "firmware/targets/mps2/calibration.hpp"
#include "firmware/targets/mps2/semihosting.hpp"
#include "firmware/targets/mps2/systick.hpp"

extern "C" {
extern const std::uint8_t cograsp_table_begin[], cograsp_table_end[];
extern const std::uint8_t cograsp_recording_begin[], cograsp_recording_end[];
int app_main();
}

namespace {

using cograsp::target::semihost_write;
using cograsp::target::SysTick;
namespace text = cograsp::app::text;

// Everything the controller touches is static: its size is known at link time.
cograsp::app::ReplayView recording;
cograsp::control::FixedControllerConfig config;
cograsp::tables::TableView table;

struct TickStats {
  std::uint32_t min = UINT32_MAX, max = 0, cycles = 0;
  std::uint64_t sum = 0;
  void add(std::uint32_t t) { min = t < min ? t : min, max = t > max ? t : max, sum += t, ++cycles; }
};

void report(const char* name, const TickStats& s) {
  char line[160];
  char* at = text::put(line, "# ticks ");
  at = text::put(at, name);
  at = text::put(at, " cycles ");
  at = text::put_decimal(at, s.cycles);
  at = text::put(at, " min ");
  at = text::put_decimal(at, s.cycles ? s.min : 0);
  at = text::put(at, " max ");
  at = text::put_decimal(at, s.max);
  at = text::put(at, " mean ");
  at = text::put_decimal(at, s.cycles ? static_cast<std::uint32_t>(s.sum / s.cycles) : 0);
  at = text::put(at, "\n");
  *at = '\0';
  semihost_write(line);
}

}  // namespace

extern "C" int app_main() {
  using namespace cograsp;
  const app::ReplayError e = recording.open(cograsp_recording_begin,
                                            static_cast<std::size_t>(cograsp_recording_end - cograsp_recording_begin));
  if (e != app::ReplayError::ok) {
    semihost_write("replay: the recording is refused: ");
    semihost_write(app::describe(e));
    semihost_write("\n");
    return 2;
  }
  recording.config(config);
  const tables::TableError table_status = control::open_table(
      config, cograsp_table_begin, static_cast<std::size_t>(cograsp_table_end - cograsp_table_begin), table);
  static const tables::TableInterpolator interpolator(table);
  static control::FixedController controller(config, interpolator);
  controller.boot(table_status);  // a refused table replays as the refusal (drives stay disabled)

  SysTick::start();
  char calibration[64];
  *text::put(text::put_decimal(text::put(calibration, "# calibration ticks per 10000 instructions "),
                               cograsp::target::ticks_per_10000_instructions()),
             "\n") = '\0';
  semihost_write(calibration);

  TickStats all, follow;
  for (std::uint32_t n = 0; n < recording.cycles(); ++n) {
    static control::FixedCycleInputs in;
    static control::FixedCycleOutputs out;
    recording.inputs(n, in);
    const std::uint32_t t0 = SysTick::now();
    controller.step(in, out);
    const std::uint32_t ticks = SysTick::elapsed(t0, SysTick::now());
    all.add(ticks);
    if (controller.mode() == control::Mode::follow) follow.add(ticks);
    char line[app::kReplayLineSize];
    app::format_replay_line(controller, out, line);
    semihost_write(line);
  }
  report("all", all);
  report("follow", follow);
  return 0;
}
