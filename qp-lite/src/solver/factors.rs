//! The factors of the active set: J = L⁻ᵀQ and upper triangular R with JᵀN = [R; 0]. They
//! start from J = L⁻ᵀ on the empty set and change by one Householder reflection per added
//! row and Givens rotations per removed one; with them come the directions d = Jᵀn,
//! z = J₂d₂ and r = R⁻¹d₁, and the dependency test on d.
//!
//! Owns J, R and 1/diag(R), the active positions as rows are added and removed, and d, z and
//! r. Does not choose which row enters or leaves (`iterate.rs`, `warm_start.rs`), nor compute
//! x and the multipliers from the factors (`warm_start.rs`, `refine.rs`).

use super::{Row, Solver};
use crate::kernels::{axpy, dot_slice};
use crate::status::{NumericalFault, Status};

/// The smallest dependency tolerance in effect: the relative component an exactly dependent
/// normal keeps outside the active span after round-off in J (documented on
/// `Settings::dependency_tolerance`).
const DEPENDENCY_FLOOR: f64 = 1e-14;

impl<const N: usize, const ME: usize, const MI: usize> Solver<N, ME, MI> {
    /// J = L⁻ᵀ (L = L̂D^{1/2}) and an empty active set.
    pub(super) fn start_with_empty_active_set(&mut self) {
        // Column c of J is row c of L̂⁻¹ (left of the diagonal in the packed elimination,
        // 1 on it) scaled by D_c^{-1/2}.
        for (c, (column, (packed, scale))) in self
            .j
            .iter_mut()
            .zip(self.elimination.iter().zip(&self.inverse_sqrt_pivot))
            .enumerate()
        {
            for (k, (value, p)) in column.iter_mut().zip(packed).enumerate() {
                let entry = if k < c {
                    *p
                } else if k == c {
                    1.0
                } else {
                    0.0
                };
                *value = entry * scale;
            }
        }
        // R needs no clearing: a column is written whole when its constraint is added, and
        // nothing reads past the active count.
        self.r_norm = 1.0;
        self.u = [0.0; N];
        self.n_active = 0;
        self.n_active_eq = 0;
        self.in_active = [false; MI];
        self.eq_redundant = [false; ME];
        self.iterations = 0;
        self.pending = None;
        self.x = [0.0; N];
    }

    /// d = Jᵀn, the primal direction z = J₂d₂ and the dual direction r = R⁻¹d₁.
    pub(super) fn directions(&mut self, normal: &[f64; N]) {
        self.project(normal);
        self.z = [0.0; N];
        let q = self.active_count();
        for position in q..N {
            axpy(&mut self.z, self.d[position], &self.j[position]);
        }
        for position in (0..q).rev() {
            let mut sum = self.d[position];
            for later in (position + 1)..q {
                sum -= self.r[later][position] * self.dual_step[later];
            }
            self.dual_step[position] = sum * self.r_inverse_diagonal[position];
        }
    }

    /// Whether the last normal passed to [`Self::directions`] lies in the span of the active
    /// normals: its component d₂ outside them is negligible.
    pub(super) fn is_dependent(&self, tolerance: f64) -> bool {
        // Below round-off, an exact copy of an active normal would count as independent.
        let tolerance = tolerance.max(DEPENDENCY_FLOOR);
        let (inside, outside) = (self.d_inside_squared, self.d_outside_squared);
        outside <= tolerance * tolerance * (inside + outside)
    }

    /// d = Jᵀn, with ‖d₁‖² and ‖d₂‖² (split at the active count).
    fn project(&mut self, normal: &[f64; N]) {
        (self.d_inside_squared, self.d_outside_squared) =
            project_onto(self.j.as_flattened(), N, normal, self.n_active, &mut self.d);
    }

    /// Appends `row` (whose d is in `self.d`, and whose z too when `direction_is_current`) to
    /// the active set: one Householder reflection
    /// of J's columns q.. maps d₂ onto its first entry, and d₁ with that entry becomes R's
    /// new column. (A reflection rather than a sweep of Givens rotations: one square root
    /// on the critical path instead of one per rotation, and two vectorisable passes.)
    pub(super) fn add_active(
        &mut self,
        row: Row,
        multiplier: f64,
        direction_is_current: bool,
    ) -> Result<(), Status> {
        let q = self.n_active;
        if q >= N {
            return Err(Status::NumericalError(fault(row)));
        }
        let tail_norm = fpu_sqrt::sqrt(self.d_outside_squared);
        // R's new column: d₁, then the entry the reflection leaves at q. Entries below R's
        // diagonal are never read, so the column is d copied whole (a partial copy or a
        // zeroed tail costs more than the rows it saves).
        self.r[q] = self.d;
        let head = self.d[q];
        if tail_norm > 0.0 && self.d[q + 1..].iter().any(|v| *v != 0.0) {
            // v = d₂ + sign(d_q)‖d₂‖e₁ (no cancellation), H = I − vvᵀ/(‖d₂‖(‖d₂‖ + |d_q|)).
            let sigma = if head < 0.0 { -tail_norm } else { tail_norm };
            // Only v's entries from q on are read.
            let mut v = self.d;
            v[q] += sigma;
            let beta = 1.0 / (sigma * v[q]);
            // y = J₂v, then J₂ ← J₂ − βyvᵀ, column by column. After `directions` for this
            // same normal, J₂d₂ is the primal direction z already at hand: y = z + σJ_q.
            let mut y = [0.0; N];
            if direction_is_current {
                y = self.z;
                axpy(&mut y, sigma, &self.j[q]);
            } else {
                for c in q..N {
                    axpy(&mut y, v[c], &self.j[c]);
                }
            }
            for c in q..N {
                axpy(&mut self.j[c], -beta * v[c], &y);
            }
            // H d₂ = −σe₁; when that is negative, flip column q so R's diagonal is positive.
            if sigma > 0.0 {
                for value in self.j[q].iter_mut() {
                    *value = -*value;
                }
            }
            self.r[q][q] = tail_norm;
        } else if head < 0.0 {
            for value in self.j[q].iter_mut() {
                *value = -*value;
            }
            self.r[q][q] = -head;
        }
        let pivot = libm::fabs(self.r[q][q]);
        if pivot <= f64::EPSILON * self.r_norm {
            return Err(Status::NumericalError(fault(row)));
        }
        self.r_norm = self.r_norm.max(pivot);
        self.r_inverse_diagonal[q] = 1.0 / self.r[q][q];
        self.active[q] = row;
        self.u[q] = multiplier;
        self.n_active = q + 1;
        match row {
            Row::Equality(_) => self.n_active_eq = self.n_active,
            Row::Inequality(index) => {
                if let Some(flag) = self.in_active.get_mut(index) {
                    *flag = true;
                }
            }
        }
        Ok(())
    }

