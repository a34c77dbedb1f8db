//! Board support for the board the cargo feature selects: the serial port the plant talks to,
//! and how a run ends.
//!
//! `qemu`: QEMU's mps2-an500 model, whose UART0 is an Arm CMSDK APB UART at 0x4000_4000
//! (QEMU hw/arm/mps2.c; registers in hw/char/cmsdk-apb-uart.c and Arm's CMSDK TRM): DATA at
//! 0x00, STATE at 0x04, CTRL at 0x08, BAUDDIV at 0x10. Runs end by semihosting SYS_EXIT,
//! which QEMU turns into its exit code.
//!
//! `stm32h743`: the same polled driver on USART3's registers, so that the image (and its
//! size) is the real one; the part's clock tree, pins and baud rate are not set up (they
//! need the hardware to be tested on), and a run's end parks the core.
#![allow(unsafe_code)]

use core::sync::atomic::{AtomicBool, Ordering};

use control_tick::text::Sink;

static UART_TAKEN: AtomicBool = AtomicBool::new(false);

/// Where a board's UART registers are and what their status bits mean.
struct Layout {
    base: usize,
    /// Register whose bits say whether a byte can be read or written.
    status: usize,
    /// Status bit: a received byte is waiting.
    rx_ready: u32,
    /// Status bit and the value it has when the transmitter can take a byte.
    tx_bit: u32,
    tx_ready_when_set: bool,
    rx_data: usize,
    tx_data: usize,
    /// Register writes that enable the port, in order.
    enable: [(usize, u32); 2],
}

/// QEMU mps2-an500 UART0 (CMSDK APB UART): STATE bit 0 is TX full, bit 1 RX full; CTRL
/// bit 0 enables TX, bit 1 RX; BAUDDIV must be at least 16 (the hardware minimum; QEMU does
/// not model the baud rate and ignores smaller values).
#[cfg(feature = "qemu")]
const LAYOUT: Layout = Layout {
    base: 0x4000_4000,
    status: 0x04,
    rx_ready: 1 << 1,
    tx_bit: 1 << 0,
    tx_ready_when_set: false,
    rx_data: 0x00,
    tx_data: 0x00,
    enable: [(0x10, 16), (0x08, 0b11)],
};

/// STM32H743 USART3 (RM0433; the ST-LINK virtual COM port on Nucleo-H743ZI boards): ISR at
/// 0x1C (bit 5 RXNE, bit 7 TXE), RDR 0x24, TDR 0x28, CR1 0x00 (UE bit 0, RE bit 2, TE bit 3).
/// Written from the reference manual and not run on hardware; the clock enable, the pins'
/// alternate function and BRR are not set up, so on a real part this port stays silent.
#[cfg(not(feature = "qemu"))]
const LAYOUT: Layout = Layout {
    base: 0x4000_4800,
    status: 0x1C,
    rx_ready: 1 << 5,
    tx_bit: 1 << 7,
    tx_ready_when_set: true,
    rx_data: 0x24,
    tx_data: 0x28,
    enable: [(0x00, 0), (0x00, (1 << 0) | (1 << 2) | (1 << 3))],
};

/// The serial port to the plant (polled: the control loop has nothing else to do while it
/// waits for a frame).
pub struct Uart(());

impl Uart {
    /// The port, enabled; `None` if it was already taken (there is one).
    pub fn take() -> Option<Self> {
        if UART_TAKEN.swap(true, Ordering::AcqRel) {
            return None;
        }
        let uart = Self(());
        for (offset, value) in LAYOUT.enable {
            uart.write_register(offset, value);
        }
        Some(uart)
    }

    fn read_register(&self, offset: usize) -> u32 {
        // SAFETY: `base + offset` is a 4-byte-aligned register of the UART block the board
        // maps at `base` (LAYOUT); it is device memory, so the access must be volatile, and a
        // read has no side effect other than the data register's (it consumes the byte, as
        // intended).
        unsafe { core::ptr::read_volatile((LAYOUT.base + offset) as *const u32) }
    }

    fn write_register(&self, offset: usize, value: u32) {
        // SAFETY: as in `read_register`; `Uart` is a singleton, so no one else writes here.
        unsafe { core::ptr::write_volatile((LAYOUT.base + offset) as *mut u32, value) }
    }

    /// The next received byte, if one is waiting (never blocks: the frame loop waits with a
    /// deadline, `firmware::deadline`).
    pub fn try_read(&mut self) -> Option<u8> {
        if self.read_register(LAYOUT.status) & LAYOUT.rx_ready == 0 {
            return None;
        }
        Some((self.read_register(LAYOUT.rx_data) & 0xFF) as u8)
    }

    /// Sends one byte, waiting until the transmitter can take it.
    pub fn write(&mut self, byte: u8) {
        while (self.read_register(LAYOUT.status) & LAYOUT.tx_bit != 0) != LAYOUT.tx_ready_when_set {
        }
        self.write_register(LAYOUT.tx_data, u32::from(byte));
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
