//! The swing foot's boundary functions f_l and f_u (thesis section 4.2.2) for a fitted
//! gait, chosen from its nominal swing-foot path h_R(x_foot) by a fixed rule and built by
//! the controller's [`BoundaryFunctions::from_shapes`] from the inputs the thesis names:
//! where each boundary meets the ground and how high it peaks.
//!
//! Owns that rule (the investigation's `h-gait/src/boundary.rs`, on the controller's
//! construction). The swing foot of a human-like step first moves back (the knee folds)
//! and then forward, so h_R(x_foot) is double-valued behind the lift-off point; every
//! margin is taken over every sample of the step, both branches.
//!
//! - f_u: peaks at max h_R + `extra` (a parabola peaks midway between its roots); its
//!   second root is `du` past the touchdown x; its first root starts `du` behind the most
//!   backward x and moves back 1 mm at a time until f_u − h_R ≥ `margin` everywhere.
//! - f_l: roots δ_l inside lift-off and touchdown (x₀ + δ_l, x₁ − δ_l, so f_l < 0 where the
//!   foot stands on the ground), δ_l = 0.3 (x₁ − x₀) i/30 for i = 1…30, its peak at the
//!   fraction k/20 of the way (k = 1…19) with height 2 j mm (j = 1…100): of the shapes
//!   with h_R − f_l ≥ `margin` everywhere, the one with the highest peak; ties go to the
//!   first in the order i, k, j. The controller accepts only an f_l that falls below the
//!   ground for good ahead of the step (a_l < 0, or a_l = 0 with b_l < 0: Table 5.1's
//!   shape, so a longer step is not blocked), which keeps the peak at or after the
//!   midpoint; shapes it refuses are skipped.

use controller::walking::{BoundaryFunctions, BoundaryShape};

use super::motion::StepAnalysis;

/// The rule's inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundaryRule {
    /// f_u's second root past the touchdown x, and its first root's least distance behind
    /// the most backward x, m.
    pub du: f64,
    /// f_u's peak above the highest h_R, m.
    pub extra: f64,
    /// Least distance between h_R and either boundary along the nominal step, m.
    pub margin: f64,
}

impl Default for BoundaryRule {
    /// The investigation's values.
    fn default() -> Self {
        Self {
            du: 0.05,
            extra: 0.03,
            margin: 0.005,
        }
    }
}

/// The chosen boundaries with what they were built from and their margins.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundaryChoice {
    /// The polynomials.
    pub functions: BoundaryFunctions,
    /// f_l's shape.
    pub lower: BoundaryShape,
    /// f_u's shape.
    pub upper: BoundaryShape,
    /// x_foot at lift-off and at touchdown, m.
    pub lift_off_x: f64,
    /// See `lift_off_x`.
    pub touchdown_x: f64,
    /// The most backward x_foot, m.
    pub most_backward_x: f64,
    /// The highest h_R and where, m.
    pub peak_height: f64,
    /// See `peak_height`.
    pub peak_x: f64,
    /// min(h_R − f_l) along the step, m.
    pub lower_margin: f64,
    /// min(f_u − h_R) along the step, m.
    pub upper_margin: f64,
}

/// Why no boundary was found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BoundaryError {
    /// The step has no samples.
    NoStep,
    /// No f_u on the rule's grid keeps the margin (its first root went past −5 m).
    Upper,
    /// No f_l on the rule's grid keeps the margin.
    Lower {
        /// The best margin a shape on the grid reached, m.
        best_margin: f64,
    },
}

impl std::fmt::Display for BoundaryError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NoStep => write!(f, "the nominal step has no samples"),
            Self::Upper => write!(f, "no upper boundary keeps the margin"),
            Self::Lower { best_margin } => write!(
                f,
                "no lower boundary on the grid keeps the margin (best {best_margin:.4} m)"
            ),
        }
    }
}

impl std::error::Error for BoundaryError {}

/// f_l and f_u for the nominal step `step` (dense samples) by the rule.
pub fn choose(step: &StepAnalysis, rule: &BoundaryRule) -> Result<BoundaryChoice, BoundaryError> {
    let path: Vec<(f64, f64)> = step.samples.iter().map(|s| (s.x_foot, s.h_r)).collect();
    let &(x0, _) = path.first().ok_or(BoundaryError::NoStep)?;
    let x1 = step.touchdown.x_foot;
    let most_backward = path.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
    let (mut peak_height, mut peak_x) = (f64::NEG_INFINITY, 0.0);
    for &(x, h) in &path {
        if h > peak_height {
            peak_height = h;
            peak_x = x;
        }
    }
    let lower_margin = |f: &BoundaryFunctions| {
        path.iter()
            .map(|&(x, h)| h - f.lower(x)[0])
            .fold(f64::INFINITY, f64::min)
    };
    let upper_margin = |f: &BoundaryFunctions| {
        path.iter()
            .map(|&(x, h)| f.upper(x)[0] - h)
            .fold(f64::INFINITY, f64::min)
    };
    // Any valid lower shape (peaking after the midpoint: a_l < 0), to build f_u first.
    let probe_lower = BoundaryShape {
        start: x0,
        end: x1,
        peak_height: 0.01,
        peak_at: 0.75,
    };
    let mut upper = BoundaryShape {
        start: most_backward.min(x0) - rule.du,
        end: x1 + rule.du,
        peak_height: peak_height + rule.extra,
        peak_at: 0.5,
    };
    loop {
        let ok = BoundaryFunctions::from_shapes(&probe_lower, &upper)
            .is_ok_and(|f| upper_margin(&f) >= rule.margin);
        if ok {
            break;
        }
        upper.start -= 0.001;
        if upper.start < -5.0 {
            return Err(BoundaryError::Upper);
        }
    }
    let mut best: Option<(f64, BoundaryShape, BoundaryFunctions)> = None;
    let mut best_margin = f64::NEG_INFINITY;
    for i in 1..=30 {
        let dl = 0.3 * (x1 - x0) * f64::from(i) / 30.0;
        for k in 1..20 {
            for j in 1..=100 {
                let lower = BoundaryShape {
                    start: x0 + dl,
                    end: x1 - dl,
                    peak_height: 0.002 * f64::from(j),
                    peak_at: f64::from(k) / 20.0,
                };
                let Ok(f) = BoundaryFunctions::from_shapes(&lower, &upper) else {
                    continue;
                };
                let m = lower_margin(&f);
                best_margin = best_margin.max(m);
                if m < rule.margin {
                    continue;
                }
                if best.is_none_or(|(h, _, _)| lower.peak_height > h) {
                    best = Some((lower.peak_height, lower, f));
                }
            }
        }
    }
    let (_, lower, mut functions) = best.ok_or(BoundaryError::Lower { best_margin })?;
    // A peak exactly midway makes f_l a parabola; write its a_l as 0, not −0.
    if functions.lower[0] == 0.0 {
        functions.lower[0] = 0.0;
    }
    Ok(BoundaryChoice {
        functions,
        lower,
        upper,
        lift_off_x: x0,
        touchdown_x: x1,
        most_backward_x: most_backward,
        peak_height,
        peak_x,
        lower_margin: lower_margin(&functions),
        upper_margin: upper_margin(&functions),
    })
}
