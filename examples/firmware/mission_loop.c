/* See mission_loop.h. C99; no printf, no heap. */
#include "mission_loop.h"

#include <string.h>

static void checksum_bytes(uint64_t* checksum, const void* data, size_t size) {
  const unsigned char* p = (const unsigned char*)data;
  size_t b;
  for (b = 0; b < size; ++b) {
    *checksum ^= p[b];
    *checksum *= 1099511628211ull;
  }
}

static uint32_t holding(const mission_real* x) {
  unsigned char holds[LTL2CBF_PAPER_NUM_PROPOSITIONS];
  uint32_t mask = 0;
  size_t k;
  ltl2cbf_paper_propositions(x, holds);
  for (k = 0; k < LTL2CBF_PAPER_NUM_PROPOSITIONS && k < 32; ++k)
    if (holds[k]) mask |= (uint32_t)1 << k;
  return mask;
}

void mission_run(uint32_t cycles, uint32_t max_steps, const mission_hooks* hooks, mission_summary* s) {
  mission_real x[LTL2CBF_PAPER_STATE_DIM], u[LTL2CBF_PAPER_STATE_DIM];
  const mission_real dt = ltl2cbf_paper_dt();
  size_t a;
  memset(s, 0, sizeof *s);
  s->checksum = 1469598103934665603ull;
  ltl2cbf_paper_init();
  for (a = 0; a < LTL2CBF_PAPER_NUM_AGENTS; ++a) {
    mission_real pose[3];
    ltl2cbf_paper_start_pose(a, pose);
    x[2 * a] = pose[0];
    x[2 * a + 1] = pose[1];
  }
  while (ltl2cbf_paper_cycles_completed() < cycles && s->steps < max_steps) {
    ltl2cbf_step_status status;
    uint32_t holds;
    size_t k;
    if (hooks && hooks->before_step) hooks->before_step(hooks->context);
    status = ltl2cbf_paper_step(x, u);
    if (hooks && hooks->after_step) hooks->after_step(s->steps, x, u, hooks->context);
    if (status == LTL2CBF_STEP_SWITCHED) {
      if (s->switches < MISSION_MAX_SWITCHES) s->switch_steps[s->switches] = s->steps;
      ++s->switches;
    } else if (status != LTL2CBF_STEP_TRACKING) {
      ++s->bad_status;
    }
    holds = holding(x);
    if (s->trace_length == 0 || (s->trace_length <= MISSION_MAX_TRACE &&
                                 (s->trace_holds[s->trace_length - 1] != holds ||
                                  s->trace_problem[s->trace_length - 1] != (uint32_t)ltl2cbf_paper_problem()))) {
      if (s->trace_length < MISSION_MAX_TRACE) {
        s->trace_step[s->trace_length] = s->steps;
        s->trace_holds[s->trace_length] = holds;
        s->trace_problem[s->trace_length] = (uint32_t)ltl2cbf_paper_problem();
      }
      ++s->trace_length;
    }
    for (k = 0; k < LTL2CBF_PAPER_STATE_DIM; ++k) {
      x[k] += dt * u[k];
      checksum_bytes(&s->checksum, &u[k], sizeof u[k]);
      s->control_sum += u[k] < 0 ? -u[k] : u[k];
    }
    ++s->steps;
  }
  s->cycles = (uint32_t)ltl2cbf_paper_cycles_completed();
}

static char* append(char* out, const char* text) {
  while (*text) *out++ = *text++;
  return out;
}
static char* append_decimal(char* out, uint32_t v) {
  char digits[24];
  int n = 0;
  do {
    digits[n++] = (char)('0' + v % 10);
    v /= 10;
  } while (v);
  while (n) *out++ = digits[--n];
  return out;
}
static const char kHex[] = "0123456789abcdef";
static char* append_hex(char* out, uint64_t v, int digits) {
  int b;
  for (b = digits - 1; b >= 0; --b) *out++ = kHex[(v >> (4 * b)) & 15];
  return out;
}

int mission_format_line(char* out, const char* label, uint32_t v) {
  char* end = append_decimal(append(out, label), v);
  *end++ = '\n';
  *end = 0;
  return (int)(end - out);
}

void mission_print_controls(uint32_t step, const mission_real* u, mission_write_fn write) {
  char line[16 + 17 * LTL2CBF_PAPER_STATE_DIM];
  char* p = append_decimal(append(line, "u "), step);
  size_t c;
  for (c = 0; c < LTL2CBF_PAPER_STATE_DIM; ++c) {
    uint64_t bits = 0;
    if (sizeof u[c] == 8) {
      memcpy(&bits, &u[c], 8);
    } else {
      uint32_t narrow;
      memcpy(&narrow, &u[c], 4);
      bits = narrow;
    }
    *p++ = ' ';
    p = append_hex(p, bits, 2 * (int)sizeof u[c]);
  }
  *p++ = '\n';
  *p = 0;
  write(line);
}

void mission_print_summary(const mission_summary* s, mission_write_fn write) {
  char line[96];
  uint32_t i;
  char* p;
  mission_format_line(line, "steps ", s->steps);
  write(line);
  mission_format_line(line, "cycles ", s->cycles);
  write(line);
  for (i = 0; i < s->switches && i < MISSION_MAX_SWITCHES; ++i) {
    p = append_decimal(append(line, "switch "), i + 1);
    p = append_decimal(append(p, " at step "), s->switch_steps[i]);
    *p++ = '\n';
    *p = 0;
    write(line);
  }
  p = append_hex(append(line, "checksum "), s->checksum, 16);
  *p++ = '\n';
  *p = 0;
  write(line);
  mission_format_line(line, "control_sum_e3 ", (uint32_t)(s->control_sum * (mission_real)1e3 + (mission_real)0.5));
  write(line);
  mission_format_line(line, "trace_length ", s->trace_length);
  write(line);
  for (i = 0; i < s->trace_length && i < MISSION_MAX_TRACE; ++i) {
    p = append_hex(append(line, "trace "), s->trace_holds[i], 8);
    p = append_decimal(append(p, " at step "), s->trace_step[i]);
    p = append_decimal(append(p, " in problem "), s->trace_problem[i]);
    *p++ = '\n';
    *p = 0;
    write(line);
  }
}
