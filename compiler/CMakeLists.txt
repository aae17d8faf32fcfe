# The compiler library (no Cairo, no simulator): parse → resolve → translate →
# realize → plan → emit, with the driver API (ltl2cbf/driver.hpp) on top.
add_library(ltl2cbf_compiler STATIC
  src/support/diagnostic.cpp
  src/support/number_text.cpp
  src/support/large_stack.cpp
  src/ltl/formula.cpp
  src/ltl/parse.cpp
  src/ltl/print.cpp
  src/ltl/simplify.cpp
  src/ltl/evaluate.cpp
  src/ltl/classes.cpp
  src/ltl/implication.cpp
  src/automata/cube.cpp
  src/automata/buchi.cpp
  src/automata/translate.cpp
  src/automata/postprocess.cpp
  src/automata/wdba.cpp
  src/automata/containment.cpp
  src/automata/hoa.cpp
  src/mission/eigenvalues.cpp
  src/mission/expression.cpp
  src/resolve/resolve.cpp
  src/resolve/limits.cpp
  src/mission/robotarium.cpp
  src/barrier/state_layout.cpp
  src/barrier/region_barrier.cpp
  src/barrier/proposition_barrier.cpp
  src/geometry/openings.cpp
  src/geometry/realizability.cpp
  src/geometry/route.cpp
  src/plan/build_plan.cpp
  src/plan/lasso_search.cpp
  src/plan/parts.cpp
  src/plan/time_bounds.cpp
  src/plan/routes.cpp
  src/plan/plan_file.cpp
  src/emit/plan_c.cpp
  src/emit/plan_cpp.cpp
  src/emit/plan_summary.cpp
  src/driver/driver.cpp
  src/run/run.cpp
)
add_library(ltl2cbf::compiler ALIAS ltl2cbf_compiler)
target_include_directories(ltl2cbf_compiler PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:include>)
set_target_properties(ltl2cbf_compiler PROPERTIES EXPORT_NAME compiler)
target_compile_features(ltl2cbf_compiler PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(ltl2cbf_compiler PUBLIC ltl2cbf::grammar ltl2cbf::runtime Threads::Threads
  PRIVATE CGAL::CGAL Boost::headers nlohmann_json::nlohmann_json)
if(LTL2CBF_SANITIZE OR LTL2CBF_FUZZ)
  # CGAL's arrangement iterators downcast a base-class iterator on purpose
  # (Arrangement_2_iterators.h), which UBSan's vptr check flags: not ours.
  set_source_files_properties(src/geometry/realizability.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()

# The sparse control-step QP for large teams (host only): SuiteSparse's CHOLMOD.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
add_library(ltl2cbf_qp STATIC src/qp/sparse_qp.cpp)
add_library(ltl2cbf::qp ALIAS ltl2cbf_qp)
target_include_directories(ltl2cbf_qp PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:include> PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(ltl2cbf_qp PUBLIC ltl2cbf::runtime PRIVATE ${CHOLMOD_LIBRARY})
target_compile_features(ltl2cbf_qp PUBLIC cxx_std_20)
set_target_properties(ltl2cbf_qp PROPERTIES EXPORT_NAME qp)

# The simulator: plant, trace monitor, closed loop over the runtime's Executor.
add_library(ltl2cbf_sim STATIC src/sim/plant.cpp src/sim/monitor.cpp src/sim/run_monitor.cpp src/sim/host_plan.cpp src/sim/simulate.cpp
  src/sim/report.cpp)
add_library(ltl2cbf::sim ALIAS ltl2cbf_sim)
set_target_properties(ltl2cbf_sim PROPERTIES EXPORT_NAME sim)
target_link_libraries(ltl2cbf_sim PUBLIC ltl2cbf::compiler ltl2cbf::runtime ltl2cbf::qp)

# Figures of a run: the only library that links Cairo.
add_library(ltl2cbf_figures STATIC src/figures/figures.cpp)
add_library(ltl2cbf::figures ALIAS ltl2cbf_figures)
target_link_libraries(ltl2cbf_figures PUBLIC ltl2cbf::compiler PRIVATE PkgConfig::CAIRO)

# The plan viewer (one HTML page): the only library that links Graphviz.
add_library(ltl2cbf_view STATIC src/view/view.cpp src/view/viewer_page.cpp)
add_library(ltl2cbf::view ALIAS ltl2cbf_view)
target_link_libraries(ltl2cbf_view PUBLIC ltl2cbf::compiler PRIVATE PkgConfig::GVC nlohmann_json::nlohmann_json)

# The CLI: one source file per command, over the driver API.
add_executable(ltl2cbf
  tools/ltl2cbf/main.cpp
  tools/ltl2cbf/output.cpp
  tools/ltl2cbf/translate_command.cpp
  tools/ltl2cbf/check_command.cpp
  tools/ltl2cbf/compile_command.cpp
  tools/ltl2cbf/inspect_command.cpp
  tools/ltl2cbf/simulate_command.cpp
  tools/ltl2cbf/view_command.cpp)
target_link_libraries(ltl2cbf PRIVATE ltl2cbf::compiler ltl2cbf::sim ltl2cbf::figures ltl2cbf::view CLI11::CLI11)
target_compile_definitions(ltl2cbf PRIVATE LTL2CBF_VERSION="${PROJECT_VERSION}")
set_target_properties(ltl2cbf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Linking the C++ runtime statically saves about 2 ms of dynamic loading per
# process: `ltl2cbf translate` is often called once per formula from scripts.
target_link_options(ltl2cbf PRIVATE -static-libstdc++ -static-libgcc)
