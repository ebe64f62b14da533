// Writing text into a caller's buffer without printf (which would pull in newlib's heap-using
// stdio): each returns the position after what it wrote. The caller sizes the buffer.
#pragma once

#include <cstdint>

namespace cograsp::app::text {

constexpr char* put(char* at, const char* s) {
  while (*s) *at++ = *s++;
  return at;
}

constexpr char* put_decimal(char* at, std::uint32_t v) {
  char digits[10] = {};
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  while (n > 0) *at++ = digits[--n];
  return at;
}

constexpr char* put_hex(char* at, std::uint32_t v) {
  constexpr char hex[] = "0123456789abcdef";
  for (int shift = 28; shift >= 0; shift -= 4) *at++ = hex[(v >> shift) & 0xFu];
  return at;
}

}  // namespace cograsp::app::text
