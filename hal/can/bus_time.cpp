#include "hal/can/bus_time.hpp"

#include <algorithm>

namespace cograsp::hal::can {

int fd_padded_length(int n) {
  constexpr int lengths[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
  for (int l : lengths)
    if (n <= l) return l;
  return -1;  // more than a CAN FD frame holds
}

FrameBits classic_frame_bits(int n) {
  const int exposed = 34 + 8 * n;
  return {exposed + 13 + (exposed - 1) / 4, 0};
}

FrameBits fd_frame_bits(int n) {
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

namespace {

double frame_time(const Bus& bus, int payload) {
  if (bus.kind == BusKind::classic) return classic_frame_bits(payload).nominal / bus.nominal_bit_rate;
  const FrameBits b = fd_frame_bits(payload);
  return b.nominal / bus.nominal_bit_rate + b.data / bus.data_bit_rate;
}

}  // namespace

BusBudget bus_budget(const std::vector<Bus>& buses, double cycle_s, double margin) {
  BusBudget budget;
  budget.cycle_s = cycle_s, budget.margin = margin, budget.fits = true;
  double longest = 0;
  for (const Bus& bus : buses) {
    BusLoad load;
    load.name = bus.name;
    // SYNC and heartbeats are classic frames (no bit-rate switch) on either kind of bus.
    const double sync = classic_frame_bits(kSyncPayload).nominal / bus.nominal_bit_rate;
    const double heartbeat = classic_frame_bits(kHeartbeatPayload).nominal / bus.nominal_bit_rate;
    load.time_s = sync, load.frames = 1;
    auto add = [&](const CyclicFrames& f, int devices) {
      for (int i = 0; i < f.count; ++i) load.time_s += devices * frame_time(bus, f.payload[i]);
      load.frames += devices * f.count;
    };
    add(drive_frames(bus.kind), bus.drives);
    add(ft_sensor_frames(bus.kind), bus.ft_sensors);
    load.time_s += (bus.drives + bus.ft_sensors) * heartbeat;
    load.frames += bus.drives + bus.ft_sensors;
    load.utilisation = load.time_s / cycle_s;
    load.fits = load.time_s <= (1 - margin) * cycle_s;
    budget.fits = budget.fits && load.fits;
    longest = std::max(longest, load.time_s);
    budget.buses.push_back(load);
  }
  budget.shortest_cycle_s = longest / (1 - margin);
  return budget;
}

}  // namespace cograsp::hal::can
