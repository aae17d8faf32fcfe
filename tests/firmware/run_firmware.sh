#!/usr/bin/env bash
# Builds examples/firmware for the Cortex-M4F, runs it in QEMU on both boards
# (mps2-an386 and netduinoplus2, an STM32F405) under a timeout, and compares
# each board's summary with the host's run of the same loop: the same steps,
# cycles, switching steps and controls. Prints each board's sizes and
# measurements.
# Usage: run_firmware.sh SOURCE_DIR BUILD_DIR HOST_REFERENCE_BINARY
set -euo pipefail
src=$1 build=$2 host=$3
for tool in arm-none-eabi-g++ arm-none-eabi-gcc arm-none-eabi-size qemu-system-arm; do
  command -v "$tool" >/dev/null || { echo "missing $tool: run scripts/deps.sh" >&2; exit 1; }
done
cmake -S "$src/examples/firmware" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_TOOLCHAIN_FILE="$src/examples/firmware/arm-none-eabi.cmake" >/dev/null
cmake --build "$build" >/dev/null
summary() { grep -E '^(steps|cycles|switch|checksum|control_sum_e6) ' "$1"; }
# board, program
for run in "mps2-an386 ltl2cbf_firmware.elf" "netduinoplus2 ltl2cbf_firmware_netduinoplus2.elf"; do
  read -r board program <<< "$run"
  elf="$build/$program" out="$build/$board.out"
  rm -f "$out"
  # Semihosting output goes to a file chardev (stdio is unreliable when it is not a terminal).
  timeout 600 qemu-system-arm -M "$board" -display none -serial none -monitor none \
    -chardev file,id=semihosting,path="$out" \
    -semihosting-config enable=on,target=native,chardev=semihosting \
    -icount shift=0 -kernel "$elf" < /dev/null || { echo "$board: the firmware failed" >&2; cat "$out" >&2; exit 1; }
  if ! "$host" "$out" > "$build/$board.host"; then
    cat "$build/$board.host" >&2
    echo "$board: firmware and host runs differ" >&2
    exit 1
  fi
  read -r text data bss _ < <(arm-none-eabi-size "$elf" | tail -1)
  stack=$(awk '/^stack_high_water_bytes/ { print $2 }' "$out")
  echo "$board ($program): $(tail -1 "$build/$board.host")"
  echo "firmware matches the host run:"
  summary "$out" | sed 's/^/  /'
  echo "flash (text + data): $((text + data)) bytes"
  echo "RAM (data + bss, with its 2.5 KiB stack): $((data + bss)) bytes; stack high-water $stack bytes"
  grep '^instructions_per_step' "$out" | sed 's/^/  /'
  # The budget a robot's microcontroller gives us (the runtime issue's):
  # 32 KiB of flash, 8 KiB of RAM including the stack.
  if [ $((text + data)) -gt 32768 ] || [ $((data + bss)) -gt 8192 ]; then
    echo "$board: over budget: flash $((text + data)) bytes (max 32768), RAM $((data + bss)) bytes (max 8192)" >&2
    exit 1
  fi
done
