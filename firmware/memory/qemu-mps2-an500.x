/* QEMU mps2-an500 (Cortex-M7): code runs from ZBT SSRAM1 at 0x0 (4 MiB in QEMU), data from
   ZBT SSRAM2/3 at 0x2000_0000 (4 MiB). Both are sized here as the STM32H743's flash and
   DTCM, so an image that links for QEMU fits the real part's budget too. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 2M
  RAM   : ORIGIN = 0x20000000, LENGTH = 128K
}
