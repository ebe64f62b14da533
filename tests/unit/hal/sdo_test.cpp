// SDO transfers between the client and the server in-process, expedited and segmented in both
// directions, and every way a transfer can go wrong ending in a defined status, never a hang.
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <vector>

#include "hal/can/sdo.hpp"

namespace cograsp::hal::can::sdo {
namespace {

class MapDictionary final : public ObjectDictionary {
 public:
  virtual ~MapDictionary() = default;
  std::map<std::uint32_t, std::vector<std::uint8_t>> objects;
  std::uint32_t read(std::uint16_t index, std::uint8_t sub, std::uint8_t* data, std::size_t& size) override {
    const auto it = objects.find(key(index, sub));
    if (it == objects.end()) return abort_code::no_object;
    size = it->second.size();
    std::memcpy(data, it->second.data(), size);
    return 0;
  }
  std::uint32_t write(std::uint16_t index, std::uint8_t sub, const std::uint8_t* data, std::size_t size) override {
    if (index == 0x6FFF) return abort_code::no_object;
    objects[key(index, sub)] = std::vector<std::uint8_t>(data, data + size);
    return 0;
  }
  static std::uint32_t key(std::uint16_t index, std::uint8_t sub) { return (std::uint32_t{index} << 8) | sub; }
};

// Client and server exchange frames until the transfer ends (at most 40 round trips).
Status run(Client& c, Server& s, Frame request) {
  for (int i = 0; i < 40 && c.status() == Status::busy; ++i) {
    Frame response, next;
    bool send = false;
    if (!s.on_request(request, response)) break;
    c.on_frame(response, next, send);
    c.tick();
    if (!send) break;
    request = next;
  }
  return c.status();
}

TEST(Sdo, ExpeditedAndSegmentedDownloadsAndUploadsRoundTrip) {
  MapDictionary od;
  Server server(5, od);
  for (std::size_t n : {1u, 2u, 3u, 4u, 5u, 7u, 8u, 13u, 14u, 15u, 63u, 64u}) {
    std::vector<std::uint8_t> bytes(n);
    for (std::size_t i = 0; i < n; ++i) bytes[i] = static_cast<std::uint8_t>(17 * i + n);
    Client c;
    Frame req;
    ASSERT_TRUE(c.start_download(5, 0x2000, static_cast<std::uint8_t>(n), bytes.data(), n, 10, req));
    ASSERT_EQ(run(c, server, req), Status::done) << n << " bytes down, abort 0x" << std::hex << c.abort_code();
    EXPECT_EQ(od.objects[MapDictionary::key(0x2000, static_cast<std::uint8_t>(n))], bytes) << n;

    Client u;
    ASSERT_TRUE(u.start_upload(5, 0x2000, static_cast<std::uint8_t>(n), 10, req));
    ASSERT_EQ(run(u, server, req), Status::done) << n << " bytes up";
    ASSERT_EQ(u.size(), n);
    EXPECT_EQ(std::vector<std::uint8_t>(u.data(), u.data() + n), bytes) << n;
  }
}

TEST(Sdo, TheServersAbortReachesTheClientWithItsCode) {
  MapDictionary od;
  Server server(5, od);
  Client c;
  Frame req;
  ASSERT_TRUE(c.start_upload(5, 0x1234, 0, 10, req));
  EXPECT_EQ(run(c, server, req), Status::aborted_by_server);
  EXPECT_EQ(c.abort_code(), abort_code::no_object);
  const std::uint8_t v[2] = {1, 2};
  ASSERT_TRUE(c.start_download(5, 0x6FFF, 0, v, 2, 10, req));
  EXPECT_EQ(run(c, server, req), Status::aborted_by_server);
}

TEST(Sdo, ASilentServerTimesOutAndOneStartIsOneTransfer) {
  Client c;
  Frame req;
  const std::uint8_t v[4] = {1, 2, 3, 4};
  ASSERT_TRUE(c.start_download(9, 0x6060, 0, v, 1, 3, req));
  EXPECT_FALSE(c.start_upload(9, 0x6061, 0, 3, req));  // busy
  for (int i = 0; i < 3; ++i) c.tick();
  EXPECT_EQ(c.status(), Status::busy);
  c.tick();
  EXPECT_EQ(c.status(), Status::timed_out);
  EXPECT_EQ(c.abort_code(), abort_code::timeout);
  EXPECT_TRUE(c.start_upload(9, 0x6061, 0, 3, req));  // a new one may start
}

TEST(Sdo, MalformedRepliesEndTheTransferWithAProtocolError) {
  const std::uint8_t v[10] = {};
  auto started = [&](Client& c, std::size_t n) {
    Frame req;
    ASSERT_TRUE(c.start_download(3, 0x2001, 1, v, n, 10, req));
  };
  Frame out;
  bool send = false;
  {  // wrong DLC
    Client c;
    started(c, 2);
    Frame f;
    f.id = kResponseBase + 3, f.length = 5;
    EXPECT_TRUE(c.on_frame(f, out, send));
    EXPECT_EQ(c.status(), Status::protocol_error);
  }
  {  // a response for another object
    Client c;
    started(c, 2);
    Frame f;
    f.id = kResponseBase + 3, f.length = 8, f.data[0] = 0x60, f.data[1] = 0x02, f.data[2] = 0x20, f.data[3] = 1;
    EXPECT_TRUE(c.on_frame(f, out, send));
    EXPECT_EQ(c.status(), Status::protocol_error);
    EXPECT_TRUE(send);
    EXPECT_EQ(out.data[0], 0x80);  // the client aborts toward the server
  }
  {  // a segment acknowledged with the wrong toggle
    Client c;
    started(c, 10);
    Frame ok;
    ok.id = kResponseBase + 3, ok.length = 8, ok.data[0] = 0x60, ok.data[1] = 0x01, ok.data[2] = 0x20, ok.data[3] = 1;
    EXPECT_TRUE(c.on_frame(ok, out, send));
    ASSERT_TRUE(send);
    Frame ack;
    ack.id = kResponseBase + 3, ack.length = 8, ack.data[0] = 0x30;  // toggle 1, expected 0
    EXPECT_TRUE(c.on_frame(ack, out, send));
    EXPECT_EQ(c.status(), Status::protocol_error);
    EXPECT_EQ(c.abort_code(), abort_code::toggle_bit);
  }
  {  // frames of other nodes, FD frames and error frames are not this transfer's
    Client c;
    started(c, 2);
    Frame f;
    f.id = kResponseBase + 4, f.length = 8;
    EXPECT_FALSE(c.on_frame(f, out, send));
    f.id = kResponseBase + 3, f.fd = true;
    EXPECT_FALSE(c.on_frame(f, out, send));
    EXPECT_EQ(c.status(), Status::busy);
  }
}

TEST(Sdo, AnUploadAnnouncingMoreThanItHoldsIsRefused) {
  // Found by the fuzzer: the refused upload kept the size the reply announced.
  Client c;
  Frame req, out;
  ASSERT_TRUE(c.start_upload(3, 0x2001, 0, 10, req));
  Frame f;
  f.id = kResponseBase + 3, f.length = 8, f.data[0] = 0x41, f.data[1] = 0x01, f.data[2] = 0x20;
  store_u32le(1000, f.data + 4);
  bool send = false;
  EXPECT_TRUE(c.on_frame(f, out, send));
  EXPECT_EQ(c.status(), Status::protocol_error);
  EXPECT_EQ(c.abort_code(), abort_code::length_mismatch);
  EXPECT_EQ(c.size(), 0u);
  EXPECT_TRUE(send);  // and the server is told
}

TEST(Sdo, TheServerAbortsWhatItCannotFollow) {
  MapDictionary od;
  Server s(2, od);
  Frame f, out;
  f.id = kRequestBase + 2, f.length = 8, f.data[0] = 0x00;  // a download segment without a transfer
  ASSERT_TRUE(s.on_request(f, out));
  EXPECT_EQ(out.data[0], 0x80);
  EXPECT_EQ(load_u32le(out.data + 4), abort_code::bad_command);
  f.length = 3;  // wrong DLC
  ASSERT_TRUE(s.on_request(f, out));
  EXPECT_EQ(out.data[0], 0x80);
  f.length = 8, f.data[0] = 0xE0;  // no such command
  ASSERT_TRUE(s.on_request(f, out));
  EXPECT_EQ(out.data[0], 0x80);
  f.data[0] = 0x21, store_u32le(1000, f.data + 4);  // a segmented download larger than it holds
  ASSERT_TRUE(s.on_request(f, out));
  EXPECT_EQ(load_u32le(out.data + 4), abort_code::length_mismatch);
}

}  // namespace
}  // namespace cograsp::hal::can::sdo
