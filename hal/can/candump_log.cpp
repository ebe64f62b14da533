#include "hal/can/candump_log.hpp"

#include <time.h>

namespace cograsp::hal::can {
namespace {

std::uint64_t wall_clock_ns() {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return static_cast<std::uint64_t>(t.tv_sec) * 1000000000ull + static_cast<std::uint64_t>(t.tv_nsec);
}

}  // namespace

std::string candump_line(const Frame& f, const std::string& interface, std::uint64_t time_ns) {
  char head[64];
  std::snprintf(head, sizeof head, "(%llu.%06llu) ", static_cast<unsigned long long>(time_ns / 1000000000ull),
                static_cast<unsigned long long>(time_ns % 1000000000ull / 1000));
  std::string line = head;
  line.append(interface);
  char id[16];
  std::snprintf(id, sizeof id, " %03X#", f.id);
  line.append(id);
  if (f.fd) line.append("#1");  // flags: bit-rate switch
  static const char* digits = "0123456789ABCDEF";
  for (int k = 0; k < f.length; ++k) line.push_back(digits[f.data[k] >> 4]), line.push_back(digits[f.data[k] & 15]);
  return line;
}

void LoggedBus::write(const Frame& f, std::uint64_t time_ns) {
  if (f.error || !log_) return;  // error frames are the controller's news, not traffic to replay
  std::fprintf(log_, "%s\n", candump_line(f, interface_, time_ns).c_str());
  ++frames_;
}

bool LoggedBus::send(const Frame& f) {
  const bool sent = inner_->send(f);
  if (sent) write(f, wall_clock_ns());
  return sent;
}

bool LoggedBus::receive(Frame& f) {
  if (!inner_->receive(f)) return false;
  write(f, f.time_ns ? f.time_ns : wall_clock_ns());
  return true;
}

}  // namespace cograsp::hal::can
