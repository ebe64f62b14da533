// ARM semihosting: output and exit through the debugger (here: qemu -semihosting). Test images only.
#pragma once

namespace cograsp::target {

void semihost_write(const char* text);
[[noreturn]] void semihost_exit(int code);

}  // namespace cograsp::target
