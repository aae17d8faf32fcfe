/* The C interface of the generated paper plan, used from C (compiled as C99)
 * on the host, in double (generated/paper) or float (generated/paper_float):
 * first the interface's edge cases, then the firmware's closed loop
 * (examples/firmware/mission_loop.c), printed as the firmware prints it so
 * that firmware_host_reference compares: in double with the C++ Executor run
 * directly (the same steps, cycles, switching steps and trace, controls to
 * 1e-9); in float with the boards' float runs, line for line.
 * Failures of the edge cases go to stderr with exit status 1. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ltl2cbf_paper.h"
#include "mission_loop.h"

static int failures = 0;
#define CHECK(cond)                                                            \
  do {                                                                         \
    if (!(cond)) {                                                             \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                              \
    }                                                                          \
  } while (0)

static void write_line(const char* line) { fputs(line, stdout); }

static void sample(uint32_t step, const mission_real* x, const mission_real* u, void* context) {
  (void)x;
  (void)context;
  if (step % MISSION_CONTROL_SAMPLE_PERIOD == 0) mission_print_controls(step, u, write_line);
}

int main(void) {
  mission_real x[LTL2CBF_PAPER_STATE_DIM], u[LTL2CBF_PAPER_STATE_DIM], pose[3];
  mission_hooks hooks;
  unsigned char holds[LTL2CBF_PAPER_NUM_PROPOSITIONS];
  size_t k;
  mission_summary s;

  /* Before init: refused, zero input. */
  for (k = 0; k < LTL2CBF_PAPER_STATE_DIM; ++k) u[k] = 7.0;
  for (k = 0; k < LTL2CBF_PAPER_NUM_AGENTS; ++k) {
    CHECK(ltl2cbf_paper_start_pose(k, pose) == 0);
    x[2 * k] = pose[0];
    x[2 * k + 1] = pose[1];
  }
  CHECK(ltl2cbf_paper_step(x, u) == LTL2CBF_STEP_INVALID_INPUT);
  for (k = 0; k < LTL2CBF_PAPER_STATE_DIM; ++k) CHECK(u[k] == 0.0);
  CHECK(ltl2cbf_paper_qp_status() == LTL2CBF_QP_INVALID_INPUT);
  CHECK(ltl2cbf_paper_start_pose(LTL2CBF_PAPER_NUM_AGENTS, pose) == -1);

  /* Names and propositions: at the start, r1 and r2 are outside A, B and C,
   * inside the link range, outside the obstacle. */
  CHECK(ltl2cbf_paper_proposition_name(0) && strcmp(ltl2cbf_paper_proposition_name(0), "r1.A") == 0);
  CHECK(ltl2cbf_paper_proposition_name(LTL2CBF_PAPER_NUM_PROPOSITIONS) == NULL);
  CHECK(ltl2cbf_paper_propositions(x, holds) == 1);
  for (k = 0; k < LTL2CBF_PAPER_NUM_PROPOSITIONS; ++k)
    CHECK(holds[k] == (strcmp(ltl2cbf_paper_proposition_name(k), "link") == 0));

  /* A non-finite state is refused with u = 0, and the controller goes on. */
  ltl2cbf_paper_init();
  x[0] = NAN;
  CHECK(ltl2cbf_paper_step(x, u) == LTL2CBF_STEP_INVALID_INPUT);
  for (k = 0; k < LTL2CBF_PAPER_STATE_DIM; ++k) CHECK(u[k] == 0.0);
  CHECK(ltl2cbf_paper_start_pose(0, pose) == 0);
  x[0] = pose[0];
  CHECK(ltl2cbf_paper_step(x, u) == LTL2CBF_STEP_TRACKING);
  CHECK(ltl2cbf_paper_qp_status() == LTL2CBF_QP_SOLVED);
  CHECK(ltl2cbf_paper_problem() == 0);
  CHECK(ltl2cbf_paper_time_in_problem() > 0);

  /* Poses: a non-finite x, y or heading gives dxu = 0, never NaN commands. */
  {
    mission_real poses[3 * LTL2CBF_PAPER_NUM_AGENTS], dxu[2 * LTL2CBF_PAPER_NUM_AGENTS];
    const mission_real bad[3] = {NAN, INFINITY, -INFINITY};
    size_t field, b;
    for (field = 0; field < 3; ++field)
      for (b = 0; b < 3; ++b) {
        for (k = 0; k < LTL2CBF_PAPER_NUM_AGENTS; ++k) {
          CHECK(ltl2cbf_paper_start_pose(k, pose) == 0);
          poses[3 * k] = pose[0];
          poses[3 * k + 1] = pose[1];
          poses[3 * k + 2] = pose[2];
        }
        poses[3 * (LTL2CBF_PAPER_NUM_AGENTS - 1) + field] = bad[b];
        for (k = 0; k < 2 * LTL2CBF_PAPER_NUM_AGENTS; ++k) dxu[k] = 7.0;
        CHECK(ltl2cbf_paper_step_poses(poses, dxu) == LTL2CBF_STEP_INVALID_INPUT);
        for (k = 0; k < 2 * LTL2CBF_PAPER_NUM_AGENTS; ++k) CHECK(dxu[k] == 0.0);
      }
  }

  /* The closed loop; init() inside restarts the controller. */
  hooks.before_step = NULL;
  hooks.after_step = sample;
  hooks.context = NULL;
  mission_run(2, 200000, &hooks, &s);
  mission_print_summary(&s, write_line);
  CHECK(s.cycles == 2);
  CHECK(s.bad_status == 0);
  CHECK(ltl2cbf_paper_cycles_completed() == 2);
  if (failures) fprintf(stderr, "%d checks failed\n", failures);
  return failures ? 1 : 0;
}
