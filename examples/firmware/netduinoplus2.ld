/* QEMU netduinoplus2 (STM32F405, Cortex-M4F): 1 MiB of flash at 0x08000000
   (aliased at 0, where the core reads its vector table) holds the code, 128
   KiB of SRAM at 0x20000000 the data and the stack. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}
INCLUDE sections.ld
