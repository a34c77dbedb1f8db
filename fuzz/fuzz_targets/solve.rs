//! Fuzz target for qp-lite: problem data, settings and warm-start sets drawn from the input,
//! at five sizes (1/0/2, 2/1/3, 2/3/3 with more equalities than variables, 5/3/6, and the
//! AMBER2 shape 12/3/24).
//!
//! The data are built the way real failures arise: Hessians as MᵀM (+δI), as raw symmetric
//! or diagonal matrices (indefinite, singular), or asymmetric; constraint rows fresh, zero,
//! unit, duplicated (scaled, negated), or combinations of earlier rows; right-hand sides raw
//! or placed around a reference point; each field at its own scale from 1e-150 to 1e150; and
//! then, sometimes, a few entries poisoned with NaN, ±Inf, ±1e300, 1e-300, a subnormal,
//! f64::MAX or raw bits. Settings include invalid ones and caps below ME.
//!
//! Checked on every input (see `check_any`): no panic (libFuzzer); `Solver::new` refuses
//! exactly what `Settings::validate_for` refuses; `iterations <= max_iterations` (no hang);
//! `InvalidInput` exactly when `Problem::validate` objects, with the same entry; a `Solved`
//! answer is finite and meets every inactive inequality to `a·x − b ≤ τ(‖a‖ + |b|)` plus
//! round-off;
//! no row outside the active set carries a multiplier (but the one being added when
//! `MaxIterations` stops a solve); and solving the same problem again gives bitwise the same
//! answer whatever was solved in between.
//!
//! Checked on well-posed inputs (see `well_posed`) in addition (see `check_well_posed`):
//! a `Solved` answer passes the KKT check to `KKT_TOLERANCE`; a `MaxIterations` answer is
//! dual feasible to `CAPPED_KKT_TOLERANCE`; `NotStrictlyConvex` and `NumericalError` do not occur; and the status
//! agrees with Clarabel's. A disagreement counts against qp-lite when it says `Infeasible`
//! while Clarabel's answer meets its KKT conditions and survives tightening every inequality
//! bound by `MARGIN` (relative); a `Solved` answer that passed the KKT check is its own
//! certificate. When both solve, qp-lite's objective is not above Clarabel's by more than
//! `OBJECTIVE_TOLERANCE` (relative) where Clarabel's point meets the constraints. All of this
//! holds for the cold solve and both warm-started ones.
#![no_main]

use libfuzzer_sys::arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use qp_lite::{ActiveSet, KktResiduals, Problem, Settings, Solution, Solver, Status};
use qp_oracle::OracleStatus;
use std::cell::RefCell;
use std::sync::{Once, OnceLock};

/// Relative KKT residuals (stationarity, equality, dual, complementarity; see
/// `KktResiduals`) a well-posed `Solved` answer must meet.
const KKT_TOLERANCE: f64 = 1e-9;

/// The same for (stationarity, equality, dual) of a well-posed `MaxIterations` answer: the
/// iterate where the cap fell, which no refinement has cleaned of the path's round-off.
const CAPPED_KKT_TOLERANCE: f64 = 1e-8;

/// |objective(qp-lite) − objective(Clarabel)| over 1 + |½xᵀHx| + |fᵀx|.
const OBJECTIVE_TOLERANCE: f64 = 1e-7;

/// Relative shift of the inequality bounds, η(‖a‖ + |b|), that decides whether a status
/// disagreement is robust (a bug) or on the feasibility boundary.
const MARGIN: f64 = 1e-5;

/// A cap this large is never reached on a well-posed problem of these sizes.
const AMPLE_CAP: u32 = 1000;

thread_local! {
    /// The case being run, printed by the panic hook: a finding must show its data.
    static CASE: RefCell<Option<Box<dyn Fn() -> String>>> = const { RefCell::new(None) };
}

fn describe_case_on_panic() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            CASE.with(|case| {
                if let Some(describe) = case.borrow().as_ref() {
                    eprintln!("=== failing case\n{}", describe());
                }
            });
            default(info);
        }));
    });
}

fuzz_target!(|data: &[u8]| {
    describe_case_on_panic();
    let mut input = Unstructured::new(data);
    let shape = input.int_in_range(0..=4u8).unwrap_or(0);
    // Running out of input is not a finding: the case is simply shorter.
    let _ = match shape {
        0 => case::<1, 0, 2>(&mut input),
        1 => case::<2, 1, 3>(&mut input),
        2 => case::<2, 3, 3>(&mut input),
        3 => case::<5, 3, 6>(&mut input),
        _ => case::<12, 3, 24>(&mut input),
    };
});

