/* See mission_loop.h. C99; no printf, no heap. */
#include "mission_loop.h"

#include <string.h>

mission_summary mission_run(uint32_t cycles, uint32_t max_steps, mission_step_fn on_step, void *context) {
  double x[LTL2CBF_PAPER_STATE_DIM], u[LTL2CBF_PAPER_STATE_DIM];
  const double dt = ltl2cbf_paper_dt();
  mission_summary s;
  size_t a;
  memset(&s, 0, sizeof s);
  s.checksum = 1469598103934665603ull;
  ltl2cbf_paper_init();
  for (a = 0; a < LTL2CBF_PAPER_NUM_AGENTS; ++a) {
    double pose[3];
    ltl2cbf_paper_start_pose(a, pose);
    x[2 * a] = pose[0];
    x[2 * a + 1] = pose[1];
  }
  while (ltl2cbf_paper_cycles_completed() < cycles && s.steps < max_steps) {
    const ltl2cbf_step_status status = ltl2cbf_paper_step(x, u);
    size_t k;
    if (status == LTL2CBF_STEP_SWITCHED) {
      if (s.switches < MISSION_MAX_SWITCHES) s.switch_steps[s.switches] = s.steps;
      ++s.switches;
    } else if (status != LTL2CBF_STEP_TRACKING) {
      ++s.bad_status;
    }
    for (k = 0; k < LTL2CBF_PAPER_STATE_DIM; ++k) {
      const double q = u[k] * 1e9;
      const int64_t rounded = (int64_t)(q < 0 ? q - 0.5 : q + 0.5);
      int b;
      x[k] += dt * u[k];
      for (b = 0; b < 8; ++b) {
        s.checksum ^= (uint8_t)((uint64_t)rounded >> (8 * b));
        s.checksum *= 1099511628211ull;
      }
      s.control_sum += u[k] < 0 ? -u[k] : u[k];
    }
    if (on_step) on_step(s.steps, u, context);
    ++s.steps;
  }
  s.cycles = (uint32_t)ltl2cbf_paper_cycles_completed();
  return s;
}

int mission_format_line(char *out, const char *label, uint64_t v) {
  int k = 0, n = 0;
  char digits[24];
  const char *p;
  for (p = label; *p; ++p) out[k++] = *p;
  do {
    digits[n++] = (char)('0' + v % 10);
    v /= 10;
  } while (v);
  while (n) out[k++] = digits[--n];
  out[k++] = '\n';
  out[k] = 0;
  return k;
}

static const char kHex[] = "0123456789abcdef";

void mission_print_controls(uint32_t step, const double *u, mission_write_fn write) {
  char line[16 + 17 * LTL2CBF_PAPER_STATE_DIM];
  char digits[12];
  int k = 0, n = 0, b;
  size_t c;
  line[k++] = 'u';
  line[k++] = ' ';
  do {
    digits[n++] = (char)('0' + step % 10);
    step /= 10;
  } while (step);
  while (n) line[k++] = digits[--n];
  for (c = 0; c < LTL2CBF_PAPER_STATE_DIM; ++c) {
    uint64_t bits;
    memcpy(&bits, &u[c], sizeof bits);
    line[k++] = ' ';
    for (b = 15; b >= 0; --b) line[k++] = kHex[(bits >> (4 * b)) & 15];
  }
  line[k++] = '\n';
  line[k] = 0;
  write(line);
}

void mission_print_summary(const mission_summary *s, mission_write_fn write) {
  char line[64];
  uint32_t i;
  int k = 0, b;
  const char *p;
  mission_format_line(line, "steps ", s->steps);
  write(line);
  mission_format_line(line, "cycles ", s->cycles);
  write(line);
  for (i = 0; i < s->switches && i < MISSION_MAX_SWITCHES; ++i) {
    char label[40];
    const int n = mission_format_line(label, "switch ", i + 1) - 1; /* drop the newline */
    memcpy(label + n, " at step ", 10);
    mission_format_line(line, label, s->switch_steps[i]);
    write(line);
  }
  for (p = "checksum "; *p; ++p) line[k++] = *p;
  for (b = 15; b >= 0; --b) line[k++] = kHex[(s->checksum >> (4 * b)) & 15];
  line[k++] = '\n';
  line[k] = 0;
  write(line);
  mission_format_line(line, "control_sum_e6 ", (uint64_t)(s->control_sum * 1e6 + 0.5));
  write(line);
}
