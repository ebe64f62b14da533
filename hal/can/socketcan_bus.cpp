#include "hal/can/socketcan_bus.hpp"

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace cograsp::hal::can {
namespace {

[[noreturn]] void fail(const std::string& interface, const char* what) {
  throw std::runtime_error("SocketCAN " + interface + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

SocketCanBus::SocketCanBus(const std::string& interface, bool fd) : interface_(interface), fd_(fd) {
  socket_ = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (socket_ < 0) fail(interface, "cannot open a raw CAN socket (is can-raw loaded?)");
  const int on = 1;
  if (fd && ::setsockopt(socket_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) != 0) {
    ::close(socket_);
    fail(interface, "CAN FD frames not supported");
  }
  const can_err_mask_t errors = CAN_ERR_MASK;
  ::setsockopt(socket_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors);
  ::setsockopt(socket_, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on);
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, interface.c_str(), IFNAMSIZ - 1);
  if (::ioctl(socket_, SIOCGIFINDEX, &ifr) != 0) {
    ::close(socket_);
    fail(interface, "no such interface");
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(socket_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(socket_);
    fail(interface, "cannot bind");
  }
  ::fcntl(socket_, F_SETFL, ::fcntl(socket_, F_GETFL) | O_NONBLOCK);
}

SocketCanBus::~SocketCanBus() {
  if (socket_ >= 0) ::close(socket_);
}

bool SocketCanBus::send(const Frame& f) {
  if (f.fd) {
    if (!fd_ || f.length > CANFD_MAX_DLEN) return false;
    canfd_frame c{};
    c.can_id = f.id & CAN_SFF_MASK;
    c.len = f.length;
    c.flags = CANFD_BRS;
    std::memcpy(c.data, f.data, f.length);
    return ::write(socket_, &c, sizeof c) == static_cast<ssize_t>(sizeof c);
  }
  if (f.length > CAN_MAX_DLEN) return false;
  can_frame c{};
  c.can_id = f.id & CAN_SFF_MASK;
  c.len = f.length;
  std::memcpy(c.data, f.data, f.length);
  return ::write(socket_, &c, sizeof c) == static_cast<ssize_t>(sizeof c);
}

bool SocketCanBus::receive(Frame& f) {
  canfd_frame c{};
  iovec iov{&c, sizeof c};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timeval))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = ::recvmsg(socket_, &msg, 0);
  if (n != static_cast<ssize_t>(CAN_MTU) && n != static_cast<ssize_t>(CANFD_MTU)) return false;
  f = Frame{};
  f.fd = n == static_cast<ssize_t>(CANFD_MTU);
  f.error = (c.can_id & CAN_ERR_FLAG) != 0;
  f.id = c.can_id & (c.can_id & CAN_EFF_FLAG ? CAN_EFF_MASK : CAN_SFF_MASK);
  if (c.can_id & CAN_EFF_FLAG) f.id |= 0x80000000u;  // an extended identifier: never one of ours
  f.length = c.len > 64 ? 64 : c.len;
  std::memcpy(f.data, c.data, f.length);
  for (cmsghdr* h = CMSG_FIRSTHDR(&msg); h; h = CMSG_NXTHDR(&msg, h))
    if (h->cmsg_level == SOL_SOCKET && h->cmsg_type == SO_TIMESTAMP) {
      timeval tv{};
      std::memcpy(&tv, CMSG_DATA(h), sizeof tv);
      f.time_ns =
          static_cast<std::uint64_t>(tv.tv_sec) * 1000000000ull + static_cast<std::uint64_t>(tv.tv_usec) * 1000u;
    }
  return true;
}

}  // namespace cograsp::hal::can