fn case<const N: usize, const ME: usize, const MI: usize>(
    input: &mut Unstructured<'_>,
) -> Result<()> {
    let settings = draw_settings(input, ME)?;
    let problem = draw_problem::<N, ME, MI>(input)?;
    let warm_mode = input.int_in_range(0..=3u8)?;
    let warm_bits: u32 = input.arbitrary()?;
    let describe =
        move || format!("{settings:?}\nwarm mode {warm_mode}, bits {warm_bits:#x}\n{problem:?}");
    // QP_FUZZ_PRINT=1 prints every case before it runs (a hang shows no panic).
    static PRINT: OnceLock<bool> = OnceLock::new();
    if *PRINT.get_or_init(|| std::env::var_os("QP_FUZZ_PRINT").is_some()) {
        eprintln!("=== case\n{}", describe());
    }
    CASE.with(|case| *case.borrow_mut() = Some(Box::new(describe)));

    let mut solver = match Solver::<N, ME, MI>::new(settings) {
        Ok(solver) => solver,
        Err(error) => {
            // Compared as text: a NaN tolerance is carried in the error, and NaN ≠ NaN.
            let again = settings.validate_for(ME).err().map(|e| format!("{e:?}"));
            assert_eq!(again, Some(format!("{error:?}")), "new and validate_for");
            return Ok(());
        }
    };
    assert_eq!(settings.validate_for(ME), Ok(()));

    let cold = solver.solve(&problem, None);
    check_any(&problem, &settings, &cold, "cold");
    let drawn = match warm_mode {
        0 => ActiveSet::empty(),
        1 => cold.active_set,
        2 => bits_set(u32::MAX),
        _ => bits_set(warm_bits),
    };
    let warm = solver.solve(&problem, Some(&drawn));
    check_any(&problem, &settings, &warm, "warm from the drawn set");
    let again = solver.solve(&problem, Some(&cold.active_set));
    check_any(&problem, &settings, &again, "warm from the cold set");
    let twice = solver.solve(&problem, None);
    assert!(
        same_bits(&twice, &cold),
        "a second cold solve differs:\n{cold:?}\n{twice:?}"
    );

    if well_posed(&problem, &settings) {
        check_well_posed(&problem, &settings, &cold, &[&warm, &again]);
    }
    Ok(())
}

fn bits_set<const MI: usize>(bits: u32) -> ActiveSet<MI> {
    let mut set = ActiveSet::empty();
    for row in 0..MI.min(32) {
        if bits >> row & 1 == 1 {
            let _ = set.insert(row);
        }
    }
    set
}

// ---------------------------------------------------------------------------------------
// Drawing the input

fn draw_settings(input: &mut Unstructured<'_>, equalities: usize) -> Result<Settings> {
    let me = u32::try_from(equalities).unwrap_or(u32::MAX);
    let max_iterations = match input.int_in_range(0..=15u8)? {
        0 => me,
        1 => me + 1,
        2 => me.saturating_sub(1),
        3 => 0,
        4 => 1,
        5 => 2,
        6 => 5,
        7 => 10,
        8 => 30,
        9 => AMPLE_CAP,
        // Not u32::MAX: on a problem where round-off makes the active set cycle, the cap is
        // the only bound on the time, and four billion changes take minutes.
        10 => 10_000,
        11 => u32::from(input.arbitrary::<u8>()?),
        _ => Settings::default().max_iterations,
    };
    let tolerance = |input: &mut Unstructured<'_>, default: f64| -> Result<f64> {
        Ok(match input.int_in_range(0..=15u8)? {
            0 => 1e-12,
            1 => 1e-15,
            2 => 1e-6,
            3 => 1e-3,
            4 => 0.5,
            5 => 1e-300,
            6 => 0.0,
            7 => -1e-9,
            8 => f64::NAN,
            9 => 1.0,
            10 => f64::INFINITY,
            _ => default,
        })
    };
    let defaults = Settings::default();
    Ok(Settings {
        max_iterations,
        feasibility_tolerance: tolerance(input, defaults.feasibility_tolerance)?,
        dependency_tolerance: tolerance(input, defaults.dependency_tolerance)?,
        symmetry_tolerance: tolerance(input, defaults.symmetry_tolerance)?,
        equilibrate: input.int_in_range(0..=7u8)? != 0,
    })
}

