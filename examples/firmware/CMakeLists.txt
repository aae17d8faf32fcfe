# The firmware example: a separate CMake project for arm-none-eabi. A C main
# (main.c, mission_loop.c) over the generated C interface of the paper's plan
# (generated/paper/ltl2cbf_paper.h in double, generated/paper_float/ in float),
# whose implementation file is the only C++.
#   cmake -S examples/firmware -B build/firmware -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=examples/firmware/arm-none-eabi.cmake
#   cmake --build build/firmware
#   qemu-system-arm -M mps2-an386 -nographic -semihosting-config enable=on,target=native \
#                   -icount shift=0 -kernel build/firmware/ltl2cbf_firmware.elf   (or _float.elf)
# (tests/firmware/run_firmware.sh does this and compares with the host.)
cmake_minimum_required(VERSION 3.25)
project(ltl2cbf_firmware C CXX)

find_path(EIGEN_INCLUDE Eigen/Core PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH REQUIRED)
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

# One program, two boards: QEMU's mps2-an386 (ltl2cbf_firmware*.elf) and
# netduinoplus2, an STM32F405 (ltl2cbf_firmware*_netduinoplus2.elf); only the
# memory map (the linker script) differs. Two precisions: double (software
# floating point: the M4F's FPU has single precision only) over
# generated/paper, float on the FPU over generated/paper_float.
function(ltl2cbf_firmware name linker_script generated)
  add_executable(${name} main.c mission_loop.c ${ROOT}/generated/${generated}/ltl2cbf_paper.cpp)
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
    CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ROOT}/runtime/include
    ${ROOT}/generated/${generated})
  target_include_directories(${name} SYSTEM PRIVATE ${EIGEN_INCLUDE})
  target_compile_definitions(${name} PRIVATE EIGEN_NO_MALLOC EIGEN_NO_DEBUG)
  target_compile_options(${name} PRIVATE -Os -fno-math-errno -ffp-contract=off -ffunction-sections -fdata-sections
    -Wall -Wextra $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>)
  target_link_options(${name} PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/${linker_script} -L${CMAKE_CURRENT_SOURCE_DIR}
    -nostartfiles
    --specs=nano.specs -Wl,--gc-sections -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map)
  set_target_properties(${name} PROPERTIES
    LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${linker_script};${CMAKE_CURRENT_SOURCE_DIR}/sections.ld")
endfunction()
ltl2cbf_firmware(ltl2cbf_firmware.elf mps2_an386.ld paper)
ltl2cbf_firmware(ltl2cbf_firmware_netduinoplus2.elf netduinoplus2.ld paper)
ltl2cbf_firmware(ltl2cbf_firmware_float.elf mps2_an386.ld paper_float)
ltl2cbf_firmware(ltl2cbf_firmware_float_netduinoplus2.elf netduinoplus2.ld paper_float)
