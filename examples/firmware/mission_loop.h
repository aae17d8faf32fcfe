/* The paper's closed loop in C, over the generated C interface
 * (generated/paper/ltl2cbf_paper.h): the firmware's C main (main.c) and the
 * host's C test (tests/firmware/c_loop_host.c) run this same code. Single
 * integrators integrated exactly (x <- x + dt*u) until `cycles` cycles are
 * complete. The host reference (tests/firmware/host_reference.cpp) runs the
 * same loop in C++ over the Executor directly and prints with these functions,
 * so that the two are compared line by line. */
#ifndef LTL2CBF_FIRMWARE_MISSION_LOOP_H
#define LTL2CBF_FIRMWARE_MISSION_LOOP_H

#include <stdint.h>

#include "ltl2cbf_paper.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MISSION_MAX_SWITCHES 32
#define MISSION_CONTROL_SAMPLE_PERIOD 500

typedef struct mission_summary {
  uint32_t steps, cycles, switches;
  uint32_t switch_steps[MISSION_MAX_SWITCHES]; /* the first 32 switching steps */
  uint64_t checksum;                           /* FNV-1a over the controls rounded to 1e-9 */
  double control_sum;                          /* sum of |u| over all steps */
  uint32_t bad_status;                         /* steps whose status was not tracking or switched */
} mission_summary;

typedef void (*mission_write_fn)(const char *line);
/* Called after every step with its index and controls (may be NULL). */
typedef void (*mission_step_fn)(uint32_t step, const double *u, void *context);

/* Runs until `cycles` cycles are complete or `max_steps` steps. */
mission_summary mission_run(uint32_t cycles, uint32_t max_steps, mission_step_fn on_step, void *context);

/* "u STEP HEX HEX HEX HEX": a step's controls as the bits of each double. */
void mission_print_controls(uint32_t step, const double *u, mission_write_fn write);
/* "steps N", "cycles N", "switch K at step N", "checksum HEX", "control_sum_e6 N". */
void mission_print_summary(const mission_summary *s, mission_write_fn write);
/* label, then v in decimal, then a newline, into out (no printf on the board). */
int mission_format_line(char *out, const char *label, uint64_t v);

#ifdef __cplusplus
}
#endif

#endif
