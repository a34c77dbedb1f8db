//! Locating an event inside a sub-step: the sub-step re-taken at a shorter length until a
//! scalar of the state (the guard h_R, a trailing foot's normal force) crosses zero.

use controller::biped::{BipedState, DynamicsError};

/// The sub-step length s in (0, h] at which `value` crosses zero from above, by Illinois
/// (modified regula falsi) on s ↦ `value`(`step`(s)), and the state there: the guard h_R,
/// and the trailing foot's normal force at its lift-off. `step`(s) is the RK4 step of
/// length s from the sub-step's start, `end` = `step`(h) with values [f0, f1] at its two
/// ends (f0 ≥ 0 > f1).
pub(super) fn locate_crossing(
    h: f64,
    [f0, f1]: [f64; 2],
    end: BipedState,
    step: impl Fn(f64) -> Result<BipedState, DynamicsError>,
    value: impl Fn(&BipedState) -> Result<f64, DynamicsError>,
) -> Result<(f64, BipedState), DynamicsError> {
    let (mut a, mut fa, mut b, mut fb) = (0.0, f0, h, f1);
    let mut side = 0;
    let mut state_b = end;
    while b - a > 1e-12 {
        let s = (a * fb - b * fa) / (fb - fa);
        let s = if s > a && s < b { s } else { 0.5 * (a + b) };
        let trial = step(s)?;
        let fs = value(&trial)?;
        if fs == 0.0 {
            return Ok((s, trial));
        }
        if fs < 0.0 {
            (b, fb, state_b) = (s, fs, trial);
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            (a, fa) = (s, fs);
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
    }
    Ok((b, state_b))
}
