#include "hal/can/sim_drive_node.hpp"

#include <cmath>
#include <cstring>

namespace cograsp::hal::can {
namespace {

template <class T>
std::uint32_t put(T v, std::uint8_t* data, std::size_t& size) {
  std::memcpy(data, &v, sizeof v);  // little-endian host, as CANopen
  size = sizeof v;
  return 0;
}

template <class T>
bool get(const std::uint8_t* data, std::size_t size, T& v) {
  if (size != sizeof v) return false;
  std::memcpy(&v, data, sizeof v);
  return true;
}

}  // namespace

SimDriveNode::SimDriveNode(const SimDriveParams& p)
    : p_(p),
      sdo_(p.node, *this),
      state_(p.boot_in_fault ? cia402::PowerState::fault : cia402::PowerState::switch_on_disabled) {
  if (p.boot_in_fault) error_code_ = 0x5000;  // device hardware
  angle_ = p.initial_angle_rad;
}

std::uint32_t SimDriveNode::read(std::uint16_t index, std::uint8_t sub, std::uint8_t* data, std::size_t& size) {
  switch (index) {
    case 0x1000:
      return put<std::uint32_t>(0x00020192, data, size);  // device type: CiA 402 drive
    case 0x1006:
      return put<std::uint32_t>(sync_period_us_, data, size);
    case 0x1017:
      return put<std::uint16_t>(heartbeat_ms_, data, size);
    case 0x1008: {  // manufacturer device name: a string longer than 4 bytes (segmented upload)
      const char name[] = "cograsp simulated CiA 402 drive";
      std::memcpy(data, name, sizeof name - 1);
      size = sizeof name - 1;
      return 0;
    }
    case 0x603F:
      return put<std::uint16_t>(error_code_, data, size);
    case 0x6041:
      return put<std::uint16_t>(cia402::statusword_of(state_), data, size);
    case 0x6061:
      return put<std::int8_t>(mode_, data, size);
    case 0x6076:
      return put<std::uint32_t>(p_.rated_torque_mNm, data, size);
    case 0x608F:
      return sub == 1 ? put<std::uint32_t>(p_.counts_per_rev, data, size) : sdo::abort_code::no_object;
    default:
      return sdo::abort_code::no_object;
  }
}

std::uint32_t SimDriveNode::write(std::uint16_t index, std::uint8_t sub, const std::uint8_t* data, std::size_t size) {
  switch (index) {
    case 0x6060: {
      std::int8_t m = 0;
      if (!get(data, size, m)) return sdo::abort_code::length_mismatch;
      if (m != 10 && m != 0) return 0x06090030;  // value range exceeded: only cyclic synchronous torque
      mode_ = m;
      return 0;
    }
    case 0x1006:
      return get(data, size, sync_period_us_) ? 0 : sdo::abort_code::length_mismatch;
    case 0x1017:
      return get(data, size, heartbeat_ms_) ? 0 : sdo::abort_code::length_mismatch;
    case 0x1016:  // heartbeat consumer: accepted, not acted upon by the simulation
    case 0x1600:
    case 0x1A00:
    case 0x1A01:  // PDO mappings: accepted as the fixed ones of frame_layout.hpp
      return (void)sub, 0;
    default:
      return sdo::abort_code::no_object;
  }
}

void SimDriveNode::inject_fault(std::uint16_t error_code) {
  state_ = cia402::PowerState::fault, error_code_ = error_code;
  pending_emcy_ = true;
}

void SimDriveNode::on_frame(const Frame& f, Bus& bus) {
  if (f.error) return;
  if (f.id == cob::nmt && f.length == 2 && (f.data[1] == 0 || f.data[1] == p_.node)) {
    switch (static_cast<NmtCommand>(f.data[0])) {
      case NmtCommand::start:
        nmt_ = NmtState::operational;
        break;
      case NmtCommand::stop:
        nmt_ = NmtState::stopped;
        break;
      case NmtCommand::enter_pre_operational:
        nmt_ = NmtState::pre_operational;
        break;
      case NmtCommand::reset_node:
      case NmtCommand::reset_communication:
        booted_ = false, nmt_ = NmtState::boot_up;
        break;
    }
    return;
  }
  Frame response;
  if (f.id == sdo::kRequestBase + p_.node && nmt_ != NmtState::stopped) {
    if (sdo_.on_request(f, response)) {
      if (p_.sdo_delay_cycles > 0)
        delayed_.push_back({p_.sdo_delay_cycles, response});
      else
        bus.send(response);
    }
    return;
  }
  DriveCommandPdo cmd;
  if (nmt_ == NmtState::operational && decode_rpdo(f, p_.node, cmd)) {
    state_ = cia402::drive_transition(state_, cmd.controlword, controlword_);
    controlword_ = cmd.controlword;
    target_permille_ = cmd.target_torque_permille;
    return;
  }
  if (f.id == cob::sync && f.length == 0 && nmt_ == NmtState::operational) {
    ++syncs_;
    if (p_.miss_every_nth_sync > 0 && syncs_ % static_cast<std::uint32_t>(p_.miss_every_nth_sync) == 0) return;
    const double counts_per_rad = p_.counts_per_rev / (2 * M_PI);
    const DriveFeedbackPdo fb{cia402::statusword_of(state_),
                              static_cast<std::int32_t>(std::lround(angle_ * counts_per_rad)),
                              static_cast<std::int32_t>(std::lround(velocity_ * counts_per_rad))};
    if (p_.fd) {
      bus.send(tpdo_fd_frame(p_.node, fb));
    } else {
      bus.send(tpdo1_frame(p_.node, fb));
      bus.send(tpdo2_frame(p_.node, fb));
    }
  }
}

void SimDriveNode::step(Bus& bus, double dt_s) {
  if (!booted_) {  // boot-up: the heartbeat with state 0, then pre-operational
    bus.send(heartbeat_frame(p_.node, NmtState::boot_up));
    booted_ = true, nmt_ = NmtState::pre_operational;
  }
  for (auto& d : delayed_) --d.first;
  while (!delayed_.empty() && delayed_.front().first <= 0) {
    bus.send(delayed_.front().second);
    delayed_.pop_front();
  }
  Frame f;
  while (bus.receive(f)) on_frame(f, bus);
  if (pending_emcy_) {
    bus.send(emcy_frame(p_.node, {error_code_, 0x01}));
    pending_emcy_ = false;
  }
  // The motor: torque only while operation is enabled and in torque mode; braking in quick stop.
  const bool driving = state_ == cia402::PowerState::operation_enabled && mode_ == 10;
  torque_ = driving ? target_permille_ * 1e-3 * p_.rated_torque_mNm * 1e-3 : 0.0;
  if (state_ == cia402::PowerState::quick_stop_active) torque_ = -velocity_ * p_.rotor_inertia_kg_m2 / 2e-3;
  const double acc = (torque_ - p_.viscous_N_m_s * velocity_) / p_.rotor_inertia_kg_m2;
  velocity_ += acc * dt_s;
  angle_ += velocity_ * dt_s;
  time_s_ += dt_s;
  if (heartbeat_enabled_ && heartbeat_ms_ > 0 && time_s_ >= heartbeat_due_s_) {
    bus.send(heartbeat_frame(p_.node, nmt_));
    heartbeat_due_s_ = time_s_ + heartbeat_ms_ * 1e-3;
  }
}

}  // namespace cograsp::hal::can
