# A project that uses an installed ltl2cbf as a user's would:
# find_package(ltl2cbf), a firmware-style program on ltl2cbf::runtime and the
# headers `ltl2cbf compile --emit-cpp` generated, a host tool on ltl2cbf::compiler,
# and a process of its own that hosts the DDS controller (ltl2cbf::dds).
cmake_minimum_required(VERSION 3.25)
project(ltl2cbf_consumer LANGUAGES CXX)
find_package(ltl2cbf 0.1 REQUIRED)

add_executable(run_generated run_generated.cpp)
target_include_directories(run_generated PRIVATE ${GENERATED_DIR})
target_link_libraries(run_generated PRIVATE ltl2cbf::runtime)

add_executable(compile_and_run compile_and_run.cpp)
target_link_libraries(compile_and_run PRIVATE ltl2cbf::compiler ltl2cbf::sim)

add_executable(host_controller host_controller.cpp)
target_link_libraries(host_controller PRIVATE ltl2cbf::compiler ltl2cbf::dds)
