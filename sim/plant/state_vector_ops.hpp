// The serial N_Vector operations ARKODE spends its own time in, written as plain loops over
// contiguous doubles that the compiler vectorises (Debian's SUNDIALS does one element at a time,
// and its linear combination of a step's stages falls back to one linear sum per stage).
#pragma once

#include <nvector/nvector_serial.h>

namespace cograsp::sim {

// Replaces y's linear sum, scaling, constant, linear combination and weighted RMS norm; vectors cloned from y
// afterwards (ARKODE's work vectors) inherit them.
void use_plain_vector_ops(N_Vector y);

}  // namespace cograsp::sim
