add_library(ltl2cbf_compiler STATIC
  src/support/diagnostic.cpp
  src/ltl/formula.cpp
  src/ltl/parse.cpp
  src/ltl/print.cpp
  src/ltl/simplify.cpp
  src/ltl/evaluate.cpp
  src/automata/cube.cpp
  src/automata/buchi.cpp
  src/automata/translate.cpp
  src/automata/postprocess.cpp
  src/automata/hoa.cpp
  src/mission/expression.cpp
  src/mission/resolve.cpp
  src/geometry/realizability.cpp
  src/plan/build_plan.cpp
  src/emit/plan_json.cpp
  src/emit/plan_cpp.cpp
  src/sim/host_plan.cpp
  src/sim/simulate.cpp
  src/sim/figures.cpp
  src/sim/load_plan.cpp
)
add_library(ltl2cbf::compiler ALIAS ltl2cbf_compiler)
target_include_directories(ltl2cbf_compiler PUBLIC include)
target_compile_features(ltl2cbf_compiler PUBLIC cxx_std_20)
target_link_libraries(ltl2cbf_compiler PUBLIC ltl2cbf::grammar ltl2cbf::runtime PRIVATE CGAL::CGAL PkgConfig::CAIRO Boost::headers)
target_compile_options(ltl2cbf_compiler PRIVATE -Wall -Wextra)

add_executable(ltl2cbf tools/ltl2cbf/main.cpp tools/ltl2cbf/mission_commands.cpp tools/ltl2cbf/simulate_command.cpp)
target_link_libraries(ltl2cbf PRIVATE ltl2cbf::compiler Boost::headers)
set_target_properties(ltl2cbf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Linking the C++ runtime statically saves about 2 ms of dynamic loading per
# process: `ltl2cbf translate` is often called once per formula from scripts.
target_link_options(ltl2cbf PRIVATE -static-libstdc++ -static-libgcc)
