// One drive of a CiA 402 master behind hal::Drive: what firmware/app/control_cycle.hpp talks to, so
// the controller cannot tell a CAN drive from a simulated one.
#pragma once

#include "hal/can/cia402_master.hpp"
#include "hal/drive.hpp"

namespace cograsp::hal::can {

class CanDrive final : public Drive<FixedFormats> {
 public:
  CanDrive(Cia402Master& master, int index) : master_(&master), index_(index) {}
  virtual ~CanDrive() = default;
  DriveFeedback<FixedFormats> feedback() override { return master_->feedback(index_); }
  void command(const DriveCommand<FixedFormats>& c) override { master_->command(index_, c); }

 private:
  Cia402Master* master_;
  int index_;
};

}  // namespace cograsp::hal::can
