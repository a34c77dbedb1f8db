//! The one table of tolerances qp-lite is held to against Clarabel, by problem class.

use crate::qp_fixtures::ProblemClass;

/// How closely qp-lite must agree with Clarabel, and how small its own KKT residuals must be.
/// Every entry is relative: differences by [`qp_oracle::relative_difference`], residuals by
/// [`qp_lite::KktResiduals`].
#[derive(Clone, Copy, Debug)]
pub struct Tolerances {
    /// On x.
    pub x: f64,
    /// On the objective.
    pub objective: f64,
    /// On the multipliers (only where they are unique).
    pub multipliers: f64,
    /// On qp-lite's KKT residuals (no Clarabel involved).
    pub kkt: f64,
}

/// The table. Clarabel runs at 1e-13 gap and feasibility tolerances ([`qp_oracle::reference_settings`]), so agreement is limited by the interior-point answer;
/// qp-lite's own KKT residuals, which involve no Clarabel at all, stay at round-off. The
/// cross-check prints the worst case of every entry for every class it runs.
#[must_use]
pub fn tolerances(class: ProblemClass) -> Tolerances {
    match class {
        ProblemClass::BadlyScaled => Tolerances {
            x: 1e-6,
            objective: 1e-9,
            multipliers: 1e-5,
            kkt: 1e-12,
        },
        // δ₂ is weighted 1e-5 beside 1e10 for δ₃: along it the cost is so flat that the
        // interior-point reference fixes x only to a few parts in 1e6.
        ProblemClass::Amber2Shape => Tolerances {
            x: 1e-5,
            objective: 1e-9,
            multipliers: 1e-6,
            kkt: 1e-12,
        },
        _ => Tolerances {
            x: 1e-6,
            objective: 1e-9,
            multipliers: 1e-6,
            kkt: 1e-12,
        },
    }
}

/// A Clarabel answer whose own worst relative KKT residual exceeds this is not used as a
/// reference (it happens with `AlmostSolved`).
pub const ORACLE_KKT_LIMIT: f64 = 1e-7;
