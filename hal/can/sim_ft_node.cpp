#include "hal/can/sim_ft_node.hpp"

#include <cmath>

namespace cograsp::hal::can {

void SimFtNode::step(Bus& bus, double dt_s) {
  if (!booted_) {
    bus.send(heartbeat_frame(p_.node, NmtState::boot_up));
    booted_ = true, nmt_ = NmtState::pre_operational;
  }
  Frame f;
  while (bus.receive(f)) {
    if (f.error) continue;
    if (f.id == cob::nmt && f.length == 2 && (f.data[1] == 0 || f.data[1] == p_.node)) {
      const auto c = static_cast<NmtCommand>(f.data[0]);
      if (c == NmtCommand::start) nmt_ = NmtState::operational;
      if (c == NmtCommand::stop) nmt_ = NmtState::stopped;
      if (c == NmtCommand::enter_pre_operational) nmt_ = NmtState::pre_operational;
      if (c == NmtCommand::reset_node || c == NmtCommand::reset_communication) booted_ = false;
      continue;
    }
    if (f.id == cob::sync && f.length == 0 && nmt_ == NmtState::operational) {
      FtCounts s{};
      for (int i = 0; i < 6; ++i) {
        const double v = wrench[i] / (i < 3 ? p_.newton_per_count : p_.newton_metre_per_count);
        const double clamped = std::fmax(-32767.0, std::fmin(32767.0, std::nearbyint(v)));
        s.counts[i] = static_cast<std::int16_t>(clamped);
        if (std::abs(clamped) >= 32767.0) s.saturated |= static_cast<std::uint8_t>(1u << i);
      }
      s.counter = ++counter_;
      s.status = fault ? 1 : 0;
      if (p_.fd) {
        bus.send(ft_fd_frame(p_.node, s));
      } else {
        bus.send(ft_force_frame(p_.node, s));
        bus.send(ft_moment_frame(p_.node, s));
      }
    }
  }
  time_s_ += dt_s;
  if (time_s_ >= heartbeat_due_s_) {
    bus.send(heartbeat_frame(p_.node, nmt_));
    heartbeat_due_s_ = time_s_ + 0.05;
  }
}

}  // namespace cograsp::hal::can
