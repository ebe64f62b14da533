// The longest time a CAN or CAN FD frame can occupy the bus, with worst-case bit stuffing, and the
// bus time one controller cycle needs for a set of devices: the arithmetic of `cograsp bus-budget`.
//
// Classic CAN, 11-bit identifier, n data bytes: 34 + 8n bits exposed to stuffing (SOF to CRC), at
// most one stuff bit per 4 of them after the first, plus 13 bits of CRC delimiter, ACK, EOF and
// interframe space: 47 + 8n + floor((33 + 8n) / 4) bits (Davis, Burns, Bril, Lukkien 2007).
//
// CAN FD, 11-bit identifier, bit-rate switch: SOF to BRS (17 bits, at most 4 stuff bits) and CRC
// delimiter, ACK, EOF and interframe space (13 bits) at the nominal rate; ESI, DLC, the data (padded
// to the next valid FD length), the dynamic stuff bits of the whole SOF-to-data span beyond the
// arbitration phase's, the stuff count (4), the CRC (17 bits up to 16 bytes, 21 above) and one
// fixed stuff bit per 4 bits of stuff count and CRC plus one before them at the data rate. Where a
// bit's rate is in doubt (the switch points, where the stuff bits fall) the slower rate is taken,
// so this bounds the frame from above.
#pragma once

#include <cstdint>

#include "hal/can/frame_layout.hpp"

namespace cograsp::hal::can {

// The smallest CAN FD data length (0…8, 12, 16, 20, 24, 32, 48, 64) that holds n bytes; -1 above 64.
constexpr int fd_padded_length(int n) {
  constexpr int lengths[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
  for (int l : lengths)
    if (n <= l) return l;
  return -1;
}

struct FrameBits {
  int nominal;  // bits at the nominal (arbitration) bit rate
  int data;     // bits at the data bit rate (CAN FD with bit-rate switch; 0 for classic CAN)
};

constexpr FrameBits classic_frame_bits(int n) {
  const int exposed = 34 + 8 * n;
  return {exposed + 13 + (exposed - 1) / 4, 0};
}

constexpr FrameBits fd_frame_bits(int n) {
  const int padded = fd_padded_length(n);
  const int arbitration = 17;                           // SOF .. BRS
  const int arbitration_stuff = (arbitration - 1) / 4;  // at most 4
  const int span = arbitration + 1 + 4 + 8 * padded;    // SOF .. end of data: dynamic stuffing
  const int dynamic_stuff_in_data = (span - 1) / 4 - arbitration_stuff;
  const int crc = padded <= 16 ? 17 : 21;
  const int fixed_stuff = 1 + (4 + crc) / 4;
  const int data_phase = 1 + 4 + 8 * padded + dynamic_stuff_in_data + 4 + crc + fixed_stuff;
  return {arbitration + arbitration_stuff + 13, data_phase};
}

// One bus: its kind, bit rates and the devices on it.
struct BusSpec {
  BusKind kind = BusKind::classic;
  std::uint32_t nominal_bit_rate = 1000000;  // bit/s
  std::uint32_t data_bit_rate = 1000000;     // bit/s (CAN FD data phase)
  int drives = 0;
  int ft_sensors = 0;
};

struct CycleTraffic {
  int frames = 0;             // per cycle, heartbeats included
  std::uint64_t time_ns = 0;  // worst-case bus time, rounded up
};

constexpr std::uint64_t bits_ns(int bits, std::uint32_t rate) {
  return (std::uint64_t{static_cast<std::uint32_t>(bits)} * 1000000000ull + rate - 1) / rate;
}

// Per cycle: one SYNC, every device's cyclic frames, and a heartbeat of every node (they are not
// synchronised with the cycle, so a worst-case cycle meets all of them). SYNC and heartbeats are
// classic frames on either kind of bus.
constexpr CycleTraffic cycle_traffic(const BusSpec& b) {
  CycleTraffic t{};
  auto frame_ns = [&](int payload) {
    if (b.kind == BusKind::classic) return bits_ns(classic_frame_bits(payload).nominal, b.nominal_bit_rate);
    const FrameBits f = fd_frame_bits(payload);
    return bits_ns(f.nominal, b.nominal_bit_rate) + bits_ns(f.data, b.data_bit_rate);
  };
  t.time_ns = bits_ns(classic_frame_bits(kSyncPayload).nominal, b.nominal_bit_rate), t.frames = 1;
  auto add = [&](const CyclicFrames& f, int devices) {
    for (int i = 0; i < f.count; ++i) t.time_ns += static_cast<std::uint64_t>(devices) * frame_ns(f.payload[i]);
    t.frames += devices * f.count;
  };
  add(drive_frames(b.kind), b.drives);
  add(ft_sensor_frames(b.kind), b.ft_sensors);
  const int nodes = b.drives + b.ft_sensors;
  t.time_ns +=
      static_cast<std::uint64_t>(nodes) * bits_ns(classic_frame_bits(kHeartbeatPayload).nominal, b.nominal_bit_rate);
  t.frames += nodes;
  return t;
}

// Whether a bus's worst-case cycle traffic fits `cycle_us` with `margin_permille` of it kept free.
constexpr bool fits_cycle(const BusSpec& b, std::uint32_t cycle_us, std::uint32_t margin_permille) {
  return cycle_traffic(b).time_ns * 1000u <= std::uint64_t{cycle_us} * 1000u * (1000u - margin_permille);
}

}  // namespace cograsp::hal::can
