// Negative control for tests/firmware/check_symbols.cmake: floating point, the heap and exceptions'
// helpers all referenced. Never linked into anything; the checker must reject this object.
#include <cstdlib>

double canary_scale(double x, int n) {
  return x * n;
}
float canary_scale_f(float x, int n) {
  return x / static_cast<float>(n);
}
void* canary_alloc(std::size_t n) {
  return std::malloc(n);
}
