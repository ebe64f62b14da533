// A simulated CiA 402 drive node speaking the real frames, strict as a conformant device: its object
// dictionary (sim_object_dictionary.hpp) behind an SDO server, NMT, the power state machine, cyclic
// synchronous torque mode, PDOs sent and taken as their communication and mapping parameters say
// (synchronous every n-th SYNC, or event-driven as shipped), heartbeat producer, EMCY; behind it a
// motor with rotor inertia and viscous friction. Faults can be injected the ways real drives
// misbehave: booting in fault, answering SDOs late, missing SYNCs, a fault with its EMCY in the
// middle of operation. Host side (cograsp can-sim, the tests).
#pragma once

#include <cstdint>
#include <deque>

#include "hal/can/bus.hpp"
#include "hal/can/cia402.hpp"
#include "hal/can/pdo.hpp"
#include "hal/can/sdo.hpp"
#include "hal/can/sim_object_dictionary.hpp"

namespace cograsp::hal::can {

struct SimDriveParams {
  std::uint8_t node = 1;
  bool fd = false;                         // on a CAN FD bus: PDOs up to 64 bytes
  std::uint32_t counts_per_rev = 1 << 17;  // encoder increments per motor turn
  std::uint32_t rated_torque_mNm = 2000;   // 0x6076
  double rotor_inertia_kg_m2 = 1e-4;       // what the torque drives
  double viscous_N_m_s = 1e-4;
  double initial_angle_rad = 0;  // motor side
  // Misbehaviour.
  bool boot_in_fault = false;
  int sdo_delay_cycles = 0;     // answers this many cycles late
  int miss_every_nth_sync = 0;  // 0: never
};

class SimDriveNode {
 public:
  explicit SimDriveNode(const SimDriveParams& p);

  // One step of the node: frames from the bus in, frames out, the motor integrated over dt.
  void step(Bus& bus, double dt_s);
  // Goes to fault and sends an EMCY with this error code (CiA 402: e.g. 0x2310 over-current).
  void inject_fault(std::uint16_t error_code);
  void stop_heartbeat() { heartbeat_enabled_ = false; }

  cia402::PowerState power_state() const { return state_; }
  NmtState nmt_state() const { return nmt_; }
  double motor_angle_rad() const { return angle_; }
  double motor_velocity_rad_s() const { return velocity_; }
  double applied_torque_N_m() const { return torque_; }
  std::int8_t mode_of_operation() const { return static_cast<std::int8_t>(od_.value(0x6060, 0)); }
  const SimObjectDictionary& objects() const { return od_; }
  SimObjectDictionary& objects() { return od_; }

 private:
  void on_frame(const Frame& f, Bus& bus);
  void on_sync(Bus& bus);
  void apply_rpdo(const Frame& f, Bus& bus);
  void publish_state();  // statusword, mode display, actual values into the objects
  void send_event_tpdos(Bus& bus);
  SimDriveParams p_;
  SimObjectDictionary od_;
  sdo::Server sdo_;
  cia402::PowerState state_;
  NmtState nmt_ = NmtState::boot_up;
  bool booted_ = false;
  std::uint16_t controlword_ = 0, error_code_ = 0;
  bool heartbeat_enabled_ = true, pending_emcy_ = false;
  std::uint16_t pending_emcy_code_ = 0;
  bool rpdo_pending_ = false;  // a synchronous RPDO, taken at the next SYNC
  Frame rpdo_frame_{};
  Frame last_tpdo_[2]{};  // what the event-driven TPDOs sent last
  double heartbeat_due_s_ = 0, time_s_ = 0;
  std::uint32_t syncs_ = 0;
  double angle_ = 0, velocity_ = 0, torque_ = 0;
  std::deque<std::pair<int, Frame>> delayed_;  // SDO answers waiting for their cycle
};

}  // namespace cograsp::hal::can
