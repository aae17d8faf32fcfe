/* QEMU mps2-an386 (Cortex-M4F): 4 MiB SSRAM at 0x00000000 holds the code
   ("flash"), 4 MiB at 0x20000000 the data and the stack. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE sections.ld
