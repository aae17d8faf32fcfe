# The firmware example: a separate CMake project for arm-none-eabi. A C main
# (main.c, mission_loop.c) over the generated C interface of the paper's plan
# (generated/paper/ltl2cbf_paper.h), whose implementation file is the only C++.
#   cmake -S examples/firmware -B build/firmware -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=examples/firmware/arm-none-eabi.cmake
#   cmake --build build/firmware
#   qemu-system-arm -M mps2-an386 -nographic -semihosting-config enable=on,target=native \
#                   -icount shift=0 -kernel build/firmware/ltl2cbf_firmware.elf
# (tests/firmware/run_firmware.sh does this and compares with the host.)
cmake_minimum_required(VERSION 3.25)
project(ltl2cbf_firmware C CXX)

find_path(EIGEN_INCLUDE Eigen/Core PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH REQUIRED)
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

add_executable(ltl2cbf_firmware.elf main.c mission_loop.c ${ROOT}/generated/paper/ltl2cbf_paper.cpp)
set_target_properties(ltl2cbf_firmware.elf PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(ltl2cbf_firmware.elf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ROOT}/runtime/include
  ${ROOT}/generated/paper)
target_include_directories(ltl2cbf_firmware.elf SYSTEM PRIVATE ${EIGEN_INCLUDE})
target_compile_definitions(ltl2cbf_firmware.elf PRIVATE EIGEN_NO_MALLOC EIGEN_NO_DEBUG)
target_compile_options(ltl2cbf_firmware.elf PRIVATE -Os -ffp-contract=off -ffunction-sections -fdata-sections
  -Wall -Wextra $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>)
target_link_options(ltl2cbf_firmware.elf PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld -nostartfiles
  --specs=nano.specs -Wl,--gc-sections -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/ltl2cbf_firmware.map)
set_target_properties(ltl2cbf_firmware.elf PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
