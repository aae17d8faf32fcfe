# ltl2cbf runtime: C++17, Eigen only, no heap after setup, no exceptions.
# The QP solver and the executor arrive with the runtime issue; today this
# target carries the status vocabulary shared with the host side.
add_library(ltl2cbf_runtime INTERFACE)
add_library(ltl2cbf::runtime ALIAS ltl2cbf_runtime)
target_include_directories(ltl2cbf_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(ltl2cbf_runtime INTERFACE cxx_std_17)
