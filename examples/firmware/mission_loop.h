/* The paper's closed loop in C, over the generated C interface
 * (ltl2cbf_paper.h, double from generated/paper or float from
 * generated/paper_float: ltl2cbf_paper_real is the one or the other). The
 * firmware's C main (main.c) and the host's C test
 * (tests/firmware/c_loop_host.c) run this same code. Single integrators
 * integrated exactly (x <- x + dt*u) until `cycles` cycles are complete. The
 * host reference (tests/firmware/host_reference.cpp) runs the same loop in
 * C++ over the Executor directly and prints with these functions, so that the
 * two are compared line by line. */
#ifndef LTL2CBF_FIRMWARE_MISSION_LOOP_H
#define LTL2CBF_FIRMWARE_MISSION_LOOP_H

#include <stdint.h>

#include "ltl2cbf_paper.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MISSION_MAX_SWITCHES 32
#define MISSION_MAX_TRACE 32
#define MISSION_CONTROL_SAMPLE_PERIOD 500

typedef ltl2cbf_paper_real mission_real;

typedef struct mission_summary {
  uint32_t steps, cycles, switches;
  uint32_t switch_steps[MISSION_MAX_SWITCHES]; /* the first 32 switching steps */
  uint64_t checksum;                           /* FNV-1a over the bits of every control */
  mission_real control_sum;                    /* sum of |u| over all steps */
  uint32_t bad_status;                         /* steps whose status was not tracking or switched */
  /* The proposition trace: an entry whenever the set of propositions that hold
   * at the state a step starts from (bit k: proposition k), or the active
   * problem, changes; the first 32 entries. */
  uint32_t trace_length;
  uint32_t trace_step[MISSION_MAX_TRACE], trace_holds[MISSION_MAX_TRACE], trace_problem[MISSION_MAX_TRACE];
} mission_summary;

typedef void (*mission_write_fn)(const char* line);
/* Called right before and right after every control step (either may be
 * NULL): after_step gets the step's index, the state it started from and the
 * controls. Nothing else runs between the two, so they time the step alone. */
typedef struct mission_hooks {
  void (*before_step)(void* context);
  void (*after_step)(uint32_t step, const mission_real* x, const mission_real* u, void* context);
  void* context;
} mission_hooks;

/* Runs until `cycles` cycles are complete or `max_steps` steps, into *s (1 KiB:
 * the firmware keeps it in static storage, not on its 2 KiB stack). */
void mission_run(uint32_t cycles, uint32_t max_steps, const mission_hooks* hooks, mission_summary* s);

/* "u STEP HEX HEX HEX HEX": a step's controls as the bits of each value (16
 * hex digits for double, 8 for float). */
void mission_print_controls(uint32_t step, const mission_real* u, mission_write_fn write);
/* "steps N", "cycles N", "switch K at step N", "checksum HEX", "control_sum_e3 N",
 * "trace_length N", then "trace HOLDS at step N in problem P" per recorded
 * trace entry (HOLDS in hex). */
void mission_print_summary(const mission_summary* s, mission_write_fn write);
/* label, then v in decimal, then a newline, into out (no printf on the board;
 * 32 bits, so that the board links no 64-bit division). */
int mission_format_line(char* out, const char* label, uint32_t v);

#ifdef __cplusplus
}
#endif

#endif