    /// Removes the constraint at `position`, restoring R's triangular shape with Givens
    /// rotations on its rows and the matching ones on J's columns.
    pub(super) fn remove_active(&mut self, position: usize) {
        let q = self.active_count();
        if position >= q {
            return;
        }
        for k in position..(q - 1) {
            self.active[k] = self.active[k + 1];
            self.u[k] = self.u[k + 1];
            self.r[k] = self.r[k + 1];
        }
        self.r[q - 1] = [0.0; N];
        self.u[q - 1] = 0.0;
        let q = q - 1;
        self.n_active = q;
        for k in position..q {
            let (a, b) = (self.r[k][k], self.r[k][k + 1]);
            let h = fpu_sqrt::sqrt(a * a + b * b);
            if h == 0.0 {
                continue;
            }
            let (mut cc, mut ss) = (a / h, b / h);
            self.r[k][k + 1] = 0.0;
            if cc < 0.0 {
                self.r[k][k] = -h;
                cc = -cc;
                ss = -ss;
            } else {
                self.r[k][k] = h;
            }
            let xny = ss / (1.0 + cc);
            for col in (k + 1)..q {
                let t1 = self.r[col][k];
                let t2 = self.r[col][k + 1];
                let rotated = t1 * cc + t2 * ss;
                self.r[col][k] = rotated;
                self.r[col][k + 1] = xny * (t1 + rotated) - t2;
            }
            rotate_columns(&mut self.j, k, k + 1, cc, ss);
        }
        for k in position..q {
            self.r_inverse_diagonal[k] = 1.0 / self.r[k][k];
        }
    }
}

/// d = Jᵀn, returning ‖d₁‖² and ‖d₂‖² with d₁ the first `active` entries, accumulated as d
/// is written (reading d back as vectors right after its scalar stores would stall on
/// store-to-load forwarding). A free function so that `normal` may borrow the solver's rows
/// while `d` is written.
///
/// `j` holds n columns of n (J by columns): written once for every size, in the fixed-size
/// version's order. Out of line, as the fixed-size version was left: inlined into its two
/// callers it is a copy in each.
#[inline(never)]
pub(super) fn project_onto(
    j: &[f64],
    n: usize,
    normal: &[f64],
    active: usize,
    d: &mut [f64],
) -> (f64, f64) {
    let (mut inside, mut outside) = (0.0, 0.0);
    if n == 0 {
        return (inside, outside);
    }
    for (c, (d, column)) in d.iter_mut().zip(j.chunks_exact(n)).enumerate() {
        let value = dot_slice(column, normal);
        *d = value;
        if c < active {
            inside += value * value;
        } else {
            outside += value * value;
        }
    }
    (inside, outside)
}

fn fault(row: Row) -> NumericalFault {
    match row {
        Row::Equality(row) => NumericalFault::DegenerateAdd {
            row,
            equality: true,
        },
        Row::Inequality(row) => NumericalFault::DegenerateAdd {
            row,
            equality: false,
        },
    }
}

/// The Givens update shared by constraint addition and removal (the `xny` form of
/// Goldfarb–Idnani, which reuses the rotated first column for the second). `first < second`.
#[inline(always)]
fn rotate_columns<const N: usize>(
    j: &mut [[f64; N]; N],
    first: usize,
    second: usize,
    cc: f64,
    ss: f64,
) {
    let xny = ss / (1.0 + cc);
    let (Some(&a), Some(&b)) = (j.get(first), j.get(second)) else {
        return;
    };
    let mut rotated_a = [0.0; N];
    let mut rotated_b = [0.0; N];
    for k in 0..N {
        let rotated = a[k] * cc + b[k] * ss;
        rotated_b[k] = xny * (a[k] + rotated) - b[k];
        rotated_a[k] = rotated;
    }
    j[first] = rotated_a;
    j[second] = rotated_b;
}
