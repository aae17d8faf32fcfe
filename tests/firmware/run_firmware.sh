#!/usr/bin/env bash
# Builds examples/firmware for the Cortex-M4F, runs it in QEMU on both boards
# (mps2-an386 and netduinoplus2, an STM32F405) under a timeout, in double
# (software floating point) and in float (the FPU), and compares each run with
# the host:
#   double: the host's C++ run of the same loop: the same steps, cycles,
#           switching steps and proposition trace, controls within 1e-9;
#   float:  the same float C program on the host (HOST_FLOAT), line for line
#           (switching steps, the bits of every control, the trace); its
#           proposition trace is the double run's, and every safety literal
#           keeps its sign at every step.
# Then prints the firmware report: flash, RAM, stack high-water and
# instructions per control step for each board and precision, and fails when
# a build is over its flash or RAM budget.
# Usage: run_firmware.sh SOURCE_DIR BUILD_DIR HOST_REFERENCE HOST_FLOAT
set -euo pipefail
src=$1 build=$2 host=$3 host_float=$4
for tool in arm-none-eabi-g++ arm-none-eabi-gcc arm-none-eabi-size qemu-system-arm; do
  command -v "$tool" >/dev/null || { echo "missing $tool: run scripts/deps.sh" >&2; exit 1; }
done
cmake -S "$src/examples/firmware" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_TOOLCHAIN_FILE="$src/examples/firmware/arm-none-eabi.cmake" >/dev/null
cmake --build "$build" >/dev/null
"$host_float" > "$build/host_float.out"
summary() { grep -E '^(steps|cycles|switch|checksum|control_sum_e3|trace_length) ' "$1"; }
report=()
# board, precision, program
for run in "mps2-an386 double ltl2cbf_firmware.elf" "netduinoplus2 double ltl2cbf_firmware_netduinoplus2.elf" \
           "mps2-an386 float ltl2cbf_firmware_float.elf" "netduinoplus2 float ltl2cbf_firmware_float_netduinoplus2.elf"; do
  read -r board precision program <<< "$run"
  elf="$build/$program" out="$build/$board.$precision.out"
  rm -f "$out"
  # Semihosting output goes to a file chardev (stdio is unreliable when it is not a terminal).
  timeout 600 qemu-system-arm -M "$board" -display none -serial none -monitor none \
    -chardev file,id=semihosting,path="$out" \
    -semihosting-config enable=on,target=native,chardev=semihosting \
    -icount shift=0 -kernel "$elf" < /dev/null || { echo "$board ($precision): the firmware failed" >&2; cat "$out" >&2; exit 1; }
  grep -qx "precision $precision" "$out" || { echo "$program does not report precision $precision" >&2; exit 1; }
  if [ "$precision" = double ]; then compare=("$host" "$out"); else compare=("$host" --float "$out" "$build/host_float.out"); fi
  if ! "${compare[@]}" > "$build/$board.$precision.host"; then
    cat "$build/$board.$precision.host" >&2
    echo "$board ($precision): firmware and host runs differ" >&2
    exit 1
  fi
  read -r text data bss _ < <(arm-none-eabi-size "$elf" | tail -1)
  stack=$(awk '/^stack_high_water_bytes/ { print $2 }' "$out")
  instructions=$(awk '/^instructions_per_step/ { print $2 }' "$out")
  echo "$board, $precision ($program): $(tail -1 "$build/$board.$precision.host")"
  echo "firmware matches the host run:"
  summary "$out" | sed 's/^/  /'
  report+=("$(printf '%-14s %-7s %12s %11s %10s %22s' "$board" "$precision" "$((text + data))" "$((data + bss))" \
    "$stack" "$instructions")")
  # The budgets, asserted: 32 KiB of flash for double (the runtime issue's),
  # 16 KiB for float (the firmware issue's), and 8 KiB of RAM including the
  # stack for both; for float, at most 5 000 instructions per control step
  # (the firmware issue's). Sizes are deterministic, and so is the count:
  # QEMU's -icount makes time a count of instructions (no timing).
  flash_max=32768 instructions_max=
  if [ "$precision" = float ]; then flash_max=16384 instructions_max=5000; fi
  if [ $((text + data)) -gt $flash_max ] || [ $((data + bss)) -gt 8192 ]; then
    echo "$board ($precision): over budget: flash $((text + data)) bytes (max $flash_max), RAM $((data + bss)) bytes (max 8192)" >&2
    exit 1
  fi
  case $instructions in ''|*[!0-9]*) echo "$board ($precision): no instructions_per_step in the output" >&2; exit 1 ;; esac
  if [ -n "$instructions_max" ] && [ "$instructions" -gt "$instructions_max" ]; then
    echo "$board ($precision): $instructions instructions per control step (max $instructions_max)" >&2
    exit 1
  fi
done
echo
echo "firmware report (flash = text + data; RAM = data + bss, including the 2 KiB stack)"
printf '%-14s %-7s %12s %11s %10s %22s\n' board scalar "flash (B)" "RAM (B)" "stack (B)" "instructions per step"
printf '%s\n' "${report[@]}"
