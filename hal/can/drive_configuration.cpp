#include "hal/can/drive_configuration.hpp"

#include "hal/can/pdo.hpp"

namespace cograsp::hal::can {
namespace {

constexpr std::uint32_t kPdoInvalid = 0x80000000u;  // bit 31 of a PDO's COB-ID
constexpr std::uint8_t kSynchronous = 1;            // transmission type: every SYNC

class Steps {
 public:
  explicit Steps(DriveConfiguration& c) : c_(&c) {}
  void write(std::uint16_t index, std::uint8_t sub, std::uint8_t size, std::uint32_t value) {
    if (c_->count < DriveConfiguration::kMaxSteps) c_->steps[c_->count++] = {index, sub, size, value};
  }
  void read(std::uint16_t index, std::uint8_t sub) { write(index, sub, 0, 0); }
  // A PDO: communication object `comm`, mapping object `comm + 0x200`, identifier `cob_id`.
  void pdo(std::uint16_t comm, std::uint32_t cob_id, const std::uint32_t* entries, int n) {
    const std::uint16_t mapping = static_cast<std::uint16_t>(comm + 0x200);
    write(comm, 1, 4, kPdoInvalid | cob_id);
    write(comm, 2, 1, kSynchronous);
    write(mapping, 0, 1, 0);
    for (int k = 0; k < n; ++k) write(mapping, static_cast<std::uint8_t>(k + 1), 4, entries[k]);
    write(mapping, 0, 1, static_cast<std::uint32_t>(n));
    write(comm, 1, 4, cob_id);
  }

 private:
  DriveConfiguration* c_;
};

// Mapping entries: index << 16 | sub-index << 8 | length in bits.
constexpr std::uint32_t kControlword = 0x60400010, kTargetTorque = 0x60710010;
constexpr std::uint32_t kStatusword = 0x60410010, kPosition = 0x60640020, kVelocity = 0x606C0020;

}  // namespace

DriveConfiguration drive_configuration(std::uint8_t node, std::uint32_t cycle_us, bool fd, std::uint16_t heartbeat_ms,
                                       std::uint8_t master_node, const NodeSetup& setup) {
  DriveConfiguration c;
  Steps s(c);
  s.read(0x1000, 0);
  for (std::uint8_t k = 1; k <= 4; ++k) s.read(0x1018, k);
  s.write(0x6060, 0, 1, 10);
  s.write(0x1005, 0, 4, cob::sync);
  s.write(0x1006, 0, 4, cycle_us);
  const InterpolationPeriod ip = interpolation_period(cycle_us);
  s.write(0x60C2, 1, 1, ip.value);
  s.write(0x60C2, 2, 1, static_cast<std::uint8_t>(ip.index));
  s.write(0x1017, 0, 2, heartbeat_ms);
  s.write(0x1016, 1, 4, (std::uint32_t{master_node} << 16) | (3u * heartbeat_ms));
  s.write(0x6072, 0, 2, setup.max_torque_permille);
  s.write(0x605A, 0, 2, static_cast<std::uint16_t>(setup.quick_stop_option));
  const std::uint32_t rpdo[] = {kControlword, kTargetTorque};
  s.pdo(0x1400, cob::rpdo1 + node, rpdo, 2);
  const std::uint32_t tpdo1[] = {kStatusword, kPosition, kVelocity};
  s.pdo(0x1800, cob::tpdo1 + node, tpdo1, fd ? 3 : 2);
  if (fd) {
    s.write(0x1801, 1, 4, kPdoInvalid | (cob::tpdo2 + node));
  } else {
    const std::uint32_t tpdo2[] = {kVelocity};
    s.pdo(0x1801, cob::tpdo2 + node, tpdo2, 1);
  }
  for (int k = 0; k < setup.extra_count && k < NodeSetup::kMaxExtraWrites; ++k) {
    const SdoStep& e = setup.extra[k];
    s.write(e.index, e.subindex, e.size, e.value);
  }
  if (setup.rated_torque_mNm == 0) s.read(0x6076, 0);
  if (setup.counts_per_rev == 0) s.read(0x608F, 1);
  s.read(0x603F, 0);
  s.read(0x6061, 0);
  return c;
}

}  // namespace cograsp::hal::can