/// A field's scale: mostly 1, sometimes far from it.
fn draw_scale(input: &mut Unstructured<'_>) -> Result<f64> {
    Ok(match input.int_in_range(0..=15u8)? {
        0 => 1e-3,
        1 => 1e3,
        2 => 1e-8,
        3 => 1e8,
        4 => 1e-150,
        5 => 1e150,
        _ => 1.0,
    })
}

/// An entry at `scale`: a quarter zeros, mostly k/16 for |k| ≤ 128, sometimes moved by up
/// to twelve decades.
fn draw_number(input: &mut Unstructured<'_>, scale: f64) -> Result<f64> {
    let tag: u8 = input.arbitrary()?;
    let mantissa = f64::from(input.arbitrary::<i8>()?) / 16.0;
    Ok(match tag {
        0..=63 => 0.0,
        64..=247 => mantissa * scale,
        _ => {
            let exponent = input.int_in_range(-12..=12i32)?;
            mantissa * scale * 10f64.powi(exponent)
        }
    })
}

fn draw_special(input: &mut Unstructured<'_>) -> Result<f64> {
    Ok(match input.int_in_range(0..=10u8)? {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => 1e300,
        4 => -1e300,
        5 => 1e-300,
        6 => 5e-324,
        7 => f64::MAX,
        8 => f64::MIN_POSITIVE,
        9 => -0.0,
        _ => f64::from_bits(input.arbitrary()?),
    })
}

fn draw_problem<const N: usize, const ME: usize, const MI: usize>(
    input: &mut Unstructured<'_>,
) -> Result<Problem<N, ME, MI>> {
    let mut problem = Problem::<N, ME, MI>::zeroed();
    let h_scale = draw_scale(input)?;
    problem.hessian = draw_hessian::<N>(input, h_scale)?;
    let f_scale = draw_scale(input)?;
    for f in &mut problem.linear {
        *f = draw_number(input, f_scale)?;
    }
    // Right-hand sides either raw, or a·x_ref (+ a drawn slack for inequalities), which
    // makes the problem feasible unless a slack is negative or a row is poisoned.
    let around_reference = input.arbitrary::<bool>()?;
    let mut reference = [0.0; N];
    for x in &mut reference {
        *x = draw_number(input, 1.0)?;
    }
    let eq_scale = draw_scale(input)?;
    draw_rows(
        input,
        &mut problem.eq_matrix,
        &mut problem.eq_rhs,
        eq_scale,
        around_reference.then_some(&reference),
        false,
    )?;
    let in_scale = draw_scale(input)?;
    draw_rows(
        input,
        &mut problem.ineq_matrix,
        &mut problem.ineq_rhs,
        in_scale,
        around_reference.then_some(&reference),
        true,
    )?;
    // Poison: usually none, sometimes up to three entries.
    let pokes = match input.arbitrary::<u8>()? {
        0..=215 => 0,
        216..=239 => 1,
        240..=251 => 2,
        _ => 3,
    };
    for _ in 0..pokes {
        let value = draw_special(input)?;
        let (row, col) = (
            input.int_in_range(0..=N.max(ME).max(MI))?,
            input.int_in_range(0..=N)?,
        );
        match input.int_in_range(0..=6u8)? {
            0 => set(&mut problem.hessian, row, col, value),
            1 => {
                // Symmetric poke: the data stay symmetric.
                set(&mut problem.hessian, row, col, value);
                set(&mut problem.hessian, col, row, value);
            }
            2 => set_entry(&mut problem.linear, row, value),
            3 => set(&mut problem.eq_matrix, row, col, value),
            4 => set_entry(&mut problem.eq_rhs, row, value),
            5 => set(&mut problem.ineq_matrix, row, col, value),
            _ => set_entry(&mut problem.ineq_rhs, row, value),
        }
    }
    Ok(problem)
}

fn set<const R: usize, const C: usize>(m: &mut [[f64; C]; R], r: usize, c: usize, v: f64) {
    if let Some(entry) = m.get_mut(r).and_then(|row| row.get_mut(c)) {
        *entry = v;
    }
}

fn set_entry<const M: usize>(v: &mut [f64; M], i: usize, value: f64) {
    if let Some(entry) = v.get_mut(i) {
        *entry = value;
    }
}

