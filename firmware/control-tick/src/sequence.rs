//! The fixed test sequence of states that the golden run, the on-target measurements and the
//! HIL test all use, computed the same way on the MCU and the host.
//!
//! Owns the sequence's definition only: the thesis's initial configuration held as q⁺, with
//! every joint swinging about it sinusoidally (amplitudes up to 0.1 rad, periods of 0.3–0.7 s)
//! so that the QP's active set changes along the way. The swing knee swings about a posture
//! bent 0.5 rad further, which keeps the swing sole off the ground: about the printed q0 it
//! would dip 2.6 cm in, outside the controller's domain, and those ticks would be held.

use controller::biped::thesis_initial_configuration;

use crate::State;

/// Ankle height of the default model's foot, m: the stance ankle's p_z.
const ANKLE_HEIGHT: f64 = 0.0508;
/// Control period, s.
pub const PERIOD: f64 = 1e-3;
const AMPLITUDE: [f64; 6] = [0.06, 0.1, 0.05, 0.08, 0.1, 0.04];
const OMEGA: [f64; 6] = [9.0, 14.0, 11.0, 20.0, 17.0, 13.0];
const PHASE: [f64; 6] = [0.0, 1.0, 2.0, 0.5, 1.5, 2.5];
/// Offset of each joint's swing centre from q0, rad.
const OFFSET: [f64; 6] = [0.0, 0.0, 0.0, 0.0, 0.5, 0.0];

/// State number `k` of the sequence (time k ms, step k / 400).
#[must_use]
pub fn state(k: u32) -> State {
    let q0: [f64; 9] = thesis_initial_configuration(ANKLE_HEIGHT).into();
    let t = f64::from(k) * PERIOD;
    let mut q = q0;
    let mut qd = [0.0; 9];
    for i in 0..6 {
        let arg = OMEGA[i] * t + PHASE[i];
        q[3 + i] += OFFSET[i] + AMPLITUDE[i] * libm::sin(arg);
        qd[3 + i] = AMPLITUDE[i] * OMEGA[i] * libm::cos(arg);
    }
    State {
        time: t,
        q,
        qd,
        step: k / 400,
        q_plus: q0,
    }
}
