// libFuzzer: arbitrary frames into the CANopen decoders, an SDO server and SDO clients in every
// phase of a transfer. Whatever arrives, nothing may crash, read out of bounds or loop, and a
// client ends busy, done or with a defined error (the sanitizers and the assertions below check).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "hal/can/cia402.hpp"
#include "hal/can/pdo.hpp"
#include "hal/can/sdo.hpp"

namespace {

using namespace cograsp::hal::can;

class SmallDictionary final : public sdo::ObjectDictionary {
 public:
  virtual ~SmallDictionary() = default;
  std::uint8_t store[sdo::kMaxData] = {};
  std::size_t size = 4;
  std::uint32_t read(std::uint16_t index, std::uint8_t, std::uint8_t* data, std::size_t& n) override {
    if (index != 0x2000) return sdo::abort_code::no_object;
    std::memcpy(data, store, size);
    n = size;
    return 0;
  }
  std::uint32_t write(std::uint16_t index, std::uint8_t, const std::uint8_t* data, std::size_t n) override {
    if (index != 0x2000 || n > sdo::kMaxData) return sdo::abort_code::no_object;
    std::memcpy(store, data, n);
    size = n;
    return 0;
  }
};

Frame frame_from(const std::uint8_t* p, std::size_t n) {
  Frame f;
  f.id = 0x580 + (p[0] & 0x7F);
  if (p[1] & 0x80) f.id = (static_cast<std::uint32_t>(p[1] & 0x07) << 8) | p[0];  // any identifier now and then
  f.length = static_cast<std::uint8_t>(p[2] % 65);
  f.fd = p[3] & 1, f.error = (p[3] & 6) == 6;
  for (std::size_t i = 0; i < 64 && 4 + i < n; ++i) f.data[i] = p[4 + i];
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static SmallDictionary od;
  static sdo::Server server(5, od);
  sdo::Client clients[4];
  Frame out;
  const std::uint8_t bytes[20] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20};
  clients[0].start_download(5, 0x2000, 0, bytes, 3, 8, out);
  clients[1].start_download(5, 0x2000, 0, bytes, 20, 8, out);
  clients[2].start_upload(5, 0x2000, 0, 8, out);
  clients[3].start_upload(5, 0x2000, 1, 8, out);
  for (std::size_t at = 0; at + 4 <= size; at += 12) {
    const Frame f = frame_from(data + at, size - at);
    bool send = false;
    for (auto& c : clients) {
      c.on_frame(f, out, send);
      c.tick();
    }
    Frame request = f;
    request.id = sdo::kRequestBase + 5;
    server.on_request(request, out);
    DriveCommandPdo cmd;
    DriveFeedbackPdo fb;
    Emergency e;
    NmtState s;
    decode_rpdo(f, 5, cmd);
    decode_tpdo_fd(f, 5, fb);
    decode_tpdo1(f, 5, fb);
    decode_tpdo2(f, 5, fb);
    decode_emcy(f, 5, e);
    decode_heartbeat(f, 5, s);
    const auto state = cia402::decode_statusword(load_u16le(f.data));
    (void)cia402::drive_transition(state, load_u16le(f.data + 2), load_u16le(f.data + 4));
  }
  for (auto& c : clients) {
    for (int i = 0; i < 10; ++i) c.tick();  // no transfer outlives its timeout
    if (c.status() == sdo::Status::busy) std::abort();
    if (c.size() > sdo::kMaxData) std::abort();
  }
  return 0;
}