fn draw_hessian<const N: usize>(input: &mut Unstructured<'_>, scale: f64) -> Result<[[f64; N]; N]> {
    let mut h = [[0.0; N]; N];
    match input.int_in_range(0..=5u8)? {
        // MᵀM + δI with M of 1..=N rows: positive semi-definite, singular when rank-deficient.
        0 | 1 => {
            let rank = input.int_in_range(1..=N.max(1))?;
            let mut m = [[0.0; N]; N];
            for row in m.iter_mut().take(rank) {
                for v in row.iter_mut() {
                    *v = draw_number(input, 1.0)?;
                }
            }
            let delta = match input.int_in_range(0..=3u8)? {
                0 => 0.0,
                1 => 1e-8,
                _ => 1.0,
            };
            for r in 0..N {
                for c in 0..N {
                    let product: f64 = m.iter().map(|row| row[r] * row[c]).sum();
                    h[r][c] = scale * (product + if r == c { delta } else { 0.0 });
                }
            }
        }
        // Diagonal, any signs (the CLF-CBF-QP's weights are diagonal).
        2 => {
            for (k, row) in h.iter_mut().enumerate() {
                row[k] = draw_number(input, scale)?;
            }
        }
        // Symmetric, entries as drawn.
        3 | 4 => {
            for r in 0..N {
                for c in r..N {
                    let v = draw_number(input, scale)?;
                    h[r][c] = v;
                    h[c][r] = v;
                }
            }
        }
        // Anything, asymmetric included.
        _ => {
            for row in h.iter_mut() {
                for v in row.iter_mut() {
                    *v = draw_number(input, scale)?;
                }
            }
        }
    }
    Ok(h)
}

