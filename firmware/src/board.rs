//! Board support for the board the cargo feature selects: the serial port the plant talks to,
//! and how a run ends.
//!
//! `qemu`: QEMU's mps2-an500 model, whose UART0 is an Arm CMSDK APB UART at 0x4000_4000
//! (QEMU hw/arm/mps2.c; registers in hw/char/cmsdk-apb-uart.c and Arm's CMSDK TRM): DATA at
//! 0x00, STATE at 0x04 (bit 0 TX full, bit 1 RX full), CTRL at 0x08 (bit 0 TX enable, bit 1
//! RX enable), BAUDDIV at 0x10 (at least 16). Runs end by semihosting SYS_EXIT, which QEMU
//! turns into its exit code.
//!
//! `stm32h743`: the memory layout only. Its USART, pins and clock tree are not written (they
//! need the hardware to be tested on); on that build the serial port never delivers a byte
//! and a run's end parks the core.
#![allow(unsafe_code)]

use core::sync::atomic::{AtomicBool, Ordering};

use control_tick::text::Sink;

static UART_TAKEN: AtomicBool = AtomicBool::new(false);

/// The serial port to the plant (blocking, polled: the control loop has nothing else to do
/// while it waits for a state).
pub struct Uart {
    #[cfg(feature = "qemu")]
    base: usize,
}

#[cfg(feature = "qemu")]
mod cmsdk {
    pub const UART0: usize = 0x4000_4000;
    pub const DATA: usize = 0x00;
    pub const STATE: usize = 0x04;
    pub const CTRL: usize = 0x08;
    pub const BAUDDIV: usize = 0x10;
    pub const STATE_TX_FULL: u32 = 1 << 0;
    pub const STATE_RX_FULL: u32 = 1 << 1;
    pub const CTRL_TX_ENABLE: u32 = 1 << 0;
    pub const CTRL_RX_ENABLE: u32 = 1 << 1;
    /// The hardware minimum; QEMU does not model the baud rate and ignores smaller values.
    pub const MIN_BAUDDIV: u32 = 16;
}

impl Uart {
    /// The port, enabled; `None` if it was already taken (there is one).
    pub fn take() -> Option<Self> {
        if UART_TAKEN.swap(true, Ordering::AcqRel) {
            return None;
        }
        #[cfg(feature = "qemu")]
        {
            let uart = Self { base: cmsdk::UART0 };
            uart.write_register(cmsdk::BAUDDIV, cmsdk::MIN_BAUDDIV);
            uart.write_register(cmsdk::CTRL, cmsdk::CTRL_TX_ENABLE | cmsdk::CTRL_RX_ENABLE);
            Some(uart)
        }
        #[cfg(not(feature = "qemu"))]
        Some(Self {})
    }

    #[cfg(feature = "qemu")]
    fn read_register(&self, offset: usize) -> u32 {
        // SAFETY: `base + offset` is a 4-byte-aligned register of the UART0 block that this
        // board maps at `base`; it is device memory, so the access must be volatile, and
        // reads have no side effect other than DATA's (the byte is consumed, as intended).
        unsafe { core::ptr::read_volatile((self.base + offset) as *const u32) }
    }

    #[cfg(feature = "qemu")]
    fn write_register(&self, offset: usize, value: u32) {
        // SAFETY: as in `read_register`; `Uart` is a singleton, so no one else writes here.
        unsafe { core::ptr::write_volatile((self.base + offset) as *mut u32, value) }
    }

    /// Waits for and returns the next received byte.
    pub fn read(&mut self) -> u8 {
        #[cfg(feature = "qemu")]
        {
            while self.read_register(cmsdk::STATE) & cmsdk::STATE_RX_FULL == 0 {}
            (self.read_register(cmsdk::DATA) & 0xFF) as u8
        }
        #[cfg(not(feature = "qemu"))]
        loop {
            cortex_m::asm::wfi();
        }
    }

    /// Sends one byte, waiting while the transmitter is full.
    pub fn write(&mut self, byte: u8) {
        #[cfg(feature = "qemu")]
        {
            while self.read_register(cmsdk::STATE) & cmsdk::STATE_TX_FULL != 0 {}
            self.write_register(cmsdk::DATA, u32::from(byte));
        }
        #[cfg(not(feature = "qemu"))]
        let _ = byte;
    }

    /// Sends every byte of `bytes`.
    pub fn write_all(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write(b);
        }
    }
}

impl Sink for Uart {
    fn put(&mut self, byte: u8) {
        self.write(byte);
    }
}

/// Ends the run: QEMU exits with status 0 (`success`) or 1. Never returns.
pub fn exit(success: bool) -> ! {
    #[cfg(feature = "qemu")]
    {
        use cortex_m_semihosting::debug;
        debug::exit(if success {
            debug::EXIT_SUCCESS
        } else {
            debug::EXIT_FAILURE
        });
    }
    #[cfg(not(feature = "qemu"))]
    let _ = success;
    loop {
        cortex_m::asm::wfi();
    }
}
