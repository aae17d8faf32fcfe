# The simulator (host only): the plant, the trace monitor, the host plan and
# the closed loop over the runtime's Executor, with the runtime's host rows
# backend (dense for small teams, sparse with CHOLMOD for large ones).
add_library(ltl2cbf_sim STATIC
  src/plant.cpp
  src/close_pairs.cpp
  src/monitor.cpp
  src/run_monitor.cpp
  src/host_plan.cpp
  src/simulate.cpp
  src/stall_report.cpp
  src/events.cpp
  src/report.cpp
  src/faults.cpp
  src/sweep.cpp)
add_library(ltl2cbf::sim ALIAS ltl2cbf_sim)
target_include_directories(ltl2cbf_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:include>)
set_target_properties(ltl2cbf_sim PROPERTIES EXPORT_NAME sim)
target_link_libraries(ltl2cbf_sim PUBLIC ltl2cbf::compiler ltl2cbf::runtime ltl2cbf::sparse_qp)
target_link_libraries(ltl2cbf_sim PRIVATE nlohmann_json::nlohmann_json)