fn draw_rows<const N: usize, const M: usize>(
    input: &mut Unstructured<'_>,
    matrix: &mut [[f64; N]; M],
    rhs: &mut [f64; M],
    scale: f64,
    reference: Option<&[f64; N]>,
    inequality: bool,
) -> Result<()> {
    for i in 0..M {
        let op = input.int_in_range(0..=9u8)?;
        let earlier = if i > 0 {
            Some(input.int_in_range(0..=i - 1)?)
        } else {
            None
        };
        let mut row = [0.0; N];
        let mut b = None;
        match (op, earlier) {
            // Zero row.
            (0, _) => {}
            // ±e_k: a bound.
            (1, _) => {
                let k = input.int_in_range(0..=N - 1)?;
                row[k] = if input.arbitrary()? { scale } else { -scale };
            }
            // An earlier row times c (c < 0 flips it), with its bound scaled alike: a
            // duplicate, or for c < 0 the opposite side of it.
            (2 | 3, Some(j)) => {
                let c = match input.int_in_range(0..=4u8)? {
                    0 => 1.0,
                    1 => -1.0,
                    2 => 1e6,
                    3 => 1e-6,
                    _ => draw_number(input, 1.0)?,
                };
                for (r, a) in row.iter_mut().zip(&matrix[j]) {
                    *r = c * a;
                }
                b = Some(c * rhs[j]);
            }
            // The sum of two earlier rows: rank deficiency.
            (4, Some(j)) => {
                let k = input.int_in_range(0..=i - 1)?;
                for ((r, a), c) in row.iter_mut().zip(&matrix[j]).zip(&matrix[k]) {
                    *r = a + c;
                }
                b = Some(rhs[j] + rhs[k]);
            }
            _ => {
                for v in &mut row {
                    *v = draw_number(input, scale)?;
                }
            }
        }
        let drawn_b = match (b, reference) {
            (Some(b), _) => b,
            (None, Some(x)) => {
                let value: f64 = row.iter().zip(x).map(|(a, x)| a * x).sum();
                let slack = if inequality {
                    draw_number(input, 1.0)?.abs()
                } else {
                    0.0
                };
                value + slack
            }
            (None, None) => draw_number(input, scale)?,
        };
        // Sometimes nudged, which can make a duplicate inconsistent or a problem infeasible.
        let nudge = if input.int_in_range(0..=7u8)? == 0 {
            draw_number(input, 1e-6)?
        } else {
            0.0
        };
        matrix[i] = row;
        rhs[i] = drawn_b + nudge;
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Properties

fn check_any<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    settings: &Settings,
    solution: &Solution<N, ME, MI>,
    context: &str,
) {
    assert!(
        solution.iterations <= settings.max_iterations,
        "{context}: {} iterations past the cap {}",
        solution.iterations,
        settings.max_iterations
    );
    let validated = problem.validate(settings.symmetry_tolerance);
    match (solution.status, validated) {
        (Status::InvalidInput(reported), Err(found)) => {
            assert_eq!(
                reported, found,
                "{context}: InvalidInput names another entry"
            )
        }
        (Status::InvalidInput(reported), Ok(())) => {
            panic!("{context}: InvalidInput({reported}) on data that validate")
        }
        (status, Err(found)) => panic!("{context}: {status} on invalid data ({found})"),
        (_, Ok(())) => {}
    }
    let outside = (0..MI)
        .filter(|row| !solution.active_set.contains(*row) && solution.ineq_multipliers[*row] != 0.0)
        .count();
    let allowed = usize::from(solution.status == Status::MaxIterations);
    assert!(
        outside <= allowed,
        "{context}: {outside} rows outside the active set carry a multiplier ({})",
        solution.status
    );
    assert!(
        solution.active_set.len() <= N,
        "{context}: more than N rows active"
    );
    if solution.status == Status::Solved {
        let finite = solution.x.iter().all(|v| v.is_finite())
            && solution.eq_multipliers.iter().all(|v| v.is_finite())
            && solution.ineq_multipliers.iter().all(|v| v.is_finite());
        assert!(
            finite,
            "{context}: Solved with non-finite values: {solution:?}"
        );
        check_feasibility(problem, settings, solution, context);
    }
}

/// The documented contract of a `Solved` answer: a·x − b ≤ τ(‖a‖₂ + |b|) on every
/// inactive inequality, to round-off. The round-off is the solver's, made in its
/// equilibrated coordinates x̃ = D⁻¹x on the row a∘D: a few ulps of ‖a∘D‖·‖D⁻¹x‖ + |b|.
/// Active rows hold at equality to the round-off of the path that led there, which the
/// final x does not show (x can end near 0 after passing through much larger values), so
/// they are left to the KKT check of well-posed inputs.
fn check_feasibility<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    settings: &Settings,
    solution: &Solution<N, ME, MI>,
    context: &str,
) {
    let x = &solution.x;
    let d = column_scale(problem, settings.equilibrate);
    let scaled_x = norm2(x.iter().zip(&d).map(|(x, d)| x / d));
    for (i, (row, b)) in problem
        .ineq_matrix
        .iter()
        .zip(&problem.ineq_rhs)
        .enumerate()
    {
        if solution.active_set.contains(i) {
            continue;
        }
        let value: f64 = row.iter().zip(x).map(|(a, x)| a * x).sum();
        if !value.is_finite() {
            // a·x overflows f64 in the caller's units (the solver's own, equilibrated ones
            // are another matter): there is nothing to check it against.
            continue;
        }
        let size: f64 = row.iter().zip(x).map(|(a, x)| (a * x).abs()).sum();
        let norm = row.iter().map(|a| a * a).sum::<f64>().sqrt();
        let scaled_norm = norm2(row.iter().zip(&d).map(|(a, d)| a * d));
        // 0·∞ (a zero row, an overflowing x) is no round-off.
        let product = if scaled_norm == 0.0 || scaled_x == 0.0 {
            0.0
        } else {
            scaled_norm * scaled_x
        };
        let round_off = 64.0 * (N as f64) * f64::EPSILON * (size + product + b.abs());
        // Not below the smallest normal number: a residual of a few subnormals is round-off
        // whatever the row.
        let allowance =
            (settings.feasibility_tolerance * (norm + b.abs()) + round_off).max(f64::MIN_POSITIVE);
        assert!(
            value - b <= allowance,
            "{context}: row {i} violated by {:e}, allowed {allowance:e} (x = {x:?})",
            value - b
        );
    }
}

/// ‖v‖₂ without overflow or underflow in the squares.
fn norm2(values: impl Iterator<Item = f64> + Clone) -> f64 {
    let largest = values.clone().fold(0.0_f64, |m, v| m.max(v.abs()));
    if largest == 0.0 || !largest.is_finite() {
        return largest;
    }
    largest * values.map(|v| (v / largest).powi(2)).sum::<f64>().sqrt()
}

/// The solver's variable scaling D (`Solver::load_scaled`): 1/√|H_jj|, or for a zero
/// diagonal 1/max|A_col| (1 for an empty column); 1 without equilibration.
fn column_scale<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    equilibrate: bool,
) -> [f64; N] {
    let mut d = [1.0; N];
    if !equilibrate {
        return d;
    }
    for (j, d) in d.iter_mut().enumerate() {
        let diagonal = problem.hessian[j][j];
        if diagonal != 0.0 {
            *d = 1.0 / diagonal.abs().sqrt();
        } else {
            let largest = problem
                .eq_matrix
                .iter()
                .chain(&problem.ineq_matrix)
                .fold(0.0_f64, |m, row| m.max(row[j].abs()));
            if largest > 0.0 {
                *d = 1.0 / largest;
            }
        }
    }
    d
}

