#!/usr/bin/env bash
# Builds examples/firmware for the Cortex-M4F, runs it in QEMU (mps2-an386)
# under a timeout, and compares its summary with the host's run of the same
# loop: the same steps, cycles, switching steps and control checksum.
# Prints the firmware's sizes and measurements.
# Usage: run_firmware.sh SOURCE_DIR BUILD_DIR HOST_REFERENCE_BINARY
set -euo pipefail
src=$1 build=$2 host=$3
for tool in arm-none-eabi-g++ arm-none-eabi-size qemu-system-arm; do
  command -v "$tool" >/dev/null || { echo "missing $tool: run scripts/deps.sh" >&2; exit 1; }
done
cmake -S "$src/examples/firmware" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_TOOLCHAIN_FILE="$src/examples/firmware/arm-none-eabi.cmake" >/dev/null
cmake --build "$build" >/dev/null
elf="$build/ltl2cbf_firmware.elf"
rm -f "$build/firmware.out"
# Semihosting output goes to a file chardev (stdio is unreliable when it is not a terminal).
timeout 600 qemu-system-arm -M mps2-an386 -display none -serial none -monitor none \
  -chardev file,id=semihosting,path="$build/firmware.out" \
  -semihosting-config enable=on,target=native,chardev=semihosting \
  -icount shift=0 -kernel "$elf" < /dev/null
summary() { grep -E '^(steps|cycles|switch|checksum|control_sum_e6) ' "$1"; }
if ! "$host" "$build/firmware.out" > "$build/host.out"; then
  cat "$build/host.out" >&2
  echo "firmware and host runs differ" >&2
  exit 1
fi
tail -1 "$build/host.out"
read -r text data bss _ < <(arm-none-eabi-size "$elf" | tail -1)
stack=$(awk '/^stack_high_water_bytes/ { print $2 }' "$build/firmware.out")
echo "firmware matches the host run:"
summary "$build/firmware.out" | sed 's/^/  /'
echo "flash (text + data): $((text + data)) bytes"
echo "RAM (data + bss, with its 2.5 KiB stack): $((data + bss)) bytes; stack high-water $stack bytes"
grep '^instructions_per_step' "$build/firmware.out" | sed 's/^/  /'
# The budget a robot's microcontroller gives us (the runtime issue's):
# 32 KiB of flash, 8 KiB of RAM including the stack.
if [ $((text + data)) -gt 32768 ] || [ $((data + bss)) -gt 8192 ]; then
  echo "over budget: flash $((text + data)) bytes (max 32768), RAM $((data + bss)) bytes (max 8192)" >&2
  exit 1
fi
