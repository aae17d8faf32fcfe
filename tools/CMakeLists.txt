# The CLI: one source file per command, a thin driver over the driver API
# (ltl2cbf/driver.hpp), the simulator and the viewing libraries.
add_executable(ltl2cbf
  ltl2cbf/main.cpp
  ltl2cbf/output.cpp
  ltl2cbf/translate_command.cpp
  ltl2cbf/check_command.cpp
  ltl2cbf/compile_command.cpp
  ltl2cbf/inspect_command.cpp
  ltl2cbf/simulate_command.cpp
  ltl2cbf/sweep_command.cpp
  ltl2cbf/view_command.cpp
  ltl2cbf/dds_commands.cpp)
target_link_libraries(ltl2cbf PRIVATE ltl2cbf::compiler ltl2cbf::sim ltl2cbf::figures ltl2cbf::view ltl2cbf::dds CLI11::CLI11)
target_compile_definitions(ltl2cbf PRIVATE LTL2CBF_VERSION="${PROJECT_VERSION}")
set_target_properties(ltl2cbf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Linking the C++ runtime statically saves dynamic loading in every process:
# `ltl2cbf translate` is often called once per formula from scripts.
target_link_options(ltl2cbf PRIVATE -static-libstdc++ -static-libgcc)