/// The cheap test of well-posedness under which qp-lite's answer is compared with Clarabel's:
///
/// 1. every entry finite, nonzero ones within [1e-6, 1e6] in magnitude;
/// 2. H exactly symmetric, positive definite and well conditioned: κ_F(H) ≤ 1e6, so the
///    minimiser is unique whatever the constraints and round-off (ε·κ ≈ 2e-10) stays below
///    `KKT_TOLERANCE`;
/// 3. the equality rows clearly independent or clearly dependent (Gram–Schmidt residual
///    above 1e-3 or below 1e-12 of the row's norm), and each dependent one clearly
///    consistent or clearly not (its mismatch below 1e-3·τ or above 1e3·τ times ‖a‖ + |b|);
/// 4. settings near the defaults: equilibration on (without it, rows of large norm leave
///    the multipliers a few digits short: see the `equilibrate` setting), 1e-12 ≤ τ ≤ 1e-8
///    (well below the margin of the status check, and above the accuracy the arithmetic
///    gives where the path cancels large terms: with τ = 1e-15 or 1e-300 an exact copy of an
///    active row can read as violated), dependency tolerance ≤ 1e-8.
///
/// The inequalities are not screened: a status disagreement is settled by perturbing them
/// (see `MARGIN`).
fn well_posed<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    settings: &Settings,
) -> bool {
    let tau = settings.feasibility_tolerance;
    if !(settings.equilibrate
        && (1e-12..=1e-8).contains(&tau)
        && settings.dependency_tolerance <= 1e-8)
    {
        return false;
    }
    let entries = problem
        .hessian
        .iter()
        .chain(&problem.eq_matrix)
        .chain(&problem.ineq_matrix)
        .flatten()
        .chain(&problem.linear)
        .chain(&problem.eq_rhs)
        .chain(&problem.ineq_rhs);
    let mut moderate = true;
    for v in entries {
        moderate &= v.is_finite() && (*v == 0.0 || (1e-6..=1e6).contains(&v.abs()));
    }
    if !moderate {
        return false;
    }
    for r in 0..N {
        for c in 0..r {
            if problem.hessian[r][c] != problem.hessian[c][r] {
                return false;
            }
        }
    }
    uniformly_definite(&problem.hessian) && equalities_clear(problem, tau)
}

/// H positive definite with κ_F(H) = ‖H‖_F·‖H⁻¹‖_F ≤ 1e6 (a bound on its 2-norm condition
/// number), from a Cholesky factor and the inverse it gives.
fn uniformly_definite<const N: usize>(h: &[[f64; N]; N]) -> bool {
    let mut l = [[0.0; N]; N];
    for j in 0..N {
        let mut pivot = h[j][j];
        for k in 0..j {
            pivot -= l[j][k] * l[j][k];
        }
        if !(pivot > 0.0) {
            return false;
        }
        let root = pivot.sqrt();
        l[j][j] = root;
        for i in (j + 1)..N {
            let mut value = h[i][j];
            for k in 0..j {
                value -= l[i][k] * l[j][k];
            }
            l[i][j] = value / root;
        }
    }
    // ‖H⁻¹‖_F = ‖L⁻¹‖_F-weighted: H⁻¹ = L⁻ᵀL⁻¹, column c of L⁻¹ by forward substitution.
    let mut inverse_l = [[0.0; N]; N];
    for c in 0..N {
        for r in c..N {
            let mut value = if r == c { 1.0 } else { 0.0 };
            for k in c..r {
                value -= l[r][k] * inverse_l[k][c];
            }
            inverse_l[r][c] = value / l[r][r];
        }
    }
    let mut inverse_norm = 0.0;
    for r in 0..N {
        for c in 0..N {
            let entry: f64 = (0..N).map(|k| inverse_l[k][r] * inverse_l[k][c]).sum();
            inverse_norm += entry * entry;
        }
    }
    let norm: f64 = h.iter().flatten().map(|v| v * v).sum();
    (norm * inverse_norm).sqrt() <= 1e6
}

