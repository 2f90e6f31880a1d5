/* QEMU mps2-an500 (Cortex-M7), as QEMU 7.2 maps it ("info mtree"):
 * ZBT SSRAM1 4 MiB at 0x0 holds code and read-only data (QEMU loads the
 * ELF there and reads the vector table from 0x0); ZBT SSRAM2&3 4 MiB at
 * 0x20000000 holds the stack, .data and .bss. Both are mirrored 4 MiB
 * higher, so neither region may grow past 4 MiB.
 *
 * No heap: nothing here defines `end`/`_end` or reserves a heap, so
 * newlib's _sbrk, and with it malloc, cannot link.
 *
 * The stack sits at the bottom of RAM, below everything else, so an
 * overflow leaves RAM into the reserved space under it, which the start-up
 * code makes a no-access MPU region (QEMU would otherwise ignore those
 * writes), instead of silently overwriting .bss. */

MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(Reset_Handler)

vigil_stack_size_bytes = 64K;

SECTIONS
{
  .isr_vector :
  {
    KEEP(*(.isr_vector))
  } > CODE

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > CODE

  /* libgcc's unwind tables; present even with -fno-exceptions. */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > CODE
  .ARM.exidx :
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > CODE

  /* Static constructors, run by Reset_Handler before main. */
  .init_array :
  {
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > CODE

  /* main never returns into destructors: the image exits through
   * semihosting. Kept only so stray entries are visible in the map. */
  .fini_array : { KEEP(*(SORT(.fini_array.*))) KEEP(*(.fini_array)) } > CODE

  .stack (NOLOAD) :
  {
    __stack_bottom = .;
    . += vigil_stack_size_bytes;
    __stack_top = .;
  } > RAM

  .data :
  {
    . = ALIGN(8);
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(8);
    __data_end = .;
  } > RAM AT > CODE
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(8);
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > RAM

  /* The guard (startup.cpp) is the 16 MiB below the stack: a PMSAv7
   * region is aligned to its size. */
  ASSERT(__stack_bottom == ORIGIN(RAM), "the stack must be at the bottom of RAM, above the MPU guard")
  ASSERT(__stack_bottom % 16M == 0, "the MPU guard below the stack must be aligned to 16 MiB")
}
