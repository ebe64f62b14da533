#include "hal/can/sim_drive_node.hpp"

#include <algorithm>
#include <cmath>

namespace cograsp::hal::can {
namespace {

ObjectDictionaryIdentity identity_of(const SimDriveParams& p) {
  ObjectDictionaryIdentity id;
  id.node = p.node, id.fd = p.fd;
  id.rated_torque_mNm = p.rated_torque_mNm, id.counts_per_rev = p.counts_per_rev;
  id.serial = p.node;
  return id;
}

bool same_frame(const Frame& a, const Frame& b) {
  return a.id == b.id && a.length == b.length && std::equal(a.data, a.data + a.length, b.data);
}

}  // namespace

SimDriveNode::SimDriveNode(const SimDriveParams& p)
    : p_(p),
      od_(identity_of(p)),
      sdo_(p.node, od_),
      state_(p.boot_in_fault ? cia402::PowerState::fault : cia402::PowerState::switch_on_disabled) {
  if (p.boot_in_fault) error_code_ = 0x5000;  // device hardware
  angle_ = p.initial_angle_rad;
  publish_state();
}

void SimDriveNode::inject_fault(std::uint16_t error_code) {
  state_ = cia402::PowerState::fault, error_code_ = error_code;
  pending_emcy_ = true, pending_emcy_code_ = error_code;
}

void SimDriveNode::publish_state() {
  const double counts_per_rad = p_.counts_per_rev / (2 * M_PI);
  od_.set(0x6041, 0, cia402::statusword_of(state_));
  od_.set(0x6061, 0, od_.value(0x6060, 0));
  od_.set(0x603F, 0, error_code_);
  od_.set(0x1001, 0, error_code_ ? 0x01u : 0u);  // generic error
  od_.set(0x6064, 0, static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(angle_ * counts_per_rad))));
  od_.set(0x606C, 0, static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(velocity_ * counts_per_rad))));
  const double permille = p_.rated_torque_mNm ? torque_ * 1e6 / p_.rated_torque_mNm : 0.0;
  od_.set(0x6077, 0, static_cast<std::uint16_t>(static_cast<std::int16_t>(std::lround(permille))));
}

// The mapped objects of an RPDO, then the controlword through the power state machine.
void SimDriveNode::apply_rpdo(const Frame& f, Bus& bus) {
  if (const std::uint16_t emcy = od_.apply_rpdo(0, f)) {
    bus.send(emcy_frame(p_.node, {emcy, 0x10}));  // communication error
    return;
  }
  const std::uint16_t cw = static_cast<std::uint16_t>(od_.value(0x6040, 0));
  state_ = cia402::drive_transition(state_, cw, controlword_);
  controlword_ = cw;
}

void SimDriveNode::on_sync(Bus& bus) {
  ++syncs_;
  if (rpdo_pending_) apply_rpdo(rpdo_frame_, bus), rpdo_pending_ = false;
  if (p_.miss_every_nth_sync > 0 && syncs_ % static_cast<std::uint32_t>(p_.miss_every_nth_sync) == 0) return;
  publish_state();
  for (int n = 0; n < 2; ++n) {
    const SimObjectDictionary::PdoState s = od_.tpdo(n);
    Frame f;
    if (s.valid && s.transmission >= 1 && s.transmission <= 240 && syncs_ % s.transmission == 0 &&
        od_.encode_tpdo(n, f))
      bus.send(f);
  }
}

// As shipped (254, 255): a TPDO whenever what it maps has changed.
void SimDriveNode::send_event_tpdos(Bus& bus) {
  if (nmt_ != NmtState::operational) return;
  publish_state();
  for (int n = 0; n < 2; ++n) {
    const SimObjectDictionary::PdoState s = od_.tpdo(n);
    Frame f;
    if (!s.valid || s.transmission < 254 || !od_.encode_tpdo(n, f) || same_frame(f, last_tpdo_[n])) continue;
    bus.send(f);
    last_tpdo_[n] = f;
  }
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
        od_.reset_communication();
        booted_ = false, nmt_ = NmtState::boot_up, last_tpdo_[0] = last_tpdo_[1] = Frame{};
        break;
    }
    return;
  }
  Frame response;
  if (f.id == sdo::kRequestBase + p_.node && nmt_ != NmtState::stopped) {
    publish_state();  // an SDO reads what the drive is now
    if (sdo_.on_request(f, response)) {
      if (p_.sdo_delay_cycles > 0)
        delayed_.push_back({p_.sdo_delay_cycles, response});
      else
        bus.send(response);
    }
    return;
  }
  const SimObjectDictionary::PdoState r = od_.rpdo(0);
  if (nmt_ == NmtState::operational && r.valid && f.id == r.cob_id) {
    if (r.transmission <= 240)  // synchronous: taken at the next SYNC
      rpdo_frame_ = f, rpdo_pending_ = true;
    else
      apply_rpdo(f, bus);
    return;
  }
  if (f.id == (od_.value(0x1005, 0) & 0x7FF) && f.length == 0 && nmt_ == NmtState::operational) on_sync(bus);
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
    bus.send(emcy_frame(p_.node, {pending_emcy_code_, 0x01}));
    pending_emcy_ = false;
  }
  // A controlword written by SDO acts as one in an RPDO.
  if (const auto cw = static_cast<std::uint16_t>(od_.value(0x6040, 0)); cw != controlword_) {
    state_ = cia402::drive_transition(state_, cw, controlword_);
    controlword_ = cw;
  }
  // The motor: torque only while operation is enabled and in torque mode, at most 0x6072; braking
  // in quick stop.
  const bool driving = state_ == cia402::PowerState::operation_enabled && od_.value(0x6060, 0) == 10;
  const int limit = static_cast<int>(od_.value(0x6072, 0));
  const int permille = std::clamp<int>(static_cast<std::int16_t>(od_.value(0x6071, 0)), -limit, limit);
  torque_ = driving ? permille * 1e-3 * p_.rated_torque_mNm * 1e-3 : 0.0;
  if (state_ == cia402::PowerState::quick_stop_active) torque_ = -velocity_ * p_.rotor_inertia_kg_m2 / 2e-3;
  const double acc = (torque_ - p_.viscous_N_m_s * velocity_) / p_.rotor_inertia_kg_m2;
  velocity_ += acc * dt_s;
  angle_ += velocity_ * dt_s;
  time_s_ += dt_s;
  send_event_tpdos(bus);
  const std::uint32_t heartbeat_ms = od_.value(0x1017, 0);
  if (heartbeat_enabled_ && heartbeat_ms > 0 && time_s_ >= heartbeat_due_s_) {
    bus.send(heartbeat_frame(p_.node, nmt_));
    heartbeat_due_s_ = time_s_ + heartbeat_ms * 1e-3;
  }
}

}  // namespace cograsp::hal::can
