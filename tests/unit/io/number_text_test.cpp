// Numbers as cograsp reads and writes them: whole finite decimals in, shortest round-trip text out.
#include <gtest/gtest.h>

#include <limits>

#include "planner_host/io/number_text.hpp"

namespace cograsp::io {
namespace {

TEST(NumberText, ReadsWholeFiniteDecimalsOnly) {
  ParsedNumber x;
  for (const char* good : {"0", "-1.5", "+2", "1e-300", "1e-320", "1.7976931348623157e308", "6.02e23"})
    EXPECT_TRUE(parse_number(good, x)) << good;
  EXPECT_TRUE(parse_number("1e-320", x));
  EXPECT_GT(x.value, 0.0) << "a subnormal is read as itself";
  for (const char* bad : {"", "1.5abc", "abc", "0x1p3", "nan", "inf", "-inf", "1e400", "-1e400", "1,5", " 1"})
    EXPECT_FALSE(parse_number(bad, x)) << bad;
}

TEST(NumberText, WritesTheShortestRoundTripAndNoSubnormal) {
  ParsedNumber x;
  for (const double v : {0.1, 1.0 / 3, -2.5e-7, 123456789.123, std::numeric_limits<double>::min()}) {
    ASSERT_TRUE(parse_number(shortest_text(v), x)) << shortest_text(v);
    EXPECT_EQ(x.value, v) << shortest_text(v);
  }
  EXPECT_EQ(shortest_text(4.9e-324), "0");
  EXPECT_EQ(shortest_text(-1e-310), "-0");
}

}  // namespace
}  // namespace cograsp::io
