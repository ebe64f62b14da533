// The table linked into a controller image: table.cpp (`cograsp table compile`) defines these.
#pragma once

#include <cstddef>
#include <cstdint>

namespace cograsp::tables {

extern const std::uint8_t kLinkedTable[];
extern const std::size_t kLinkedTableSize;

}  // namespace cograsp::tables
