//! The swing foot's boundary functions of thesis section 4.2.2: the lower f_l (a cubic) and
//! upper f_u (a parabola) bound the swing sole's height h_R as functions of x_foot, the
//! swing foot's position ahead of the stance foot. CBF2 keeps h_R above f_l (clearance,
//! no scuffing), CBF3 below f_u (no high kicks), and both close in on the ground at the
//! step's end so the foot lands.
//!
//! Owns the polynomials, their derivatives in x, and how they are built from the inputs the
//! thesis names: the swing foot's x where each boundary meets the ground (before lift-off
//! and after impact) and the wanted peak heights.

use crate::ParameterError;

/// f_l(x) = a_l x³ + b_l x² + c_l x + d_l and f_u(x) = a_u x² + b_u x + c_u.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundaryFunctions {
    /// (a_l, b_l, c_l, d_l).
    pub lower: [f64; 4],
    /// (a_u, b_u, c_u).
    pub upper: [f64; 3],
}

/// Where a boundary meets the ground and how high it rises in between.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundaryShape {
    /// x_foot where it rises from the ground (behind the stance foot), m.
    pub start: f64,
    /// x_foot where it returns to the ground (ahead of the stance foot), m.
    pub end: f64,
    /// Its highest value over [start, end], m.
    pub peak_height: f64,
    /// Where that peak is, as a fraction of [start, end] (a parabola's is 0.5).
    pub peak_at: f64,
}

impl BoundaryFunctions {
    /// Thesis Table 5.1, tuned to AMBER2's step: f_u has roots −0.614 m and 0.425 m and
    /// peaks at 0.250 m; f_l crosses zero near −0.331 m and 0.170 m and peaks near 0.093 m.
    pub const THESIS: Self = Self {
        lower: [-2.8885, -2.0900, -0.0991, 0.0914],
        upper: [-0.9272, -0.1748, 0.2418],
    };

    /// The refit gait's (`gaits/refit.toml`): 5 mm from its nominal swing-foot path, f_l a
    /// parabola (a_l = 0).
    pub const REFIT: Self = Self {
        lower: [
            0.0,
            -21.055169175228027,
            -0.0007739954170799912,
            0.06199999288691412,
        ],
        upper: [
            -4.244047575422254,
            -0.00033651672770627585,
            0.1197665274749107,
        ],
    };

    /// The boundaries with the given shapes: f_u the parabola through (start, 0) and
    /// (end, 0) peaking at `peak_height` (its `peak_at` is ignored: a parabola peaks
    /// midway); f_l the cubic through (start, 0) and (end, 0) with its maximum
    /// `peak_height` at `start + peak_at (end − start)`.
    pub fn from_shapes(
        lower: &BoundaryShape,
        upper: &BoundaryShape,
    ) -> Result<Self, ParameterError> {
        for (shape, name) in [(lower, "boundary.lower"), (upper, "boundary.upper")] {
            ParameterError::require(
                name,
                shape.end,
                shape.start.is_finite() && shape.end.is_finite() && shape.start < shape.end,
                "finite with start < end",
            )?;
            ParameterError::require_positive(name, shape.peak_height)?;
        }
        ParameterError::require(
            "boundary.lower.peak_at",
            lower.peak_at,
            lower.peak_at > 0.0 && lower.peak_at < 1.0,
            "in (0, 1)",
        )?;
        // f_u = k (x − s)(x − e), k < 0, with f_u((s + e)/2) = peak.
        let (s, e) = (upper.start, upper.end);
        let k = -4.0 * upper.peak_height / ((e - s) * (e - s));
        let upper_coefficients = [k, -k * (s + e), k * s * e];
        // f_l = g(x)(a x + b) with g = (x − s)(x − e): f_l(p) = H and f_l'(p) = 0 at the
        // peak p give a = −g'(p) H / g(p)², b = H / g(p) − a p.
        let (s, e, h) = (lower.start, lower.end, lower.peak_height);
        let p = s + lower.peak_at * (e - s);
        let g = (p - s) * (p - e);
        let g_rate = 2.0 * p - s - e;
        let a = -g_rate * h / (g * g);
        let b = h / g - a * p;
        // (x² − (s + e)x + s e)(a x + b), expanded.
        let lower_coefficients = [a, b - a * (s + e), a * s * e - b * (s + e), b * s * e];
        let built = Self {
            lower: lower_coefficients,
            upper: upper_coefficients,
        };
        built.validate()?;
        Ok(built)
    }

