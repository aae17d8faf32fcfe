/* The sections both boards share; each board's script gives its MEMORY and
   includes this. The stack: 2 KiB (the high-water mark is 1.2 KiB in double:
   the executor, ~5 KiB with its collision and speed rows in double, 3 KiB in
   float, is in the C interface's static storage, in .bss, and so is the
   loop's summary). */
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
    . = . + 2048;
    _stack_top = .;
  } > RAM
}
