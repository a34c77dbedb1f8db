/* STM32H743 (Cortex-M7, 480 MHz, FPU-DP): 2 MiB flash in two banks at 0x0800_0000; the
   control loop's RAM is the 128 KiB DTCM at 0x2000_0000 (zero wait states, not behind the
   D-cache). AXI SRAM (512 KiB at 0x2400_0000), SRAM1-4 and the ITCM (64 KiB at 0x0) are
   not used. */
MEMORY
{
  FLASH : ORIGIN = 0x08000000, LENGTH = 2M
  RAM   : ORIGIN = 0x20000000, LENGTH = 128K
}
