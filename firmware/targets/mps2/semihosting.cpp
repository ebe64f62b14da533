#include "firmware/targets/mps2/semihosting.hpp"

namespace cograsp::target {
namespace {

constexpr int kSysWrite0 = 0x04;
constexpr int kSysExit = 0x18;
constexpr int kApplicationExit = 0x20026;  // ADP_Stopped_ApplicationExit
constexpr int kRunTimeErrorUnknown = 0x20023;

int semihost_call(int op, const void* arg) {
  register int r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void semihost_write(const char* text) {
  semihost_call(kSysWrite0, text);
}

void semihost_exit(int code) {
  // On AArch32 the exit reason is passed directly; qemu maps ApplicationExit to status 0, others to 1.
  semihost_call(kSysExit, reinterpret_cast<const void*>(code == 0 ? kApplicationExit : kRunTimeErrorUnknown));
  for (;;) {
  }
}

}  // namespace cograsp::target
