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
  src/automata/gba.cpp
  src/automata/covered_edges.cpp
  src/automata/prime_labels.cpp
  src/automata/loop_transfer.cpp
  src/automata/translate.cpp
  src/automata/degeneralize.cpp
  src/automata/postprocess.cpp
  src/automata/merge.cpp
  src/automata/merge_refutation.cpp
  src/automata/translation_cache.cpp
  src/automata/wdba.cpp
  src/automata/containment.cpp
  src/automata/hoa.cpp
  src/automata/start_at.cpp
  src/mission/eigenvalues.cpp
  src/mission/expression.cpp
  src/resolve/resolve.cpp
  src/resolve/limits.cpp
  src/resolve/uncertainty.cpp
  src/mission/robotarium.cpp
  src/barrier/state_layout.cpp
  src/barrier/region_barrier.cpp
  src/barrier/proposition_barrier.cpp
  src/geometry/openings.cpp
  src/geometry/realizability.cpp
  src/geometry/route.cpp
  src/plan/plan.cpp
  src/plan/build_plan.cpp
  src/plan/check_plan.cpp
  src/plan/lasso_search.cpp
  src/plan/parts.cpp
  src/plan/time_bounds.cpp
  src/plan/routes.cpp
  src/plan/plan_file.cpp
  src/plan/replan.cpp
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
target_link_libraries(ltl2cbf_compiler PUBLIC ltl2cbf::grammar ltl2cbf::runtime ltl2cbf::runtime_host Threads::Threads
  PRIVATE CGAL::CGAL Boost::headers nlohmann_json::nlohmann_json)
if(LTL2CBF_SANITIZE OR LTL2CBF_FUZZ)
  # CGAL's arrangement iterators downcast a base-class iterator on purpose
  # (Arrangement_2_iterators.h), which UBSan's vptr check flags: not ours.
  set_source_files_properties(src/geometry/realizability.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
