// The Python module's plan: one compiled or loaded plan, shared by the
// executors, monitors and DDS controllers made from it (module.cpp,
// dds_binding.cpp).
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "ltl2cbf/driver.hpp"
#include "ltl2cbf/sim/host_plan.hpp"

namespace ltl2cbf::python {

struct PlanHandle {
  driver::Compilation c;
  driver::CompileOptions options;  ///< what c was compiled with (ltl2cbf.compile)
  std::unique_ptr<sim::HostPlan> host;
  std::vector<std::string> warnings;

  const mission::Mission& mission() const { return *c.mission; }
  std::size_t agents() const { return c.mission->agents.size(); }
};
using PlanPtr = std::shared_ptr<PlanHandle>;

/// pybind11 passes None for a shared_ptr argument as null.
inline const PlanPtr& require_plan(const PlanPtr& plan, const char* who) {
  if (!plan)
    throw pybind11::type_error(std::string(who) + "() takes a Plan (from ltl2cbf.compile or ltl2cbf.load), not None");
  return plan;
}

/// Adds RosController (dds_binding.cpp) to the module.
void bind_dds(pybind11::module_& m);

}  // namespace ltl2cbf::python
