/* QEMU mps2-an386 (Cortex-M4F): 4 MiB SSRAM at 0x00000000 holds the code
   ("flash"), 4 MiB at 0x20000000 the data and a 2.5 KiB stack (the high-water mark is ~1.7 KiB: the executor,
   ~5 KiB with its collision and speed rows, is in the C interface's static storage, in .bss). */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
ENTRY(reset_handler)
SECTIONS
{
  .text : {
    KEEP(*(.vectors))
    *(.text*)
    *(.rodata*)
    . = ALIGN(4);
  } > FLASH
  .ARM.exidx : { *(.ARM.exidx*) } > FLASH
  _sidata = LOADADDR(.data);
  .data : {
    _sdata = .;
    *(.data*)
    . = ALIGN(4);
    _edata = .;
  } > RAM AT > FLASH
  .bss (NOLOAD) : {
    _sbss = .;
    *(.bss*)
    *(COMMON)
    . = ALIGN(4);
    _ebss = .;
  } > RAM
  .stack (NOLOAD) : {
    . = ALIGN(8);
    _stack_bottom = .;
    . = . + 2560;
    _stack_top = .;
  } > RAM
}
