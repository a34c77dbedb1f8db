//! The landing band's constraints ([`Limits::landing_band`]): a landing anywhere within a
//! height of the nominal ground, above it (a step up, met while the sole descends) or below
//! (a step down, met past the guard), asked of the perfect-tracking step carried on before
//! and after its guard. Owns the band's levels, the step-up clearance and the instants past
//! the guard; the stance foot's limits there are [`super::stance_limits`]'s.

use controller::walking::Gait;

use super::{Constraints, FAILED, Limits, landing_impulse, stance_limits};
use crate::runs::fit_gait::motion::{Instant, Motion, StepAnalysis, bisect};

/// Levels of the landing band ([`Limits::landing_band`]) checked on each side of the
/// nominal ground.
pub const BAND_POINTS: usize = 4;

/// Longest search for a level of the landing band from the guard, s.
pub const BAND_HORIZON: f64 = 0.3;

/// The step-up clearance's grid, in instants per interval of the samples.
pub const STEP_UP_DENSITY: usize = 4;

/// How far the swing heel and toe keep from a step up the landing band's height, m.
pub const BAND_CLEARANCE: f64 = 0.005;

/// Instants past the guard, down to the band's lowest level, at which the stance foot's
/// limits are checked.
pub const LATE_SAMPLES: usize = 6;

/// The landing band's groups ([`Limits::landing_band`]): the swing heel and toe clear a
/// step up as high as the band, the sole descends through every level of ±band at the
/// touchdown rate, a landing at each level is an impact inside the friction cone, and past
/// the guard, down to the lowest level, the stance foot keeps its limits
/// ([`stance_limits`]). A band of 0 asks nothing: every value is a constant 1 (a step that
/// did not form: failed), so the vector's length and the optimiser's problem keep their shape.
pub(super) fn landing_band(
    c: &mut Constraints,
    motion: &Motion,
    gait: &Gait,
    step: &StepAnalysis,
    s: &Limits,
) {
    let tg = step.duration;
    let first = c.groups.len();
    let grid = (STEP_UP_DENSITY * step.samples.len().saturating_sub(1)).saturating_sub(1);
    let past_guard = format!("past the guard to −{} m: ", s.landing_band);
    if s.landing_band <= 0.0 || !tg.is_finite() {
        let value = if tg.is_finite() { 1.0 } else { FAILED };
        landing_groups(
            c,
            s,
            &vec![value; 2 * grid + 2],
            &[value; 2 * BAND_POINTS],
            &[value; 6 * BAND_POINTS],
        );
        stance_limits(
            c,
            motion,
            s,
            &vec![step.touchdown; LATE_SAMPLES],
            &past_guard,
            "",
        );
        for g in &mut c.groups[first..] {
            g.values.fill(value);
        }
        return;
    }
    // Half a step, but never more than the band takes to cross at a crawl (a trial step of
    // the search can be seconds long).
    let horizon = (0.5 * tg).min(BAND_HORIZON);
    let levels = (1..=BAND_POINTS).flat_map(|k| {
        let h = s.landing_band * k as f64 / BAND_POINTS as f64;
        [h, -h]
    });
    let mut rates = Vec::new();
    let mut impulses = Vec::new();
    let mut deepest = tg;
    let mut top = tg;
    let mut shortest = step.length;
    for level in levels {
        let at = motion.level_crossing(gait, step.start, &step.timing, tg, level, horizon);
        if level < 0.0 {
            deepest = deepest.max(at.t);
        }
        let x = motion.instant(gait, step.start, at.t, &step.timing);
        if level > 0.0 && at.t < top {
            (top, shortest) = (at.t, x.x_foot);
        }
        rates.push((-x.h_r_rate - s.touchdown_rate) / 0.03 - at.miss / 0.005);
        impulses.extend(landing_impulse(motion, gait, &x, s));
    }
    // A step up's edge lies under the middle of the stance sole (the plant's tiles): each
    // swing corner keeps out of the quadrant ahead of it and below its top, by its distance
    // to that quadrant, until the sole comes down onto the step at T₊. Asked, the edge is
    // moved back by how much shorter the step after the earliest landing is.
    let shortening = if s.band_after_early_landing {
        (step.length - shortest).max(0.0)
    } else {
        0.0
    };
    let edge = 0.5 * (motion.toe - motion.heel) - shortening;
    let outside = |x: f64, z: f64| {
        let (ahead, below) = (x - edge, s.landing_band - z);
        match (ahead >= 0.0, below >= 0.0) {
            (true, true) => -ahead.min(below),
            (false, true) => -ahead,
            (true, false) => -below,
            (false, false) => ahead.hypot(below),
        }
    };
    // On the kinematics alone, so on a grid STEP_UP_DENSITY times the samples' (a corner
    // dips between samples as it lifts off and lands); the corner that passes over the
    // edge is also checked where it passes, bisected between the grid's instants.
    let n = STEP_UP_DENSITY * (step.samples.len() - 1);
    let grid: Vec<(f64, [[f64; 2]; 2])> = (1..n)
        .map(|k| {
            let t = tg * k as f64 / n as f64;
            (t, motion.swing_corners(gait, step.start, &step.timing, t))
        })
        .collect();
    let clear = |t: f64, [x, z]: [f64; 2]| {
        let needed = BAND_CLEARANCE.min(s.clearance_rate * (top - t));
        if t < top {
            (outside(x, z) - needed) / 0.005
        } else {
            1.0
        }
    };
    let mut step_up: Vec<f64> = grid
        .iter()
        .flat_map(|&(t, corners)| corners.map(|c| clear(t, c)))
        .collect();
    for corner in [0, 1] {
        let passes = grid
            .windows(2)
            .find(|w| w[0].1[corner][0] < edge && w[1].1[corner][0] >= edge && w[1].0 < top);
        step_up.push(passes.map_or(1.0, |w| {
            let over = bisect(w[0].0, w[1].0, 0.0, |mid| {
                motion.swing_corners(gait, step.start, &step.timing, mid)[corner][0] >= edge
            });
            clear(
                over,
                motion.swing_corners(gait, step.start, &step.timing, over)[corner],
            )
        }));
    }
    let late: Vec<Instant> = (1..=LATE_SAMPLES)
        .map(|k| {
            let t = tg + (deepest - tg) * k as f64 / LATE_SAMPLES as f64;
            motion.instant(gait, step.start, t, &step.timing)
        })
        .collect();
    landing_groups(c, s, &step_up, &rates, &impulses);
    stance_limits(c, motion, s, &late, &past_guard, "");
}

