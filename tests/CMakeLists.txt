find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per layer keeps link times down on 2 cores; each header has
# its own *_test.cpp inside it.
function(ltl2cbf_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ltl2cbf::compiler ltl2cbf::sim GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    LTL2CBF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    LTL2CBF_TEST_DIAGNOSTICS="${CMAKE_CURRENT_SOURCE_DIR}/diagnostics"
    LTL2CBF_SPECS="${PROJECT_SOURCE_DIR}/specs"
    LTL2CBF_TEST_ROBOTARIUM="${CMAKE_CURRENT_SOURCE_DIR}/robotarium"
    LTL2CBF_TEST_REPLAN="${CMAKE_CURRENT_SOURCE_DIR}/replan"
    LTL2CBF_BINARY="$<TARGET_FILE:ltl2cbf>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

ltl2cbf_test(support_tests support/bits_test.cpp support/diagnostic_test.cpp support/flat_map_test.cpp support/large_stack_test.cpp grammar/mission_grammar_test.cpp)
ltl2cbf_test(ltl_tests
  ltl/formula_test.cpp ltl/parse_test.cpp ltl/simplify_test.cpp ltl/evaluate_test.cpp ltl/classes_test.cpp
  ltl/implication_test.cpp)
ltl2cbf_test(automata_tests
  automata/cube_test.cpp automata/buchi_test.cpp automata/postprocess_test.cpp
  automata/translate_test.cpp automata/hoa_test.cpp automata/wdba_test.cpp
  automata/containment_test.cpp automata/translation_cache_test.cpp automata/covered_edges_test.cpp
  automata/prime_labels_test.cpp automata/loop_transfer_test.cpp)
# The generated paper headers, built with the firmware's flags.
add_library(generated_paper_firmware STATIC emit/generated_paper_firmware.cpp)
target_include_directories(generated_paper_firmware PRIVATE ${PROJECT_SOURCE_DIR}/generated/paper ${PROJECT_SOURCE_DIR}/runtime/include)
set_target_properties(generated_paper_firmware PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(generated_paper_firmware PRIVATE -fno-exceptions -fno-rtti -Werror)

ltl2cbf_test(mission_tests
  mission/expression_test.cpp resolve/resolve_test.cpp resolve/limits_test.cpp mission/robotarium_test.cpp
  barrier/region_barrier_test.cpp
  barrier/proposition_barrier_test.cpp geometry/realizability_test.cpp geometry/route_test.cpp plan/routes_test.cpp
  plan/build_plan_test.cpp plan/lasso_search_test.cpp plan/parts_test.cpp plan/plan_file_test.cpp emit/plan_cpp_test.cpp emit/plan_c_test.cpp emit/plan_summary_test.cpp
  driver/driver_test.cpp)
target_link_libraries(mission_tests PRIVATE generated_paper_firmware)
ltl2cbf_test(sim_tests sim/plant_test.cpp sim/monitor_test.cpp sim/simulate_test.cpp sim/host_plan_test.cpp
  sim/report_test.cpp sim/run_monitor_test.cpp sim/host_rows_test.cpp sim/pose_margin_test.cpp sim/replan_test.cpp
  sim/faults_test.cpp sim/sweep_test.cpp sim/robust_rows_test.cpp sim/close_pairs_test.cpp sim/large_team_test.cpp)
ltl2cbf_test(figures_tests figures/figures_test.cpp)
ltl2cbf_test(view_tests view/view_test.cpp)
target_link_libraries(view_tests PRIVATE ltl2cbf::view nlohmann_json::nlohmann_json)
ltl2cbf_test(qp_tests runtime/sparse_qp_test.cpp)
target_link_libraries(qp_tests PRIVATE ltl2cbf::sparse_qp)
target_link_libraries(figures_tests PRIVATE ltl2cbf::figures PkgConfig::CAIRO)
# ROS 2's conventions over Cyclone DDS (dds/), on the loopback interface only.
ltl2cbf_test(dds_tests dds/ros2_test.cpp)
target_link_libraries(dds_tests PRIVATE ltl2cbf::dds)
target_include_directories(dds_tests PRIVATE ${PROJECT_BINARY_DIR}/dds)  # idlc's ros2_msgs.h: the test writes the C types itself
ltl2cbf_test(cli_tests cli/translate_cli_test.cpp cli/mission_cli_test.cpp)
add_dependencies(cli_tests ltl2cbf)

# Benchmarks measure (docs/benchmarks.md); they are not built under the
# sanitizers, whose timings would mean nothing.
if(NOT LTL2CBF_SANITIZE)
  add_subdirectory(bench)
endif()

# Runtime tests: C++17 with the firmware's flags, Eigen only.
function(ltl2cbf_runtime_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ltl2cbf::runtime ltl2cbf::runtime_host GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/generated/paper)
  target_compile_definitions(${name} PRIVATE LTL2CBF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  set_target_properties(${name} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_options(${name} PRIVATE -fno-exceptions -fno-rtti)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
ltl2cbf_runtime_test(runtime_tests
  runtime/identity_qp_test.cpp runtime/qp_property_test.cpp runtime/executor_test.cpp runtime/expression_program_test.cpp
  runtime/neighbour_grid_test.cpp)
ltl2cbf_runtime_test(runtime_no_malloc_tests runtime/no_malloc_test.cpp)
target_link_options(runtime_no_malloc_tests PRIVATE -Wl,--wrap=malloc)

# The firmware's loop on the host: mission_loop.c (C99) and the generated C
# interface over the runtime (generated/paper: double; generated/paper_float:
# float), with the firmware's flags (the same arithmetic: -ffp-contract=off,
# and for float no SIMD, which would sum in another order than the board).
enable_language(C)
function(ltl2cbf_firmware_host name generated)
  add_executable(${name} ${ARGN} ${PROJECT_SOURCE_DIR}/examples/firmware/mission_loop.c
    ${PROJECT_SOURCE_DIR}/generated/${generated}/ltl2cbf_paper.cpp)
  target_link_libraries(${name} PRIVATE ltl2cbf::runtime)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/examples/firmware
    ${PROJECT_SOURCE_DIR}/generated/${generated})
  if(generated STREQUAL "paper_float")
    target_compile_definitions(${name} PRIVATE EIGEN_DONT_VECTORIZE)
  endif()
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
    CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_options(${name} PRIVATE -ffp-contract=off -Werror
    $<$<COMPILE_LANGUAGE:C>:-pedantic> $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
  target_compile_definitions(${name} PRIVATE EIGEN_NO_MALLOC)
endfunction()

# The firmware (examples/firmware) on an emulated Cortex-M4F, compared with
# the same loop on the host, in C++ over the Executor directly.
ltl2cbf_firmware_host(firmware_host_reference paper firmware/host_reference.cpp)
if(NOT LTL2CBF_SANITIZE)  # (the boards' builds are the same in both; the host programs are tested below)
  add_test(NAME Firmware.QemuMatchesHost
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/firmware/run_firmware.sh ${PROJECT_SOURCE_DIR}
            ${PROJECT_BINARY_DIR}/firmware $<TARGET_FILE:firmware_host_reference>
            $<TARGET_FILE:firmware_c_loop_host_float>)
  set_tests_properties(Firmware.QemuMatchesHost PROPERTIES TIMEOUT 900)
endif()

# The generated C interface (generated/paper/ltl2cbf_paper.h) used from C,
# compiled as C99, on the host: its edge cases, then the firmware's C loop
# (examples/firmware/mission_loop.c), compared by the C++ reference above.
ltl2cbf_firmware_host(firmware_c_loop_host paper firmware/c_loop_host.c)
add_test(NAME Firmware.CInterfaceFromCMatchesCpp
  COMMAND bash -c "\"$1\" > c_loop.out && \"$2\" c_loop.out" _ $<TARGET_FILE:firmware_c_loop_host>
          $<TARGET_FILE:firmware_host_reference>)
# The same C program over the float interface (generated/paper_float): its edge
# cases, then the loop, whose proposition trace must be the double run's and
# keep every safety literal's sign (the boards' float runs are compared with
# this program's output in Firmware.QemuMatchesHost).
ltl2cbf_firmware_host(firmware_c_loop_host_float paper_float firmware/c_loop_host.c)
add_test(NAME Firmware.FloatCInterfaceFromC
  COMMAND bash -c "\"$1\" > c_loop_float.out && \"$2\" --float c_loop_float.out c_loop_float.out" _
          $<TARGET_FILE:firmware_c_loop_host_float> $<TARGET_FILE:firmware_host_reference>)

# The generated headers of every spec build with the firmware's flags and run,
# and their barrier functions agree with the host plan's (host_values).
add_executable(host_values emit/host_values.cpp)
target_link_libraries(host_values PRIVATE ltl2cbf::compiler ltl2cbf::sim)
target_include_directories(host_values PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Under the sanitizers only the compiler and host_values are instrumented (the
# generated programs are built as firmware would build them): three specs
# that hold every region shape and a global constraint.
set(generated_specs "")
if(LTL2CBF_SANITIZE)
  set(generated_specs paper shapes five_robots)
endif()
add_test(NAME Generated.EverySpecBuildsWithFirmwareFlags
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/emit/generated_builds.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:ltl2cbf>
          ${PROJECT_BINARY_DIR}/generated_check ${CMAKE_CXX_COMPILER} ${CMAKE_C_COMPILER} $<TARGET_FILE:host_values>
          ${generated_specs})
set_tests_properties(Generated.EverySpecBuildsWithFirmwareFlags PROPERTIES TIMEOUT 1200)

# Plans run in the Robotarium's own Python simulator (rps, MIT, a copy kept for
# tests beside the project: ../shared/vendor), the way its users run them:
# get_poses, the module's Executor.step_unicycle, set_velocities, step — and
# rps's own checks (collisions, boundaries, actuator limits) must report nothing.
set(LTL2CBF_RPS_DIR "${PROJECT_SOURCE_DIR}/../shared/vendor/robotarium_python_simulator"
    CACHE PATH "The Robotarium Python simulator (rps), for tests")
if(NOT EXISTS "${LTL2CBF_RPS_DIR}/rps/robotarium.py")
  message(WARNING "the Robotarium simulator (rps) is not at ${LTL2CBF_RPS_DIR}: the Rps.* tests are not defined "
                  "and tests/python skips its rps examples (set LTL2CBF_RPS_DIR)")
elseif(TARGET _ltl2cbf AND NOT LTL2CBF_SANITIZE)  # (the sanitized module: Python.* below)
  # name, mission, cycles, the compile option
  foreach(run "paper_unicycles;6;" "reach_avoid;3;--robotarium" "sequencing;3;--robotarium"
              "mutual_exclusion;3;--robotarium" "prefix;3;--robotarium" "patrol;3;--robotarium"
              "five_robots;3;--robotarium" "wall_opening;3;--robotarium" "box_behind_obstacle;3;--robotarium"
              "pickup_delivery;3;--robotarium" "obstacle_beside_route;3;--robotarium" "patrol8;3;")
    list(GET run 0 spec)
    list(GET run 1 cycles)
    list(GET run 2 option)
    add_test(NAME Rps.${spec}
             COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/robotarium/rps_run.py
                     ${PROJECT_SOURCE_DIR}/specs/${spec}.ltl ${cycles} 6000 ${option})
    set_tests_properties(Rps.${spec} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${LTL2CBF_PYTHON_DIR}:${LTL2CBF_RPS_DIR};MPLBACKEND=Agg" TIMEOUT 600)
  endforeach()
endif()

# The Python module and the portable executor (pytest, Debian's python3-pytest),
# with the built module first on the path; the rps examples skip with a
# message when rps is absent.
# Under the sanitizers, the tests of the extension's entry points run with
# the sanitized module in an interpreter that loads ASan first (LD_PRELOAD;
# leaks off: the interpreter's own allocations live to its exit).
if(TARGET _ltl2cbf)
  set(python_tests test_module test_portable test_robotarium_examples test_hostile)
  set(python_env "PYTHONPATH=${LTL2CBF_PYTHON_DIR};LTL2CBF_RPS_DIR=${LTL2CBF_RPS_DIR};MPLBACKEND=Agg")
  if(LTL2CBF_SANITIZE)
    set(python_tests test_module test_hostile)
    # (libstdc++ too: the interpreter does not link it, and ASan must find
    # the real __cxa_throw when it starts.)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE libasan
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE libstdcxx
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    get_filename_component(libstdcxx ${libstdcxx} REALPATH)
    list(APPEND python_env "LD_PRELOAD=${libasan}:${libstdcxx}" "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  foreach(file ${python_tests})
    add_test(NAME Python.${file}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/${file}.py
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(Python.${file} PROPERTIES TIMEOUT 900 ENVIRONMENT "${python_env}")
  endforeach()
  if(NOT LTL2CBF_SANITIZE)
    # ltl2cbf.dds.Controller against `ltl2cbf fleet` and `monitor` processes (DDS domains 211 and 212).
    add_test(NAME Python.test_dds
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_dds.py
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(Python.test_dds PROPERTIES TIMEOUT 300 LABELS dds ENVIRONMENT
                         "${python_env};LTL2CBF_TOOL=$<TARGET_FILE:ltl2cbf>;LTL2CBF_DDS_DOMAIN=211")
    # pip install of the module into a fresh venv outside the tree, used from outside it, uninstalled.
    add_test(NAME Python.pip_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_install.sh ${PROJECT_SOURCE_DIR}
                                             ${LTL2CBF_RPS_DIR})
    set_tests_properties(Python.pip_install PROPERTIES TIMEOUT 1800)
    # ltl2cbf.sweep on a local Dask cluster (two worker processes on 127.0.0.1) against `ltl2cbf sweep`.
    add_test(NAME Python.test_sweep
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_sweep.py
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(Python.test_sweep PROPERTIES TIMEOUT 300 ENVIRONMENT
                         "${python_env};LTL2CBF_TOOL=$<TARGET_FILE:ltl2cbf>")
  endif()
endif()

# The CMake package: install, then find_package(ltl2cbf) from a consumer project.
if(NOT LTL2CBF_SANITIZE)
  add_test(NAME Package.InstallAndFindPackage
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/consume.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                   ${PROJECT_BINARY_DIR}/package_check)
  set_tests_properties(Package.InstallAndFindPackage PROPERTIES TIMEOUT 900)
endif()

# The plan viewer in a real browser (Debian's chromium, which the set-up
# commands install): every spec's page with and without a run, the slider,
# a screenshot. Not under the sanitizers (the browser, not ours, dominates).
if(NOT LTL2CBF_SANITIZE)
  find_program(LTL2CBF_CHROMIUM chromium)
  if(NOT LTL2CBF_CHROMIUM)
    message(WARNING "chromium not found: Browser.EverySpecViewer will fail (scripts/deps.sh installs it)")
    set(LTL2CBF_CHROMIUM "")
  endif()
  add_test(NAME Browser.EverySpecViewer
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/view/browser_check.py $<TARGET_FILE:ltl2cbf>
                   ${PROJECT_SOURCE_DIR}/specs ${PROJECT_BINARY_DIR}/viewer_check "${LTL2CBF_CHROMIUM}")
  set_tests_properties(Browser.EverySpecViewer PROPERTIES TIMEOUT 1200
    ENVIRONMENT "BROWSER_PROFILE=${PROJECT_BINARY_DIR}/viewer_check/profile")
endif()

# The layering (docs/architecture.md): every #include crosses modules only
# downwards, and the modules form no cycle.
add_test(NAME Layering.IncludesFollowTheModules
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py ${PROJECT_SOURCE_DIR})

# The sources follow .clang-format (once per suite: not under the sanitizers).
find_program(LTL2CBF_CLANG_FORMAT clang-format)
if(LTL2CBF_CLANG_FORMAT AND NOT LTL2CBF_SANITIZE)
  add_test(NAME Format.SourcesFollowClangFormat
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format/check_format.sh ${PROJECT_SOURCE_DIR})
endif()


# Missions over DDS in separate processes (controller, a fleet process per
# robot, the /clock keeper, the monitor) on simulated time, each scenario on
# a DDS domain of its own, CYCLONEDDS_URI keeping it on 127.0.0.1.
# Under the sanitizers only the paper's run (the others take minutes there).
set(ltl2cbf_dds_domain 200)
set(ltl2cbf_dds_scenarios paper five_robots patrol8 faults robot_killed controller_restarted team20
    monitor_sees_violation replan_event stall_replan)
if(LTL2CBF_SANITIZE)
  set(ltl2cbf_dds_scenarios paper)
endif()
foreach(scenario ${ltl2cbf_dds_scenarios})
  math(EXPR ltl2cbf_dds_domain "${ltl2cbf_dds_domain} + 1")
  if(ltl2cbf_dds_domain EQUAL 208)
    set(ltl2cbf_dds_domain 213)  # (208, 209, 211, 212: the package consumer, step_on_poses, Python.test_dds)
  endif()
  add_test(NAME Ros2Fleet.${scenario}
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/dds/fleet_test.py $<TARGET_FILE:ltl2cbf>
                   ${PROJECT_SOURCE_DIR}/specs ${CMAKE_CURRENT_BINARY_DIR}/dds_${scenario} ${ltl2cbf_dds_domain}
                   ${scenario})
  set_tests_properties(Ros2Fleet.${scenario} PROPERTIES TIMEOUT 400 LABELS dds)
endforeach()
if(TARGET dds_roundtrip)
  # One step per round of poses from `ltl2cbf run --step-on-poses` (no timing asserted).
  add_test(NAME Ros2Fleet.step_on_poses
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/dds/step_on_poses.sh $<TARGET_FILE:ltl2cbf> $<TARGET_FILE:dds_roundtrip>
                   ${PROJECT_SOURCE_DIR}/specs/paper.ltl 209 ${CMAKE_CURRENT_BINARY_DIR}/step_on_poses.txt)
  set_tests_properties(Ros2Fleet.step_on_poses PROPERTIES TIMEOUT 90 LABELS dds)
endif()
