// Bare-metal firmware for an Arm Cortex-M4F (QEMU's mps2-an386): runs the
// paper's plan from generated/paper/ with the ltl2cbf runtime for two cycles,
// and prints through semihosting the steps, the cycles, the switching steps
// and a checksum of the controls, then its own measurements: the stack's
// high-water mark (the stack is painted at reset) and the instructions per
// control step (SysTick under QEMU's -icount, calibrated against a loop of
// known length). No heap: nothing provides _sbrk, so a malloc fails the link.
#include <cstddef>
#include <cstdint>

#include "mission_loop.hpp"

extern "C" {
extern std::uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _stack_bottom, _stack_top;
int main();
void reset_handler();
}

namespace {

constexpr std::uint32_t kPaint = 0xC0FFEE11u;

// Semihosting: SYS_WRITE0 (0x04) and SYS_EXIT (0x18).
int semihost(int op, const void* arg) {
  register int r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}
void write(const char* s) { semihost(0x04, s); }
[[noreturn]] void exit_with(bool ok) {
  // ADP_Stopped_ApplicationExit (0x20026) ends QEMU with status 0; RunTimeErrorUnknown (0x20023) with 1.
  semihost(0x18, reinterpret_cast<const void*>(ok ? 0x20026u : 0x20023u));
  for (;;) {
  }
}

volatile std::uint32_t* const kSysTick = reinterpret_cast<volatile std::uint32_t*>(0xE000E010);
void systick_start() {
  kSysTick[1] = 0x00FFFFFF;  // reload
  kSysTick[2] = 0;           // current
  kSysTick[0] = 0x5;         // enable, processor clock, no interrupt
}
std::uint32_t systick_now() { return kSysTick[2]; }  // counts down, 24 bits

void print_number(const char* label, std::uint64_t v) {
  char buf[64];
  firmware::format_line(buf, label, v);
  write(buf);
}

// Ticks elapsed over a region shorter than 2^24 ticks, counting wraps.
struct TickCounter {
  std::uint64_t total = 0;
  std::uint32_t last = 0;
  void start() { last = systick_now(); }
  void poll() {
    const std::uint32_t now = systick_now();
    total += (last - now) & 0x00FFFFFF;
    last = now;
  }
};

}  // namespace

// The vector table: initial stack pointer and reset handler.
__attribute__((section(".vectors"), used)) const void* const kVectors[2] = {&_stack_top,
                                                                           reinterpret_cast<const void*>(&reset_handler)};

extern "C" void reset_handler() {
  for (std::uint32_t *src = &_sidata, *dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (std::uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;
  // Paint the stack below the current frame, for the high-water mark.
  std::uint32_t* sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  for (std::uint32_t* p = &_stack_bottom; p < sp - 16; ++p) *p = kPaint;
  // Enable the FPU (CP10, CP11) before any floating-point code runs.
  *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88) |= 0xFu << 20;
  asm volatile("dsb\n isb");
  exit_with(main() == 0);
}

int main() {
  systick_start();
  // Calibration: a loop of 2 instructions per iteration (subs, bne).
  TickCounter cal;
  cal.start();
  std::uint32_t n = 200000;
  asm volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(n));
  cal.poll();
  const std::uint64_t calibration_ticks = cal.total ? cal.total : 1;

  TickCounter ticks;
  ticks.start();
  // Every 500th step's controls, bit for bit, for the host to compare.
  const firmware::Summary s = firmware::run_paper(2, 200000, [&](std::uint32_t step, const double* u) {
    ticks.poll();
    if (step % firmware::kControlSamplePeriod == 0) firmware::print_controls(step, u, write);
    ticks.start();  // printing is not part of the step
  });
  firmware::print_summary(s, write);

  std::uint32_t* p = &_stack_bottom;
  while (p < &_stack_top && *p == kPaint) ++p;
  print_number("stack_high_water_bytes ", static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(&_stack_top) -
                                                                      reinterpret_cast<std::uintptr_t>(p)));
  print_number("instructions_per_step ", ticks.total * 400000 / calibration_ticks / (s.steps ? s.steps : 1));
  return s.cycles == 2 ? 0 : 1;
}

// Nothing may allocate: these trap instead of pulling newlib's malloc.
extern "C" void* malloc(std::size_t) { __builtin_trap(); }
extern "C" void free(void*) { __builtin_trap(); }
extern "C" void* calloc(std::size_t, std::size_t) { __builtin_trap(); }
extern "C" void* realloc(void*, std::size_t) { __builtin_trap(); }
