// Reset and fault handling for the MPS2 boards that qemu emulates (AN500: Cortex-M7, AN386:
// Cortex-M4): copy .data, clear .bss, run constructors, call app_main, report its result by semihosting.
#include <cstdint>

#include "firmware/targets/mps2/semihosting.hpp"

extern "C" {
extern std::uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end, __stack_top;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int app_main();  // the image's program (C++ forbids calling main)
void reset_handler();
void fault_handler();
}

namespace {

void enable_fpu() {
#if defined(__ARM_FP)
  // Full access to CP10 and CP11 (the FPU) before any floating-point instruction could run.
  volatile std::uint32_t& cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  cpacr = cpacr | (0xFu << 20);
  asm volatile("dsb\n isb" ::: "memory");
#endif
}

}  // namespace

extern "C" void reset_handler() {
  enable_fpu();
  const std::uint32_t* src = &__data_load;
  for (std::uint32_t* dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0;
  for (auto* ctor = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();
  cograsp::target::semihost_exit(app_main());
}

extern "C" void fault_handler() {
  cograsp::target::semihost_write("fault: hard fault or unexpected exception\n");
  cograsp::target::semihost_exit(1);
}

// Initial stack pointer, reset, then NMI, HardFault, MemManage, BusFault, UsageFault.
__attribute__((section(".isr_vector"), used)) void (*const vector_table[])() = {
    reinterpret_cast<void (*)()>(&__stack_top),
    reset_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
};
