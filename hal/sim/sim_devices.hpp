// The simulation backend of hal/: devices whose readings the SIL bench sets from the plant each tick
// and whose commands it takes back. A simulated drive enables at once when asked (the CiA 402
// sequence is the SocketCAN backend's business), and faults if told to.
#pragma once

#include "hal/cycle_clock.hpp"
#include "hal/drive.hpp"
#include "hal/ft_sensor.hpp"

namespace cograsp::hal::sim {

using H = FixedFormats;

class SimDrive final : public Drive<H> {
 public:
  virtual ~SimDrive() = default;
  DriveFeedback<H> feedback() override {
    DriveFeedback<H> f = reading;
    f.status = fault ? DriveStatus::fault
                     : (last.quick_stop ? DriveStatus::quick_stopped
                                        : (last.enable ? DriveStatus::enabled : DriveStatus::disabled));
    return f;
  }
  void command(const DriveCommand<H>& c) override { last = c; }

  DriveFeedback<H> reading{};  // position, velocity, fresh: set by the bench
  DriveCommand<H> last{};
  bool fault = false;
};

class SimFtSensor final : public FtSensor<H> {
 public:
  virtual ~SimFtSensor() = default;
  FtSample<H> sample() override { return reading; }
  FtSample<H> reading{};
};

class SimClock final : public CycleClock {
 public:
  virtual ~SimClock() = default;
  CycleTiming wait_for_next_cycle() override { return {cycle++, false}; }
  std::uint32_t cycle = 0;
};

}  // namespace cograsp::hal::sim
