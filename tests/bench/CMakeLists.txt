find_package(benchmark REQUIRED)
add_executable(translate_bench translate_bench.cpp)
target_link_libraries(translate_bench PRIVATE ltl2cbf::compiler benchmark::benchmark)
target_include_directories(translate_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(translate_bench PRIVATE LTL2CBF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data")

add_executable(compile_bench compile_bench.cpp)
target_link_libraries(compile_bench PRIVATE ltl2cbf::compiler benchmark::benchmark)
target_include_directories(compile_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(compile_bench PRIVATE LTL2CBF_SPECS="${PROJECT_SOURCE_DIR}/specs")

add_executable(qp_bench qp_bench.cpp)
target_link_libraries(qp_bench PRIVATE ltl2cbf::sparse_qp benchmark::benchmark)
target_include_directories(qp_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
# XL.bin (27 MB) is read where the shared benchmark set is, never copied in.
target_compile_definitions(qp_bench PRIVATE LTL2CBF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data"
                                            LTL2CBF_SHARED_QP="${PROJECT_SOURCE_DIR}/../shared/bench/qp")

add_executable(executor_bench executor_bench.cpp)
target_link_libraries(executor_bench PRIVATE ltl2cbf::runtime benchmark::benchmark)
target_include_directories(executor_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)

add_executable(host_executor_bench host_executor_bench.cpp)
target_link_libraries(host_executor_bench PRIVATE ltl2cbf::sim benchmark::benchmark)
target_compile_definitions(host_executor_bench PRIVATE LTL2CBF_SPECS="${PROJECT_SOURCE_DIR}/specs")

# Pose-to-command round trips through ltl2cbf run (tests/bench/dds_bench.sh).
add_executable(dds_roundtrip dds_roundtrip.cpp)
target_link_libraries(dds_roundtrip PRIVATE ltl2cbf::dds ltl2cbf::compiler)

# Large teams: compile time, the executor's step and simulate's throughput at
# 100, 400 and 1000 robots, side by side (docs/benchmarks.md).
add_executable(large_teams_bench large_teams_bench.cpp)
target_link_libraries(large_teams_bench PRIVATE ltl2cbf::sim ltl2cbf::compiler)
target_include_directories(large_teams_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
