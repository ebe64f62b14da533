#include "planner_host/planner/freed_memory.hpp"

#include <malloc.h>

namespace cograsp::planner {

void keep_freed_memory() {
  // Blocks up to 64 MB come from the heap, and the heap's top is returned only beyond 512 MB.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
}

}  // namespace cograsp::planner
