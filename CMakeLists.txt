cmake_minimum_required(VERSION 3.25)
project(ltl2cbf VERSION 0.1.0 LANGUAGES CXX)

# The runtime builds on its own (firmware builds take only runtime/); the
# compiler and its CLI are host-side and optional.
option(LTL2CBF_BUILD_COMPILER "Build the mission compiler and the ltl2cbf CLI" ON)
option(LTL2CBF_BUILD_TESTS "Build the GoogleTest suite and benchmarks" OFF)
option(LTL2CBF_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LTL2CBF_FUZZ "Build the libFuzzer harnesses (clang), everything instrumented" OFF)
option(LTL2CBF_BUILD_PYTHON "Build the Python module (pybind11; not with sanitizers)" ON)

if(LTL2CBF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LTL2CBF_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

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
  if(LTL2CBF_BUILD_PYTHON AND NOT LTL2CBF_SANITIZE AND NOT LTL2CBF_FUZZ)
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
  if(LTL2CBF_BUILD_PYTHON AND NOT LTL2CBF_SANITIZE AND NOT LTL2CBF_FUZZ)
    add_subdirectory(python)
  endif()
endif()

if(LTL2CBF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LTL2CBF_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
