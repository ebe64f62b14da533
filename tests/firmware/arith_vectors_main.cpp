// Runs the arithmetic test vectors and prints one line per operation: on the host to stdout, in
// the Cortex-M image through semihosting. tests/firmware/compare_vectors.cmake compares the two.
#include "tests/firmware/arith_vectors.hpp"
#include "tests/firmware/table_vectors.hpp"

#if defined(__arm__)
#include "firmware/targets/mps2/semihosting.hpp"
static void write_line(const char* line) {
  cograsp::target::semihost_write(line);
}
#else
#include <cstdio>
static void write_line(const char* line) {
  std::fputs(line, stdout);
}
#endif

extern "C" int app_main() {
  auto sink = [](const char* line) { write_line(line); };
  cograsp::test::run_arith_vectors(sink, 20000);
  cograsp::test::run_table_vectors(sink);
  return 0;
}

#if !defined(__arm__)
int main() {
  return app_main();
}
#endif
