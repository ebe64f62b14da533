// The CANopen master of one bus of CiA 402 drives: it resets the nodes and waits for their boot-up,
// configures each by SDO (cyclic synchronous torque mode, SYNC period, heartbeats, PDO mapping;
// reads the rated torque and the encoder resolution), starts them, and then every cycle reads their
// TPDOs, runs the power state machine toward what the controller asks, and sends the RPDOs and the
// SYNC. It watches heartbeats and EMCYs. Every way a drive or the bus can misbehave ends in a
// latched, named fault that the drives' feedback reports to the supervisor; nothing waits.
//
// Fixed capacity, no heap: this runs on the controller.
#pragma once

#include <cstdint>

#include "hal/can/bus.hpp"
#include "hal/can/bus_time.hpp"
#include "hal/can/can_ft_sensor.hpp"
#include "hal/can/cia402.hpp"
#include "hal/can/drive_configuration.hpp"
#include "hal/can/drive_units.hpp"
#include "hal/can/pdo.hpp"
#include "hal/can/sdo.hpp"
#include "hal/drive.hpp"

namespace cograsp::hal::can {

struct MasterConfig {
  std::uint32_t cycle_us = 400;
  bool fd = false;  // TPDOs as one CAN FD frame
  // The bus, for the bus-time budget (bus_time.hpp): a configuration whose worst-case cycle does
  // not fit the cycle with this margin kept free is refused before anything is sent.
  std::uint32_t nominal_bit_rate = 1000000, data_bit_rate = 5000000;
  std::uint32_t margin_permille = 200;
  std::uint16_t heartbeat_ms = 50;               // every drive's producer time (0x1017)
  std::uint32_t heartbeat_timeout_cycles = 500;  // a drive silent this long is lost (200 ms)
  std::uint32_t boot_timeout_cycles = 2500;      // boot-up heartbeats within 1 s
  std::uint32_t sdo_timeout_cycles = 250;        // each configuration transfer within 100 ms
};

enum class MasterState : std::uint8_t { resetting, waiting_for_boot, configuring, operational, failed };

enum class MasterFault : std::uint8_t {
  none,
  bus_budget_exceeded,  // the drives and sensors do not fit the cycle on this bus (refused at start)
  bad_configuration,    // the cycle has no interpolation time period 0x60C2 (refused at start)
  boot_timeout,         // a drive sent no boot-up
  sdo_failed,           // a configuration transfer aborted, timed out or went wrong
  bad_drive_value,      // not CiA 402 (0x1000), not in torque mode (0x6061), or 0 rated torque or resolution
  heartbeat_lost,
  emergency,         // an EMCY with a non-zero error code
  bad_frame,         // a drive's frame with a wrong length or kind
  unexpected_frame,  // an identifier nothing on this bus should send
  bus_error,         // an error frame from the CAN controller (bus off, error passive, ...)
};

const char* describe(MasterFault f);

struct MasterFaultRecord {
  MasterFault fault = MasterFault::none;
  std::uint8_t node = 0;
  std::uint16_t index = 0;    // the object of a failed SDO transfer
  std::uint8_t subindex = 0;  // and its sub-index
  std::uint32_t code = 0;     // its abort code (sdo::abort_name), the EMCY error code, or the bus time in µs
};

// What a drive says it is (0x1018): read during its configuration.
struct DriveIdentity {
  std::uint32_t vendor = 0, product = 0, revision = 0, serial = 0;
};

class Cia402Master {
 public:
  static constexpr int kMaxDrives = 8;
  static constexpr int kMaxSensors = 2;

  // nodes: the drives' node ids (1..127), count ≤ kMaxDrives; setups: what each node's
  // configuration adds (null: the defaults of NodeSetup).
  Cia402Master(Bus& bus, const MasterConfig& config, const std::uint8_t* nodes, int count,
               const NodeSetup* setups = nullptr);

  // At the start of a cycle: every received frame, the configuration's next step, the timeouts.
  void begin_cycle();
  // At its end: the RPDOs with the commands given, then the SYNC (when operational).
  void end_cycle();

  // An F/T sensor node on the same bus (before the first cycle; at most kMaxSensors): the master
  // waits for its boot-up, starts it, watches its heartbeat and hands it its frames.
  bool attach_sensor(CanFtSensor& sensor);

  DriveFeedback<FixedFormats> feedback(int drive) const;
  void command(int drive, const DriveCommand<FixedFormats>& c) { drives_[drive].command = c; }

  MasterState state() const { return state_; }
  const MasterFaultRecord& fault() const { return fault_; }
  cia402::PowerState power_state(int drive) const { return drives_[drive].power; }
  const DriveIdentity& identity(int drive) const { return drives_[drive].identity; }
  std::uint32_t rated_torque_mNm(int drive) const { return drives_[drive].rated_mNm; }
  std::uint32_t counts_per_rev(int drive) const { return drives_[drive].counts_per_rev; }
  std::uint32_t cycle() const { return cycle_; }

 private:
  struct DriveSlot {
    std::uint8_t node = 0;
    NodeSetup setup{};
    DriveIdentity identity{};
    DriveScale scale{};
    std::uint32_t rated_mNm = 0, counts_per_rev = 0;
    cia402::PowerState power = cia402::PowerState::unknown;
    std::uint16_t controlword = 0, statusword = 0, error_code = 0;
    DriveFeedbackPdo feedback{};
    bool booted = false, got_tpdo1 = false, got_tpdo2 = false, fresh = false, failed = false;
    bool seen_operational = false;  // a heartbeat in state operational since the start
    std::uint32_t last_heartbeat_cycle = 0;
    DriveCommand<FixedFormats> command{};
  };
  void latch(MasterFault f, std::uint8_t node, std::uint16_t index = 0, std::uint32_t code = 0,
             std::uint8_t subindex = 0);
  void take_reading(DriveSlot& d, const SdoStep& s, std::uint32_t v);
  void on_frame(const Frame& f);
  // A heartbeat of a node: boot-up before the start counts as booted; after it, a node that had been
  // operational rebooted (a fault), one that had not is the late echo of our reset and is started.
  void on_heartbeat(std::uint8_t node, NmtState s, bool& booted, bool& seen_operational, std::uint32_t& last);
  void next_configuration_step();
  void plan_configuration(int drive);  // plan_ for that drive
  int slot_of(std::uint32_t id, std::uint32_t base) const;

  struct SensorSlot {
    CanFtSensor* sensor = nullptr;
    bool booted = false, seen_operational = false;
    std::uint32_t last_heartbeat_cycle = 0;
  };
  SensorSlot sensors_[kMaxSensors];
  int sensor_count_ = 0;
  Bus* bus_;
  MasterConfig config_;
  DriveSlot drives_[kMaxDrives];
  int count_ = 0;
  MasterState state_ = MasterState::resetting;
  MasterFaultRecord fault_{};
  std::uint32_t cycle_ = 0, state_cycle_ = 0;
  sdo::Client sdo_;
  DriveConfiguration plan_{};  // of the drive being configured
  int config_drive_ = 0, config_step_ = -1;
};

}  // namespace cograsp::hal::can
