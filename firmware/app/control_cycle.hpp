// One controller cycle against the hardware interfaces: wait for the cycle clock, read every drive
// and F/T sensor, step the controller, write every drive. The only place where the controller and
// the hal/ backends (SocketCAN, the SIL plant) meet.
#pragma once

#include "firmware/control/controller.hpp"

namespace cograsp::app {

template <class P>
struct Hardware {
  using H = typename P::Hal;
  hal::CycleClock* clock;
  hal::Drive<H>* drives[control::kRobots][control::kJoints];
  hal::FtSensor<H>* ft[control::kRobots];
};

// Recording is off unless a recorder is given: it sees each cycle's inputs and outputs (the SIL
// bench's recording for the replay in the image, firmware/app/replay.hpp).
struct NoRecorder {
  template <class In, class Out>
  void operator()(const In&, const Out&) const {}
};

template <class P, class R, class Recorder = NoRecorder>
void run_cycle(Hardware<P>& hw, control::Controller<P, R>& controller, const Recorder& record = Recorder{}) {
  control::CycleInputs<P> in{};
  in.timing = hw.clock->wait_for_next_cycle();
  for (int r = 0; r < control::kRobots; ++r) {
    for (int j = 0; j < control::kJoints; ++j) in.drives[r][j] = hw.drives[r][j]->feedback();
    in.ft[r] = hw.ft[r]->sample();
  }
  control::CycleOutputs<P> out{};
  controller.step(in, out);
  record(in, out);
  for (int r = 0; r < control::kRobots; ++r)
    for (int j = 0; j < control::kJoints; ++j) hw.drives[r][j]->command(out.drives[r][j]);
}

}  // namespace cograsp::app
