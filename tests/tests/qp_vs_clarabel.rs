//! qp-lite against Clarabel on seeded random problems: every class of
//! [`ProblemClass`](experiments::qp_fixtures::ProblemClass) at sizes from 2 variables to 24,
//! including the AMBER2 shape 12/3/24: 9,940 problems in the class sweep plus 1,000 more of
//! the AMBER2 shape. Each feasible one is also solved warm-started twice (from the right
//! active set and from a wrong one), which must give the same answer.

use testkit::qp_fixtures::{ProblemClass, ProblemGenerator};
use tests::{cross_check, cross_check_all_classes};

const PER_CLASS: usize = 140;

#[test]
fn small_problems_agree_with_clarabel() {
    // Five classes everywhere, contradicting equalities where ME ≥ 1.
    let classes = 5 + 5 + 6 + 6;
    let mut checked = 0;
    checked += cross_check_all_classes::<2, 0, 2>(11, PER_CLASS);
    checked += cross_check_all_classes::<2, 1, 3>(12, PER_CLASS);
    checked += cross_check_all_classes::<3, 0, 6>(13, PER_CLASS);
    checked += cross_check_all_classes::<4, 2, 5>(14, PER_CLASS);
    assert_eq!(checked, classes * PER_CLASS);
}

#[test]
fn medium_problems_agree_with_clarabel() {
    let classes = 4 * 6;
    let mut checked = 0;
    checked += cross_check_all_classes::<5, 1, 10>(21, PER_CLASS);
    checked += cross_check_all_classes::<6, 3, 12>(22, PER_CLASS);
    checked += cross_check_all_classes::<8, 2, 16>(23, PER_CLASS);
    checked += cross_check_all_classes::<10, 4, 20>(24, PER_CLASS);
    assert_eq!(checked, classes * PER_CLASS);
}

#[test]
fn amber2_sized_and_larger_problems_agree_with_clarabel() {
    // The AMBER2 shape only at 12/3/24.
    let classes = 7 + 6 + 6 + 6;
    let mut checked = 0;
    checked += cross_check_all_classes::<12, 3, 24>(31, PER_CLASS);
    checked += cross_check_all_classes::<16, 4, 30>(32, PER_CLASS);
    checked += cross_check_all_classes::<20, 5, 40>(33, PER_CLASS);
    checked += cross_check_all_classes::<24, 6, 48>(34, PER_CLASS);
    assert_eq!(checked, classes * PER_CLASS);
}

#[test]
fn a_thousand_more_amber2_shaped_problems_agree_with_clarabel() {
    let mut generator = ProblemGenerator::new(41);
    let report = cross_check::<12, 3, 24>(&mut generator, ProblemClass::Amber2Shape, 1000);
    assert_eq!(
        report.compared + report.oracle_failures + report.oracle_inexact,
        1000
    );
}