fn equalities_clear<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    tau: f64,
) -> bool {
    let mut basis: Vec<([f64; N], f64)> = Vec::new();
    for (row, b) in problem.eq_matrix.iter().zip(&problem.eq_rhs) {
        let norm = row.iter().map(|a| a * a).sum::<f64>().sqrt();
        let size = norm + b.abs();
        let (mut v, mut c) = (*row, *b);
        // Twice, so that the residual of a dependent row is at round-off.
        for _ in 0..2 {
            for (q, d) in &basis {
                let p: f64 = v.iter().zip(q).map(|(a, b)| a * b).sum();
                for (vk, qk) in v.iter_mut().zip(q) {
                    *vk -= p * qk;
                }
                c -= p * d;
            }
        }
        let residual = v.iter().map(|a| a * a).sum::<f64>().sqrt();
        if norm > 0.0 && residual >= 1e-3 * norm {
            let mut q = v;
            for qk in &mut q {
                *qk /= residual;
            }
            basis.push((q, c / residual));
        } else if norm == 0.0 || residual <= 1e-12 * norm {
            // Dependent: c is b − a·x at any x meeting the independent rows.
            let mismatch = c.abs();
            if mismatch > 1e-3 * tau * size && mismatch < 1e3 * tau * size {
                return false;
            }
        } else {
            return false;
        }
    }
    true
}

fn kkt<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    solution: &Solution<N, ME, MI>,
) -> KktResiduals {
    KktResiduals::evaluate(
        problem,
        &solution.x,
        &solution.eq_multipliers,
        &solution.ineq_multipliers,
    )
}

fn check_well_posed<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    settings: &Settings,
    cold: &Solution<N, ME, MI>,
    warm: &[&Solution<N, ME, MI>],
) {
    for (solution, context) in
        core::iter::once((cold, "cold")).chain(warm.iter().map(|w| (*w, "warm")))
    {
        let residuals = kkt(problem, solution);
        match solution.status {
            Status::Solved => {
                let worst = residuals
                    .stationarity
                    .max(residuals.equality)
                    .max(residuals.dual)
                    .max(residuals.complementarity);
                assert!(
                    worst <= KKT_TOLERANCE,
                    "{context}: Solved fails the KKT check: {residuals:?}\n{solution:?}"
                );
            }
            Status::MaxIterations => {
                let worst = residuals
                    .stationarity
                    .max(residuals.equality)
                    .max(residuals.dual);
                assert!(
                    worst <= CAPPED_KKT_TOLERANCE,
                    "{context}: MaxIterations answer not dual feasible: {residuals:?}\n{solution:?}"
                );
                assert!(
                    settings.max_iterations < AMPLE_CAP,
                    "{context}: {AMPLE_CAP} active-set changes did not suffice"
                );
            }
            Status::Infeasible(_) => {}
            other => panic!("{context}: {other} on a well-posed problem"),
        }
    }

    let oracle = qp_oracle::solve(problem, qp_oracle::reference_settings());
    let verdict = |status: Status| match status {
        Status::Solved => Some(OracleStatus::Solved),
        Status::Infeasible(_) => Some(OracleStatus::Infeasible),
        _ => None,
    };
    for solution in core::iter::once(cold).chain(warm.iter().copied()) {
        let Some(ours) = verdict(solution.status) else {
            continue;
        };
        if oracle.status == OracleStatus::Failed {
            continue;
        }
        if ours != oracle.status {
            // A Solved answer has passed the KKT and feasibility checks above: it is its own
            // certificate, and a contrary Clarabel verdict is Clarabel's error (seen with
            // duplicated equalities, whose Farkas certificate bᵀz cancels to round-off).
            // An Infeasible one has no certificate: Clarabel's answer, if it checks out and
            // survives tightening the bounds, proves it wrong.
            let proved_wrong = ours == OracleStatus::Infeasible
                && oracle_is_accurate(problem, &oracle)
                && meets_equalities(problem, settings.feasibility_tolerance, &oracle.x)
                && robust(problem, oracle.status);
            if proved_wrong {
                panic!(
                    "qp-lite says {}, Clarabel {:?} (robust to a {MARGIN:e} shift of the bounds)\n\
                     qp-lite: {solution:?}\nClarabel: {oracle:?}",
                    solution.status, oracle.raw_status
                );
            }
            continue;
        }
        if ours == OracleStatus::Solved && oracle_is_accurate(problem, &oracle) {
            let hx: f64 = 0.5 * quadratic(problem, &oracle.x);
            let fx: f64 = problem
                .linear
                .iter()
                .zip(&oracle.x)
                .map(|(f, x)| f * x)
                .sum();
            // One-sided: qp-lite's answer passed the KKT check, so a lower objective than
            // Clarabel's is Clarabel's inaccuracy; a higher one, at a point of Clarabel's
            // that meets the constraints by qp-lite's own rule, is not optimal.
            let scale = 1.0 + hx.abs() + fx.abs();
            let excess = (solution.objective - oracle.objective) / scale;
            let oracle_feasible =
                meets_equalities(problem, settings.feasibility_tolerance, &oracle.x)
                    && meets_inequalities(problem, settings.feasibility_tolerance, &oracle.x);
            assert!(
                excess <= OBJECTIVE_TOLERANCE || !oracle_feasible,
                "objective {} above Clarabel's {} (relative {excess:e})\n{solution:?}",
                solution.objective,
                oracle.objective
            );
        }
    }
}

