#include "planner_host/io/number_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace cograsp::io {

std::string shortest_text(double x) {
  // Subnormals are rounding noise here, and not every reader takes them (from_chars reports them
  // out of range): written as a signed zero.
  if (x != 0 && std::abs(x) < std::numeric_limits<double>::min()) x = std::copysign(0.0, x);
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

bool parse_number(std::string_view text, ParsedNumber& out) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;  // from_chars takes no plus sign
  double v = 0;
  const auto r = std::from_chars(begin, end, v, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range && r.ptr == end) {
    // Out of range is either beyond the largest double (refused) or below the smallest normal one
    // (a subnormal or zero, taken as strtod rounds it).
    const std::string copy(begin, end);
    v = std::strtod(copy.c_str(), nullptr);
    if (!(std::abs(v) < 1)) return false;
  } else if (r.ec != std::errc() || r.ptr != end) {
    return false;
  }
  if (!std::isfinite(v)) return false;
  // The exponent of the last digit written: digits after the point, less a written exponent.
  int digits = 0;
  bool leading = true;
  for (const char* p = begin; p != end && *p != 'e' && *p != 'E'; ++p)
    if (*p >= '0' && *p <= '9') {
      leading = leading && *p == '0';
      digits += leading ? 0 : 1;
    }
  out.value = v;
  out.digits = digits;
  return true;
}

}  // namespace cograsp::io
