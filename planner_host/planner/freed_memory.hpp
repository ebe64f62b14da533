// The host programs (the CLI, the Python module, the planner's benchmark) keep the memory they
// free. The refinement's LP solver (CLP) allocates and frees tens of megabytes at every step; by
// default glibc returns them to the kernel each time, and the next step takes the page faults
// again: 40 % of the refinement's time on the paper grid (docs/planner.md).
#pragma once

namespace cograsp::planner {

// Call once, before planning. Peak memory is unchanged; freed memory stays with the process.
void keep_freed_memory();

}  // namespace cograsp::planner
