cmake_minimum_required(VERSION 3.25)
project(ltl2cbf VERSION 0.1.0 LANGUAGES CXX)

# The runtime builds on its own (firmware builds take only runtime/); the
# compiler and its CLI are host-side and optional.
option(LTL2CBF_BUILD_COMPILER "Build the mission compiler and the ltl2cbf CLI" ON)
option(LTL2CBF_BUILD_TESTS "Build the GoogleTest suite and benchmarks" OFF)
option(LTL2CBF_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LTL2CBF_FUZZ "Build the libFuzzer harnesses (clang), everything instrumented" OFF)
option(LTL2CBF_BUILD_PYTHON "Build the Python module (pybind11; with the sanitizers too, not for fuzzing)" ON)

if(LTL2CBF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LTL2CBF_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings: stated once, on for every target of the project (libraries, the
# CLI, the Python module, the grammar, the tests).
add_compile_options(-Wall -Wextra)
# GCC 12 reports impossible overlaps in std::string's inlined copies at -O2
# (GCC bug 105651, a false positive in libstdc++'s code, not ours).
add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_subdirectory(runtime)

if(LTL2CBF_BUILD_COMPILER)
  find_package(Boost 1.74 REQUIRED)
  find_package(CGAL REQUIRED)
  find_package(nlohmann_json 3.10 REQUIRED)   # plan files
  find_package(CLI11 2.1 REQUIRED)            # the command line
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)  # simulation figures
  pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)   # the viewer's automaton layout (Graphviz)
  if(LTL2CBF_BUILD_PYTHON AND NOT LTL2CBF_FUZZ)
    # Debian's interpreter, the one python3-numpy and rps's packages are for
    # (a pyenv or venv python3 earlier on PATH would lack them).
    if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
      set(Python_EXECUTABLE /usr/bin/python3)
    endif()
    set(PYBIND11_FINDPYTHON ON)
    find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
    find_package(pybind11 2.6 CONFIG REQUIRED)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static libraries link into the module
  endif()
  add_subdirectory(grammar)
  add_subdirectory(compiler)
  add_subdirectory(sim)
  add_subdirectory(dds)
  add_subdirectory(view)
  add_subdirectory(tools)
  if(LTL2CBF_BUILD_PYTHON AND NOT LTL2CBF_FUZZ)
    add_subdirectory(python)
  endif()
endif()

# The package: `cmake --install build --prefix P` installs the CLI, the
# runtime's headers (and its host part's), the compiler library (with the
# grammar) and the simulator (with the sparse QP), and a package config, so
# that find_package(ltl2cbf) gives ltl2cbf::runtime (header-only, Eigen
# only), ltl2cbf::compiler, ltl2cbf::sim and ltl2cbf::dds (the controller on ROS 2's DDS).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY runtime/include/ltl2cbf_rt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(ltl2cbf_exported ltl2cbf_runtime)
if(LTL2CBF_BUILD_COMPILER)
  # The figures (Cairo) and the viewer (view/) stay inside the CLI: not installed.
  install(DIRECTORY runtime/host/include/ltl2cbf_rt compiler/include/ltl2cbf grammar/include/ltl2cbf
                    sim/include/ltl2cbf dds/include/ltl2cbf DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS ltl2cbf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  list(APPEND ltl2cbf_exported ltl2cbf_runtime_host ltl2cbf_grammar ltl2cbf_compiler ltl2cbf_sparse_qp ltl2cbf_sim
       ltl2cbf_dds)
endif()
install(TARGETS ${ltl2cbf_exported} EXPORT ltl2cbfTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(ltl2cbf_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/ltl2cbf)
install(EXPORT ltl2cbfTargets NAMESPACE ltl2cbf:: DESTINATION ${ltl2cbf_cmake_dir})
set(LTL2CBF_WITH_COMPILER ${LTL2CBF_BUILD_COMPILER})
configure_package_config_file(cmake/ltl2cbfConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ltl2cbfConfig.cmake
                              INSTALL_DESTINATION ${ltl2cbf_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ltl2cbfConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ltl2cbfConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ltl2cbfConfigVersion.cmake
        DESTINATION ${ltl2cbf_cmake_dir})

if(LTL2CBF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LTL2CBF_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
