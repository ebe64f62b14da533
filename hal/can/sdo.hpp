// CANopen SDO (CiA 301): the client the master configures drives with, and the server of the
// simulated drive node. Expedited transfers (up to 4 bytes in the initiate frame) and segmented
// ones (7 bytes per segment, toggle bit), both directions; aborts with their codes. The client is
// non-blocking: it is fed received frames and ticked once per cycle, and gives up after a timeout
// in cycles, so a drive that answers late or never cannot hang the master.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/can/frame.hpp"

namespace cograsp::hal::can::sdo {

inline constexpr std::uint32_t kRequestBase = 0x600;   // client → server, + node id
inline constexpr std::uint32_t kResponseBase = 0x580;  // server → client, + node id
inline constexpr std::size_t kMaxData = 64;            // largest object this client moves

// Abort codes used here (CiA 301; every code with its name: sdo_abort.hpp).
namespace abort_code {
inline constexpr std::uint32_t toggle_bit = 0x05030000;
inline constexpr std::uint32_t timeout = 0x05040000;
inline constexpr std::uint32_t bad_command = 0x05040001;
inline constexpr std::uint32_t unsupported_access = 0x06010000;
inline constexpr std::uint32_t write_only = 0x06010001;
inline constexpr std::uint32_t read_only = 0x06010002;
inline constexpr std::uint32_t no_object = 0x06020000;
inline constexpr std::uint32_t not_mappable = 0x06040041;
inline constexpr std::uint32_t pdo_too_long = 0x06040042;
inline constexpr std::uint32_t length_mismatch = 0x06070010;
inline constexpr std::uint32_t length_too_high = 0x06070012;
inline constexpr std::uint32_t length_too_low = 0x06070013;
inline constexpr std::uint32_t no_subindex = 0x06090011;
inline constexpr std::uint32_t invalid_value = 0x06090030;
inline constexpr std::uint32_t value_too_high = 0x06090031;
inline constexpr std::uint32_t general = 0x08000000;
}  // namespace abort_code

enum class Status : std::uint8_t { idle, busy, done, aborted_by_server, timed_out, protocol_error };

class Client {
 public:
  // Starts writing `size` bytes to index:subindex of `node` (expedited up to 4 bytes); the first
  // request is in `out`. False (nothing started) while a transfer is running or size is too large.
  bool start_download(std::uint8_t node, std::uint16_t index, std::uint8_t subindex, const std::uint8_t* data,
                      std::size_t size, std::uint32_t timeout_cycles, Frame& out);
  bool start_upload(std::uint8_t node, std::uint16_t index, std::uint8_t subindex, std::uint32_t timeout_cycles,
                    Frame& out);
  // A received frame; true when it was this transfer's response, with the next request (if any) in
  // `out` and `send` set.
  bool on_frame(const Frame& in, Frame& out, bool& send);
  // Once per cycle: counts toward the timeout.
  void tick();

  Status status() const { return status_; }
  std::uint32_t abort_code() const { return abort_code_; }  // the server's, or the reason here
  const std::uint8_t* data() const { return data_; }        // what an upload received
  std::size_t size() const { return size_; }

 private:
  void fail(Status s, std::uint32_t code);
  void next_download_segment(Frame& out);
  enum class Phase : std::uint8_t { none, initiate_download, download_segments, initiate_upload, upload_segments };
  Phase phase_ = Phase::none;
  Status status_ = Status::idle;
  std::uint8_t node_ = 0, subindex_ = 0;
  std::uint16_t index_ = 0;
  std::uint8_t data_[kMaxData] = {};
  std::size_t size_ = 0, done_ = 0;
  bool toggle_ = false;
  std::uint32_t cycles_ = 0, timeout_ = 0, abort_code_ = 0;
};

// The object dictionary a server answers from: reads and writes by index and subindex; they return
// 0 or an abort code.
class ObjectDictionary {
 public:
  virtual std::uint32_t read(std::uint16_t index, std::uint8_t subindex, std::uint8_t* data, std::size_t& size) = 0;
  virtual std::uint32_t write(std::uint16_t index, std::uint8_t subindex, const std::uint8_t* data,
                              std::size_t size) = 0;

 protected:
  ~ObjectDictionary() = default;
};

class Server {
 public:
  Server(std::uint8_t node, ObjectDictionary& od) : node_(node), od_(&od) {}
  // A frame addressed to this server's request COB-ID: the response in `out` (true when there is one).
  bool on_request(const Frame& in, Frame& out);

 private:
  std::uint8_t node_;
  ObjectDictionary* od_;
  std::uint16_t index_ = 0;
  std::uint8_t subindex_ = 0;
  std::uint8_t buffer_[kMaxData] = {};
  std::size_t size_ = 0, done_ = 0;
  bool toggle_ = false, downloading_ = false, uploading_ = false;
};

}  // namespace cograsp::hal::can::sdo
