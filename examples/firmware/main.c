/* Bare-metal firmware in C for an Arm Cortex-M4F (QEMU's mps2-an386 and
 * netduinoplus2): runs the paper's plan through its generated C interface
 * (generated/paper/ltl2cbf_paper.h in double, generated/paper_float/ in
 * single precision on the FPU) for two cycles, and prints through
 * semihosting the steps, the cycles, the switching steps and a checksum of the
 * controls, then its own measurements: the stack's high-water mark (the stack
 * is painted at reset) and the instructions per control step (SysTick under
 * QEMU's -icount, calibrated against a loop of known length). No heap:
 * malloc and friends trap. The controller lives in the interface's static
 * storage, constructed by ltl2cbf_paper_init(): this start-up code runs no
 * C++ constructors and needs none. */
#include <stddef.h>
#include <stdint.h>

#include "mission_loop.h"

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _stack_bottom, _stack_top;
int main(void);
void reset_handler(void);

#define PAINT 0xC0FFEE11u

/* Semihosting: SYS_WRITE0 (0x04) and SYS_EXIT (0x18). */
static int semihost(int op, const void* arg) {
  register int r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}
static void write_line(const char* s) { semihost(0x04, s); }
static void exit_with(int ok) {
  /* ADP_Stopped_ApplicationExit (0x20026) ends QEMU with status 0; RunTimeErrorUnknown (0x20023) with 1. */
  semihost(0x18, (const void*)(uintptr_t)(ok ? 0x20026u : 0x20023u));
  for (;;) {}
}

static volatile uint32_t* const kSysTick = (volatile uint32_t*)0xE000E010;
static void systick_start(void) {
  kSysTick[1] = 0x00FFFFFF; /* reload */
  kSysTick[2] = 0;          /* current */
  kSysTick[0] = 0x5;        /* enable, processor clock, no interrupt */
}
static uint32_t systick_now(void) { return kSysTick[2]; } /* counts down, 24 bits */

/* Ticks elapsed over regions shorter than 2^24 ticks, counting wraps. */
typedef struct tick_counter {
  uint64_t total;
  uint32_t last;
} tick_counter;
static void ticks_start(tick_counter* t) { t->last = systick_now(); }
static void ticks_poll(tick_counter* t) {
  const uint32_t now = systick_now();
  t->total += (t->last - now) & 0x00FFFFFF;
  t->last = now;
}

static void print_number(const char* label, uint32_t v) {
  char buf[64];
  mission_format_line(buf, label, v);
  write_line(buf);
}

/* Only the control step is counted: the ticks start right before it and are
 * read right after it. Every 500th step's controls are printed, bit for bit,
 * for the host to compare. */
static void before_step(void* context) { ticks_start((tick_counter*)context); }
static void after_step(uint32_t step, const mission_real* x, const mission_real* u, void* context) {
  (void)x;
  ticks_poll((tick_counter*)context);
  if (step % MISSION_CONTROL_SAMPLE_PERIOD == 0) mission_print_controls(step, u, write_line);
}

/* The vector table: initial stack pointer and reset handler. */
__attribute__((section(".vectors"), used)) const void* const kVectors[2] = {&_stack_top, (const void*)&reset_handler};

void reset_handler(void) {
  uint32_t *src, *dst, *sp, *p;
  for (src = &_sidata, dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (dst = &_sbss; dst < &_ebss;) *dst++ = 0;
  /* Paint the stack below the current frame, for the high-water mark. */
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  for (p = &_stack_bottom; p < sp - 16; ++p) *p = PAINT;
  /* Enable the FPU (CP10, CP11) before any floating-point code runs. */
  *(volatile uint32_t*)0xE000ED88 |= 0xFu << 20;
  __asm__ volatile("dsb\n isb");
  exit_with(main() == 0);
}

int main(void) {
  tick_counter calibration = {0, 0}, ticks = {0, 0};
  uint32_t n = 200000, calibration_ticks, steps;
  mission_real total;
  static mission_summary s; /* 1 KiB: static storage, not the stack */
  mission_hooks hooks;
  uint32_t* p;
  systick_start();
  /* Calibration: a loop of 2 instructions per iteration (subs, bne). */
  ticks_start(&calibration);
  __asm__ volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(n));
  ticks_poll(&calibration);
  calibration_ticks = calibration.total ? (uint32_t)calibration.total : 1;

  hooks.before_step = before_step;
  hooks.after_step = after_step;
  hooks.context = &ticks;
  mission_run(2, 200000, &hooks, &s);
  mission_print_summary(&s, write_line);

  p = &_stack_bottom;
  while (p < &_stack_top && *p == PAINT) ++p;
  write_line(LTL2CBF_PAPER_SINGLE_PRECISION ? "precision float\n" : "precision double\n");
  print_number("stack_high_water_bytes ", (uint32_t)((uintptr_t)&_stack_top - (uintptr_t)p));
  /* The mean in the mission's own arithmetic (a 64-bit integer division
   * would link libgcc's routine, most of the board's integer code). The
   * calibration loop ran 400000 instructions in calibration_ticks. */
  steps = s.steps ? s.steps : 1;
  total = (mission_real)(uint32_t)(ticks.total >> 16) * (mission_real)65536 +
          (mission_real)(uint32_t)(ticks.total & 0xFFFFu);
  print_number("instructions_per_step ",
               (uint32_t)(total * ((mission_real)400000 / (mission_real)calibration_ticks) / (mission_real)steps +
                          (mission_real)0.5));
  return s.cycles == 2 && s.bad_status == 0 ? 0 : 1;
}

/* Nothing may allocate: these trap instead of pulling newlib's malloc. */
void* malloc(size_t size) {
  (void)size;
  __builtin_trap();
}
void free(void* ptr) {
  (void)ptr;
  __builtin_trap();
}
void* calloc(size_t count, size_t size) {
  (void)count;
  (void)size;
  __builtin_trap();
}
void* realloc(void* ptr, size_t size) {
  (void)ptr;
  (void)size;
  __builtin_trap();
}
