# ltl2cbf runtime: C++17, Eigen only, no heap after setup, no exceptions, no
# RTTI needed. Header-only, so that firmware builds compile it with their own
# flags; host-only helpers are under ltl2cbf_rt/host/.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(ltl2cbf_runtime INTERFACE)
add_library(ltl2cbf::runtime ALIAS ltl2cbf_runtime)
target_include_directories(ltl2cbf_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
set_target_properties(ltl2cbf_runtime PROPERTIES EXPORT_NAME runtime)
target_compile_features(ltl2cbf_runtime INTERFACE cxx_std_17)
target_link_libraries(ltl2cbf_runtime INTERFACE Eigen3::Eigen)

# The host part (status names, the sparse rows backend and QP): hosts only.
if(LTL2CBF_BUILD_COMPILER)
  add_subdirectory(host)
endif()
