# libFuzzer harnesses (clang only): configure with the "fuzz" preset, which
# builds every library with -fsanitize=fuzzer-no-link,address,undefined.
foreach(name fuzz_ltl fuzz_mission fuzz_plan)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ltl2cbf::compiler)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