/// The landing band's own three groups, named and scaled.
fn landing_groups(
    c: &mut Constraints,
    s: &Limits,
    step_up: &[f64],
    rates: &[f64],
    impulses: &[f64],
) {
    c.push(
        format!(
            "swing heel and toe clear a {} m step up at the stance sole's middle{} by min({} m, {} (T₊ − t))",
            s.landing_band,
            if s.band_after_early_landing {
                " and after an early landing"
            } else {
                ""
            },
            BAND_CLEARANCE,
            s.clearance_rate
        ),
        0.005,
        "m",
        step_up,
    );
    c.push(
        format!(
            "h_R falls ≥ {} m/s through every level of ±{} m",
            s.touchdown_rate, s.landing_band
        ),
        0.03,
        "m/s",
        rates,
    );
    c.push(
        format!(
            "a landing in ±{} m: Λz ≥ {} N·s, |Λx| ≤ {} Λz",
            s.landing_band, s.min_normal_impulse, s.impact_friction
        ),
        0.1,
        "N·s",
        impulses,
    );
}

#[cfg(test)]
mod tests {
    use super::super::{Group, evaluate_gait};
    use super::*;

    fn band_groups(c: &Constraints) -> Vec<&Group> {
        let band = [
            "swing heel and toe clear",
            "h_R falls",
            "a landing in",
            "past the guard",
        ];
        c.groups
            .iter()
            .filter(|g| band.iter().any(|b| g.name.starts_with(b)))
            .collect()
    }

    /// A band of 0 asks nothing (constant values) and keeps the problem's shape; on the
    /// shipped gait a 1 cm band fails where the sweep's ground steps do: a landing 1 cm
    /// early slides (|Λx| > 0.55 Λz), and its sole, which bottoms out 4 mm under the
    /// ground, never reaches a floor 1 cm lower.
    #[test]
    fn the_landing_band_finds_the_shipped_gaits_ground_step_failures() {
        use controller::biped::{BipedModel, BipedParameters};
        let m = Motion::new(BipedModel::new(BipedParameters::amber3_flat_foot()).unwrap()).unwrap();
        let off = Limits {
            samples: 40,
            ..Limits::default()
        };
        let on = Limits {
            landing_band: 0.01,
            ..off
        };
        let (a, b) = (
            evaluate_gait(&m, &Gait::REFIT, &off),
            evaluate_gait(&m, &Gait::REFIT, &on),
        );
        assert_eq!(a.constraints.flat().len(), b.constraints.flat().len());
        let (a, b) = (band_groups(&a.constraints), band_groups(&b.constraints));
        assert_eq!(a.len(), 8);
        assert!(a.iter().all(|g| g.values.iter().all(|&v| v == 1.0)));
        let margin = |name: &str| {
            b.iter()
                .find(|g| g.name.starts_with(name))
                .unwrap()
                .margin()
        };
        assert!(margin("a landing in") < -1.0, "{}", margin("a landing in"));
        assert!(margin("h_R falls") < -1.0, "{}", margin("h_R falls"));
    }
}