fn quadratic<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    x: &[f64],
) -> f64 {
    let mut value = 0.0;
    for (row, xi) in problem.hessian.iter().zip(x) {
        value += xi * row.iter().zip(x).map(|(h, xj)| h * xj).sum::<f64>();
    }
    value
}

/// Clarabel's answer meets its own KKT conditions to 1e-7 (as the cross-check demands).
fn oracle_is_accurate<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    oracle: &qp_oracle::OracleSolution,
) -> bool {
    let (mut x, mut eq, mut ineq) = ([0.0; N], [0.0; ME], [0.0; MI]);
    x.copy_from_slice(&oracle.x);
    eq.copy_from_slice(&oracle.eq_multipliers);
    ineq.copy_from_slice(&oracle.ineq_multipliers);
    KktResiduals::evaluate(problem, &x, &eq, &ineq).worst() <= 1e-7
}

/// Whether `x` meets every equality by qp-lite's rule, |a·x − b| ≤ τ(‖a‖ + |b|) plus
/// round-off: Clarabel's tolerances are its own, and a relative KKT residual normalised by a
/// large x can hide an inconsistency that this rule, and qp-lite, count.
fn meets_equalities<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    tolerance: f64,
    x: &[f64],
) -> bool {
    problem
        .eq_matrix
        .iter()
        .zip(&problem.eq_rhs)
        .all(|(row, b)| {
            let value: f64 = row.iter().zip(x).map(|(a, x)| a * x).sum();
            let size: f64 = row.iter().zip(x).map(|(a, x)| (a * x).abs()).sum();
            let norm = row.iter().map(|a| a * a).sum::<f64>().sqrt();
            let round_off = 64.0 * (N as f64) * f64::EPSILON * (size + b.abs());
            (value - b).abs() <= tolerance * (norm + b.abs()) + round_off
        })
}

/// Whether `x` meets every inequality by qp-lite's rule (as `meets_equalities`).
fn meets_inequalities<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    tolerance: f64,
    x: &[f64],
) -> bool {
    problem
        .ineq_matrix
        .iter()
        .zip(&problem.ineq_rhs)
        .all(|(row, b)| {
            let value: f64 = row.iter().zip(x).map(|(a, x)| a * x).sum();
            let size: f64 = row.iter().zip(x).map(|(a, x)| (a * x).abs()).sum();
            let norm = row.iter().map(|a| a * a).sum::<f64>().sqrt();
            let round_off = 64.0 * (N as f64) * f64::EPSILON * (size + b.abs());
            value - b <= tolerance * (norm + b.abs()) + round_off
        })
}

/// Whether Clarabel's `verdict` survives shifting every inequality bound by MARGIN·(‖a‖ + |b|)
/// against it: tightened for a feasible verdict, loosened for an infeasible one (unused: an
/// infeasible verdict against a verified answer is not trusted).
fn robust<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    verdict: OracleStatus,
) -> bool {
    let direction = match verdict {
        OracleStatus::Solved => -1.0,
        OracleStatus::Infeasible => 1.0,
        OracleStatus::Failed => return false,
    };
    let mut shifted = *problem;
    for (row, b) in shifted.ineq_matrix.iter().zip(shifted.ineq_rhs.iter_mut()) {
        let norm = row.iter().map(|a| a * a).sum::<f64>().sqrt();
        *b += direction * MARGIN * (norm + b.abs());
    }
    qp_oracle::solve(&shifted, qp_oracle::reference_settings()).status == verdict
}

fn same_bits<const N: usize, const ME: usize, const MI: usize>(
    a: &Solution<N, ME, MI>,
    b: &Solution<N, ME, MI>,
) -> bool {
    let bits = |s: &Solution<N, ME, MI>| -> Vec<u64> {
        s.x.iter()
            .chain(&s.eq_multipliers)
            .chain(&s.ineq_multipliers)
            .chain(core::iter::once(&s.objective))
            .map(|v| v.to_bits())
            .collect()
    };
    a.status == b.status
        && a.active_set == b.active_set
        && a.iterations == b.iterations
        && bits(a) == bits(b)
}
