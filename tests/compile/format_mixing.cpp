// Compiled by tests/compile/CMakeLists.txt once as is (must compile) and once per MIX variant
// (each must be rejected): formats never mix implicitly, and a product is not a Fixed until narrowed.
#include "firmware/num/fixed.hpp"

using cograsp::num::Fixed;
using cograsp::num::narrow;

int main() {
  const Fixed<20> a{1 << 20};
  const Fixed<24> b{1 << 24};
#if MIX == 1
  const Fixed<20> c = a + b;  // two formats in one sum
#elif MIX == 2
  const Fixed<20> c = a * a;  // a wide product stored without narrowing
#elif MIX == 3
  const Fixed<20> c = 2.5;  // a floating-point value
#else
  const Fixed<20> c = a + narrow<Fixed<20> >(b) + narrow<Fixed<20> >(a * a);
#endif
  return c.raw == 3 << 20 ? 0 : 1;
}
