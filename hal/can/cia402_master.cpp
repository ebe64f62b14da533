#include "hal/can/cia402_master.hpp"

namespace cograsp::hal::can {
namespace {

constexpr std::uint8_t kMasterNode = 0x7F;  // the heartbeat the drives consume (0x1016)

}  // namespace

const char* describe(MasterFault f) {
  switch (f) {
    case MasterFault::none:
      return "none";
    case MasterFault::bus_budget_exceeded:
      return "the drives and sensors do not fit the cycle on this bus";
    case MasterFault::bad_configuration:
      return "the cycle has no interpolation time period (value x 10^index s, value at most 255)";
    case MasterFault::boot_timeout:
      return "a drive sent no boot-up";
    case MasterFault::sdo_failed:
      return "a configuration transfer failed";
    case MasterFault::bad_drive_value:
      return "a drive is not a CiA 402 drive in torque mode, or reported a rated torque or resolution of 0";
    case MasterFault::heartbeat_lost:
      return "a drive's heartbeat stopped";
    case MasterFault::emergency:
      return "a drive sent an emergency";
    case MasterFault::bad_frame:
      return "a drive's frame had a wrong length or kind";
    case MasterFault::unexpected_frame:
      return "a frame with an identifier nobody on this bus sends";
    case MasterFault::bus_error:
      return "the CAN controller reported a bus error";
  }
  return "unknown";
}

Cia402Master::Cia402Master(Bus& bus, const MasterConfig& config, const std::uint8_t* nodes, int count,
                           const NodeSetup* setups)
    : bus_(&bus), config_(config), count_(count < kMaxDrives ? count : kMaxDrives) {
  for (int i = 0; i < count_; ++i) {
    drives_[i].node = nodes[i];
    if (setups) drives_[i].setup = setups[i];
  }
}

void Cia402Master::latch(MasterFault f, std::uint8_t node, std::uint16_t index, std::uint32_t code,
                         std::uint8_t subindex) {
  if (fault_.fault == MasterFault::none) fault_ = {f, node, index, subindex, code};
  for (int i = 0; i < count_; ++i)
    if (node == 0 || drives_[i].node == node) drives_[i].failed = true;
  if (state_ != MasterState::operational) state_ = MasterState::failed;
}

bool Cia402Master::attach_sensor(CanFtSensor& sensor) {
  if (sensor_count_ == kMaxSensors || state_ != MasterState::resetting) return false;
  sensors_[sensor_count_++].sensor = &sensor;
  return true;
}

int Cia402Master::slot_of(std::uint32_t id, std::uint32_t base) const {
  for (int i = 0; i < count_; ++i)
    if (id == base + drives_[i].node) return i;
  return -1;
}

void Cia402Master::on_heartbeat(std::uint8_t node, NmtState s, bool& booted, bool& seen_operational,
                                std::uint32_t& last) {
  last = cycle_;
  if (state_ != MasterState::operational) {
    booted = booted || s == NmtState::boot_up;
    return;
  }
  if (s == NmtState::operational) seen_operational = true;
  if (s != NmtState::boot_up) return;
  if (seen_operational) return latch(MasterFault::heartbeat_lost, node);  // it rebooted: its configuration is gone
  bus_->send(nmt_frame(NmtCommand::start, node));
}

void Cia402Master::on_frame(const Frame& f) {
  if (f.error) return latch(MasterFault::bus_error, 0);
  // SDO responses belong to the client.
  if (f.id >= sdo::kResponseBase && f.id < sdo::kResponseBase + 0x80) {
    Frame next;
    bool send = false;
    if (sdo_.on_frame(f, next, send) && send) bus_->send(next);
    if (slot_of(f.id, sdo::kResponseBase) < 0) latch(MasterFault::unexpected_frame, 0, 0, f.id);
    return;
  }
  for (int k = 0; k < sensor_count_; ++k) {
    SensorSlot& ss = sensors_[k];
    const std::uint8_t node = ss.sensor->node();
    if (f.id == cob::heartbeat + node) {
      NmtState st{};
      if (!decode_heartbeat(f, node, st)) return latch(MasterFault::bad_frame, node, 0, f.id);
      return on_heartbeat(node, st, ss.booted, ss.seen_operational, ss.last_heartbeat_cycle);
    }
    if (f.id == cob::tpdo1 + node || f.id == cob::tpdo2 + node) {
      if (!ss.sensor->on_frame(f)) latch(MasterFault::bad_frame, node, 0, f.id);
      return;
    }
  }
  if (int i = slot_of(f.id, cob::heartbeat); i >= 0) {
    DriveSlot& d = drives_[i];
    NmtState s{};
    if (!decode_heartbeat(f, d.node, s)) return latch(MasterFault::bad_frame, d.node, 0, f.id);
    return on_heartbeat(d.node, s, d.booted, d.seen_operational, d.last_heartbeat_cycle);
  }
  if (int i = slot_of(f.id, cob::emcy); i >= 0) {
    Emergency e{};
    if (!decode_emcy(f, drives_[i].node, e)) return latch(MasterFault::bad_frame, drives_[i].node, 0, f.id);
    drives_[i].error_code = e.error_code;
    if (e.error_code != 0) latch(MasterFault::emergency, drives_[i].node, 0, e.error_code);
    return;
  }
  if (int i = slot_of(f.id, cob::tpdo1); i >= 0) {
    DriveSlot& d = drives_[i];
    const bool ok = config_.fd ? decode_tpdo_fd(f, d.node, d.feedback) : decode_tpdo1(f, d.node, d.feedback);
    if (!ok) return latch(MasterFault::bad_frame, d.node, 0, f.id);
    d.got_tpdo1 = true;
    d.got_tpdo2 = d.got_tpdo2 || config_.fd;
    return;
  }
  if (int i = slot_of(f.id, cob::tpdo2); i >= 0 && !config_.fd) {
    if (!decode_tpdo2(f, drives_[i].node, drives_[i].feedback))
      return latch(MasterFault::bad_frame, drives_[i].node, 0, f.id);
    drives_[i].got_tpdo2 = true;
    return;
  }
  if (f.id == cob::sync || f.id == cob::nmt) return;  // our own, looped back by some interfaces
  latch(MasterFault::unexpected_frame, 0, 0, f.id);
}

void Cia402Master::take_reading(DriveSlot& d, const SdoStep& s, std::uint32_t v) {
  if (s.index == 0x1018 && s.subindex >= 1 && s.subindex <= 4) {
    std::uint32_t* id[] = {&d.identity.vendor, &d.identity.product, &d.identity.revision, &d.identity.serial};
    *id[s.subindex - 1] = v;
  }
  if (s.index == 0x6076) d.rated_mNm = v;
  if (s.index == 0x608F) d.counts_per_rev = v;
  if (s.index == 0x603F) d.error_code = static_cast<std::uint16_t>(v);
  if ((s.index == 0x1000 && (v & 0xFFFFu) != 402) || (s.index == 0x6061 && (v & 0xFFu) != 10))
    latch(MasterFault::bad_drive_value, d.node, s.index, v, s.subindex);
}

void Cia402Master::plan_configuration(int drive) {
  const DriveSlot& d = drives_[drive];
  plan_ = drive_configuration(d.node, config_.cycle_us, config_.fd, config_.heartbeat_ms, kMasterNode, d.setup);
}

void Cia402Master::next_configuration_step() {
  // The result of the transfer that just ended.
  if (config_step_ >= 0) {
    const SdoStep& s = plan_.steps[config_step_];
    DriveSlot& d = drives_[config_drive_];
    if (sdo_.status() != sdo::Status::done)
      return latch(MasterFault::sdo_failed, d.node, s.index, sdo_.abort_code(), s.subindex);
    if (s.size == 0) {
      std::uint32_t v = 0;
      for (std::size_t k = 0; k < sdo_.size() && k < 4; ++k) v |= std::uint32_t{sdo_.data()[k]} << (8 * k);
      take_reading(d, s, v);
      if (fault_.fault != MasterFault::none) return;
    }
  }
  if (count_ == 0 || ++config_step_ == plan_.count) {
    if (count_ > 0 && config_step_ > 0) {
      DriveSlot& d = drives_[config_drive_];
      if (d.setup.rated_torque_mNm) d.rated_mNm = d.setup.rated_torque_mNm;
      if (d.setup.counts_per_rev) d.counts_per_rev = d.setup.counts_per_rev;
      if (d.rated_mNm == 0 || d.counts_per_rev == 0) return latch(MasterFault::bad_drive_value, d.node);
      d.scale = make_drive_scale(d.counts_per_rev, d.rated_mNm);
      if (d.setup.polarity < 0)  // the other way round, at no cost in the cycle: negative factors
        d.scale.counts_to_angle = -d.scale.counts_to_angle, d.scale.torque_to_permille = -d.scale.torque_to_permille;
      ++config_drive_;
    }
    config_step_ = 0;
    if (count_ == 0 || config_drive_ == count_) {  // every drive configured (or none): start them all
      bus_->send(nmt_frame(NmtCommand::start, 0));
      state_ = MasterState::operational, state_cycle_ = cycle_;
      for (int i = 0; i < count_; ++i) drives_[i].last_heartbeat_cycle = cycle_;
      for (int k = 0; k < sensor_count_; ++k) sensors_[k].last_heartbeat_cycle = cycle_;
      config_step_ = -1;
      return;
    }
    plan_configuration(config_drive_);
  }
  const SdoStep& s = plan_.steps[config_step_];
  const std::uint8_t node = drives_[config_drive_].node;
  Frame request;
  std::uint8_t bytes[4] = {};
  for (int k = 0; k < 4; ++k) bytes[k] = static_cast<std::uint8_t>(s.value >> (8 * k));
  const bool started =
      s.size == 0 ? sdo_.start_upload(node, s.index, s.subindex, config_.sdo_timeout_cycles, request)
                  : sdo_.start_download(node, s.index, s.subindex, bytes, s.size, config_.sdo_timeout_cycles, request);
  if (started) bus_->send(request);
}

void Cia402Master::begin_cycle() {
  ++cycle_;
  for (int i = 0; i < count_; ++i) drives_[i].got_tpdo1 = drives_[i].got_tpdo2 = false;
  Frame f;
  for (int n = 0; n < 256 && bus_->receive(f); ++n) on_frame(f);  // bounded: a flooding bus cannot hold us
  for (int k = 0; k < sensor_count_; ++k) sensors_[k].sensor->begin_cycle();
  for (int i = 0; i < count_; ++i) {
    DriveSlot& d = drives_[i];
    d.fresh = d.got_tpdo1 && d.got_tpdo2;
    if (d.fresh) d.statusword = d.feedback.statusword, d.power = cia402::decode_statusword(d.statusword);
  }
  switch (state_) {
    case MasterState::resetting: {
      const BusSpec spec{config_.fd ? BusKind::fd : BusKind::classic, config_.nominal_bit_rate, config_.data_bit_rate,
                         count_, sensor_count_};
      if (!fits_cycle(spec, config_.cycle_us, config_.margin_permille))
        return latch(MasterFault::bus_budget_exceeded, 0, 0,
                     static_cast<std::uint32_t>(cycle_traffic(spec).time_ns / 1000));
      if (!interpolation_period(config_.cycle_us).exact) return latch(MasterFault::bad_configuration, 0);
      bus_->send(nmt_frame(NmtCommand::reset_communication, 0));
      state_ = MasterState::waiting_for_boot, state_cycle_ = cycle_;
      break;
    }
    case MasterState::waiting_for_boot: {
      bool all = true;
      for (int i = 0; i < count_; ++i) all = all && drives_[i].booted;
      for (int k = 0; k < sensor_count_; ++k) all = all && sensors_[k].booted;
      if (all) {
        state_ = MasterState::configuring, state_cycle_ = cycle_;
        config_drive_ = 0, config_step_ = -1;
        if (count_ > 0) plan_configuration(0);
        next_configuration_step();
      } else if (cycle_ - state_cycle_ > config_.boot_timeout_cycles) {
        for (int i = 0; i < count_; ++i)
          if (!drives_[i].booted) return latch(MasterFault::boot_timeout, drives_[i].node);
        for (int k = 0; k < sensor_count_; ++k)
          if (!sensors_[k].booted) return latch(MasterFault::boot_timeout, sensors_[k].sensor->node());
      }
      break;
    }
    case MasterState::configuring:
      sdo_.tick();
      if (sdo_.status() != sdo::Status::busy) next_configuration_step();
      break;
    case MasterState::operational:
      for (int i = 0; i < count_; ++i)
        if (cycle_ - drives_[i].last_heartbeat_cycle > config_.heartbeat_timeout_cycles)
          latch(MasterFault::heartbeat_lost, drives_[i].node);
      for (int k = 0; k < sensor_count_; ++k)
        if (cycle_ - sensors_[k].last_heartbeat_cycle > config_.heartbeat_timeout_cycles)
          latch(MasterFault::heartbeat_lost, sensors_[k].sensor->node());
      break;
    case MasterState::failed:
      break;
  }
}

void Cia402Master::end_cycle() {
  if (state_ != MasterState::operational) return;
  for (int i = 0; i < count_; ++i) {
    DriveSlot& d = drives_[i];
    const cia402::Goal goal = d.failed || d.command.quick_stop
                                  ? cia402::Goal::quick_stop
                                  : (d.command.enable ? cia402::Goal::enabled : cia402::Goal::disabled);
    d.controlword = cia402::next_controlword(d.power, goal, d.controlword);
    const bool torque = goal == cia402::Goal::enabled && d.power == cia402::PowerState::operation_enabled;
    const std::int16_t permille = torque ? permille_of_torque(d.scale, d.command.torque) : std::int16_t{0};
    bus_->send(rpdo_frame(d.node, {d.controlword, permille}));
  }
  bus_->send(sync_frame());
}

DriveFeedback<FixedFormats> Cia402Master::feedback(int drive) const {
  const DriveSlot& d = drives_[drive];
  DriveFeedback<FixedFormats> f{};
  f.position = angle_of_counts(d.scale, d.feedback.position);
  f.velocity = velocity_of_counts(d.scale, d.feedback.velocity);
  f.status = d.failed || state_ != MasterState::operational ? (d.failed ? DriveStatus::fault : DriveStatus::disabled)
                                                            : cia402::drive_status(d.power);
  f.fresh = d.fresh;
  f.error_code = d.error_code;
  return f;
}

}  // namespace cograsp::hal::can
