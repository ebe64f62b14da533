// Numbers as text in the files the tools exchange (trajectory.csv): written in the shortest form
// that reads back to the same double, read strictly (the whole cell, finite), with the number of
// significant digits written, so that a reader knows the rounding it inherits.
#pragma once

#include <string>
#include <string_view>

namespace cograsp::io {

// The shortest decimal text that parses back to exactly x (std::to_chars).
std::string shortest_text(double x);

struct ParsedNumber {
  double value = 0;
  int digits = 0;  // significant digits written
};

// A writer that keeps every bit writes most numbers with 16 or 17 significant digits; a column whose
// texts are all shorter was rounded to its longest text's digits.
inline constexpr int kFullPrecisionDigits = 16;

// Parses the whole of `text` as a finite decimal number; false for anything else ("1.5abc", "nan",
// "inf", hex, an empty cell).
bool parse_number(std::string_view text, ParsedNumber& out);

}  // namespace cograsp::io
