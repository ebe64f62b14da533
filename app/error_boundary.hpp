// Where every command's errors end: what a library throws is turned into the documented exit code
// and one line on stderr, never an abort. Bad input (a file, a value, a size that cannot be met)
// exits 2; an error that is not the user's doing says so and exits 70 (EX_SOFTWARE).
#pragma once

#include <functional>

namespace cograsp::cli {

inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInternal = 70;

// Runs a command, mapping the exceptions that escape it.
int run_guarded(const std::function<int()>& command);

}  // namespace cograsp::cli
