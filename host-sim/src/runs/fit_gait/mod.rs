//! `host-sim fit-gait`: refit the human-inspired gait (v_hip and the α of the four fitted
//! outputs) to the model near the human curves, so that the CLF-CBF-QP walks (SPEC
//! section 7). This module grows with the port of the investigation (`h-gait`): first the
//! perfect-tracking motion on the controller's model ([`motion`]), then the problem on it
//! ([`constraints`]: variables, cost, every constraint group), and the search
//! ([`optimise`]: SLSQP, seeded multistart, continuation in the torque bound); the
//! controller's parameters chosen for a fitted gait ([`boundary`]: f_l, f_u; [`tuning`]:
//! γ, V_max, ε, p), and what the README shows of it ([`report`]).

pub mod boundary;
pub mod constraints;
pub mod motion;
pub mod optimise;
pub mod report;
pub mod tuning;

use controller::walking::{CanonicalWalkingFunction, Gait};

/// The fit's default starting point (the investigation's `gaits/template.gait.toml`): a
/// hand-made small asymmetric step at 0.18 m/s, the hip moving from about −0.02 to
/// +0.09 m over the sole, the stance knee 0.30 → 0.19, the swing knee 0.19 → bump → 0.30
/// so both legs have equal heights at both double-support instants, the torso upright. It
/// is not a human fit; the fit pulls it to the human curves.
pub const TEMPLATE: Gait = Gait {
    v_hip: 0.18,
    step_time: 0.6,
    outputs: [
        CanonicalWalkingFunction {
            alpha: [0.055, 5.236, 0.05, 0.0, 0.245],
        },
        CanonicalWalkingFunction {
            alpha: [-0.25, 10.472, 0.1, 0.97, 0.44],
        },
        CanonicalWalkingFunction {
            alpha: [0.0678, 5.236, 0.0, 0.0, 0.0488],
        },
        CanonicalWalkingFunction {
            alpha: [0.0, 10.0, 0.0, 0.0, 0.0],
        },
        CanonicalWalkingFunction::ZERO,
    ],
};
