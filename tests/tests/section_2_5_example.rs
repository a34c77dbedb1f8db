//! The thesis's section 2.5 example end to end (Fig. 2.1): the host simulation of the
//! CLF-CBF-QP controller at 1 kHz with a zero-order hold, every QP cross-checked against
//! Clarabel, and the same CLF without barriers for comparison.

use controller::example::ExampleParameters;
use experiments::runs::section_2_5::{ExampleRunSettings, run};

fn settings(barriers: bool) -> ExampleRunSettings {
    ExampleRunSettings {
        parameters: ExampleParameters {
            barriers,
            ..ExampleParameters::default()
        },
        ..ExampleRunSettings::default()
    }
}

/// x₁ never leaves [−0.4, 0.4] over 20 s (checked at every RK4 sub-step), the controller
/// never faults, and qp-lite's u agrees with Clarabel's to 1e-6 on every tick.
#[test]
fn barriers_keep_x1_inside_the_bounds_and_qp_lite_agrees_with_clarabel() {
    let summary = run(&settings(true)).unwrap().summary;
    println!("{summary}");
    assert_eq!(summary.ticks, 20_000);
    assert!(summary.smallest_margin > 0.0, "{}", summary.smallest_margin);
    assert_eq!(summary.faults, 0);
    let check = summary.cross_check.expect("cross-checked");
    assert_eq!(check.clarabel_failures, 0);
    assert!(
        check.largest_difference < 1e-6,
        "{:e}",
        check.largest_difference
    );
}

/// Without the barriers the same CLF tracks 0.5 sin t (RMS error after 5 s below 2e-3)
/// and therefore leaves the bounds: the barriers, not the CLF, keep x₁ inside.
#[test]
fn clf_alone_tracks_the_reference_and_leaves_the_bounds() {
    let summary = run(&settings(false)).unwrap().summary;
    println!("{summary}");
    assert!(
        summary.rms_tracking_error_after_5s < 2e-3,
        "{:e}",
        summary.rms_tracking_error_after_5s
    );
    assert!(summary.x1_max > 0.45 && summary.x1_min < -0.45);
    assert!(summary.smallest_margin < 0.0);
    assert!(
        summary
            .cross_check
            .expect("cross-checked")
            .largest_difference
            < 1e-6
    );
}