    /// Checks every coefficient is finite and that each boundary reaches the ground: f_u
    /// opens downwards with two real roots, and f_l is negative somewhere ahead of its
    /// positive stretch (so a foot on the ground can be inside the safe set at landing).
    pub fn validate(&self) -> Result<(), ParameterError> {
        for c in self.lower {
            ParameterError::require_finite("boundary.lower", c)?;
        }
        for c in self.upper {
            ParameterError::require_finite("boundary.upper", c)?;
        }
        let [a, b, c] = self.upper;
        ParameterError::require(
            "boundary.upper",
            a,
            a < 0.0 && b * b - 4.0 * a * c > 0.0,
            "a parabola opening downwards that crosses the ground (a_u < 0, two real roots)",
        )?;
        // Ahead of the step the lower boundary must fall below the ground for good, so a foot
        // that lands late is still inside the safe set: its leading coefficient is negative
        // (a_l < 0, or a_l = 0 and b_l < 0: a parabola).
        let [a_l, b_l, _, _] = self.lower;
        ParameterError::require(
            "boundary.lower",
            a_l,
            a_l < 0.0 || (a_l == 0.0 && b_l < 0.0),
            "a cubic falling below the ground ahead (a_l < 0, or a_l = 0 and b_l < 0)",
        )
    }

    /// f_l, f_l′, f_l″ at x.
    #[must_use]
    pub fn lower(&self, x: f64) -> [f64; 3] {
        let [a, b, c, d] = self.lower;
        [
            ((a * x + b) * x + c) * x + d,
            (3.0 * a * x + 2.0 * b) * x + c,
            6.0 * a * x + 2.0 * b,
        ]
    }

    /// f_u, f_u′, f_u″ at x.
    #[must_use]
    pub fn upper(&self, x: f64) -> [f64; 3] {
        let [a, b, c] = self.upper;
        [(a * x + b) * x + c, 2.0 * a * x + b, 2.0 * a]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Table 5.1's polynomials rebuilt from their roots and peaks (read off the printed
    /// coefficients to five digits) agree with the printed coefficients to 1e-3.
    #[test]
    fn table_5_1_is_rebuilt_from_its_roots_and_peaks() {
        let upper = BoundaryShape {
            start: -0.61356,
            end: 0.42504,
            peak_height: 0.25004,
            peak_at: 0.5,
        };
        // f_l's zeros bracketing the positive stretch, and its maximum (−0.025004, 0.092616).
        let (start, end) = (-0.33091, 0.16996);
        let lower = BoundaryShape {
            start,
            end,
            peak_height: 0.092616,
            peak_at: (-0.025004 - start) / (end - start),
        };
        let built = BoundaryFunctions::from_shapes(&lower, &upper).unwrap();
        for (b, t) in built.lower.iter().zip(BoundaryFunctions::THESIS.lower) {
            assert!((b - t).abs() < 1e-3, "lower {:?}", built.lower);
        }
        for (b, t) in built.upper.iter().zip(BoundaryFunctions::THESIS.upper) {
            assert!((b - t).abs() < 1e-3, "upper {:?}", built.upper);
        }
    }

    #[test]
    fn derivatives_match_central_differences() {
        let f = BoundaryFunctions::THESIS;
        for x in [-0.5, -0.1, 0.0, 0.3] {
            let h = 1e-6;
            for eval in [BoundaryFunctions::lower, BoundaryFunctions::upper] {
                let [_, d1, d2] = eval(&f, x);
                let (p, m) = (eval(&f, x + h), eval(&f, x - h));
                assert!((d1 - (p[0] - m[0]) / (2.0 * h)).abs() < 1e-8);
                assert!((d2 - (p[1] - m[1]) / (2.0 * h)).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn a_boundary_that_never_reaches_the_ground_is_rejected() {
        let floating = BoundaryFunctions {
            upper: [-0.1, 0.0, -0.2],
            ..BoundaryFunctions::THESIS
        };
        assert_eq!(floating.validate().unwrap_err().name, "boundary.upper");
    }
}
