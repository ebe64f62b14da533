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
#include <string>
#include <vector>

#include "hal/can/frame_layout.hpp"

namespace cograsp::hal::can {

// The smallest CAN FD data length (0…8, 12, 16, 20, 24, 32, 48, 64) that holds n bytes.
int fd_padded_length(int n);

struct FrameBits {
  int nominal;  // bits at the nominal (arbitration) bit rate
  int data;     // bits at the data bit rate (CAN FD with bit-rate switch; 0 for classic CAN)
};

FrameBits classic_frame_bits(int payload_bytes);
FrameBits fd_frame_bits(int payload_bytes);

struct Bus {
  std::string name;
  BusKind kind = BusKind::classic;
  double nominal_bit_rate = 1e6;  // bit/s
  double data_bit_rate = 1e6;     // bit/s (CAN FD data phase)
  int drives = 0;
  int ft_sensors = 0;
};

struct BusLoad {
  std::string name;
  int frames = 0;          // per cycle, heartbeats included
  double time_s = 0;       // worst-case bus time per cycle
  double utilisation = 0;  // of the cycle
  bool fits = false;       // time_s <= (1 - margin) * cycle
};

struct BusBudget {
  double cycle_s = 0, margin = 0;
  std::vector<BusLoad> buses;
  bool fits = false;            // every bus fits
  double shortest_cycle_s = 0;  // the shortest cycle at which every bus fits with the margin
};

// Per cycle on each bus: one SYNC, every device's cyclic frames, and a heartbeat of every node (they
// are not synchronised with the cycle, so a worst-case cycle meets all of them).
BusBudget bus_budget(const std::vector<Bus>& buses, double cycle_s, double margin);

}  // namespace cograsp::hal::can
