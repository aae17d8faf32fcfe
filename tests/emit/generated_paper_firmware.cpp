// Compiled as C++17 with -fno-exceptions -fno-rtti -Werror (the firmware's
// flags): the generated headers must build there. Exposes them to the test.
#include "plan_data.hpp"

namespace gen = ltl2cbf::generated::paper;

extern "C" double ltl2cbf_paper_value(unsigned i, const double* x) { return gen::proposition_value(i, x); }
extern "C" void ltl2cbf_paper_gradient(unsigned i, const double* x, double* g) { gen::proposition_gradient(i, x, g); }
extern "C" unsigned ltl2cbf_paper_num_problems() { return static_cast<unsigned>(gen::kNumProblems); }
extern "C" unsigned ltl2cbf_paper_goal(unsigned j, unsigned k) { return gen::kProblems[j].goal[k].proposition; }
extern "C" unsigned ltl2cbf_paper_goal_count(unsigned j) { return static_cast<unsigned>(gen::kProblems[j].goal_count); }
