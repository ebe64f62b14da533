// Writes the fuzzer's seed corpus: small valid tables of every shape (1 or 2 robots, with and
// without contact signals, 0 or 1 extra orders, knots evenly or unevenly apart) from the closed-form plan signals. With
// --cpp FILE it writes the two-robot table of the firmware test vectors as table.cpp source instead
// (tests/firmware/vector_table.cpp, checked to be current by the test suite).
#include <cstdio>
#include <fstream>
#include <string>

#include "tables/compiler/table_builder.hpp"
#include "tables/compiler/table_compiler.hpp"
#include "tests/support/synthetic_plan.hpp"

int main(int argc, char** argv) {
  using namespace cograsp;
  if (argc == 3 && std::string(argv[1]) == "--cpp") {
    tables::PlanSignals s = test::synthetic_signals(2, true, 0.1024);
    const tables::TableLayout l = tables::uniform_layout(s.plan_samples, 32, 1);
    s.extend_at_rest(std::size_t{l.knots.back()} + 1);
    const auto t = tables::build_table(s, l, {0x1234, 0x5678});
    std::ofstream(argv[2]) << tables::table_source(t, "closed-form signals by tests/fuzz/table_seeds.cpp --cpp");
    return 0;
  }
  if (argc != 2) {
    std::fprintf(stderr, "usage: table_seeds DIR | table_seeds --cpp FILE\n");
    return 2;
  }
  int n = 0;
  for (int robots : {1, 2})
    for (bool contact : {false, true})
      for (int extra : {0, 1})
        for (bool irregular : {false, true}) {
          tables::PlanSignals s = test::synthetic_signals(robots, contact, 0.1024);
          // Knots 64 samples apart, or 1..64 in no order (sample 256 either way).
          const tables::TableLayout l =
              irregular ? test::irregular_layout(extra) : tables::uniform_layout(s.plan_samples, 64, extra);
          s.extend_at_rest(std::size_t{l.knots.back()} + 1);
          const auto t = tables::build_table(s, l, {0x1234, 0x5678});
          std::ofstream(std::string(argv[1]) + "/seed" + std::to_string(n++) + ".bin", std::ios::binary)
              .write(reinterpret_cast<const char*>(t.data()), static_cast<std::streamsize>(t.size()));
        }
  return 0;
}
