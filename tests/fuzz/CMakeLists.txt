# libFuzzer harnesses (clang only): configure with the "fuzz" preset, which
# builds every library with -fsanitize=fuzzer-no-link,address,undefined.
foreach(name fuzz_ltl fuzz_mission fuzz_plan)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ltl2cbf::compiler)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# Reading a run back (the viewer's --run), and the host executor's command
# path (what the Python module calls): they need the simulator's library.
foreach(name fuzz_run fuzz_step)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ltl2cbf::compiler ltl2cbf::sim)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE LTL2CBF_SPECS="${PROJECT_SOURCE_DIR}/specs")
endforeach()
