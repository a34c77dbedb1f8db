//! Properties of the walking tick over arbitrary finite inputs (proptest): whatever the state
//! and the step latch, every tick's torques are finite, and a tick either computes fresh
//! torques or says why not and holds the last ones.

use controller::biped::{BipedModel, BipedParameters, BipedState, Coordinates, DOF, StepContext};
use controller::walking::{TickStatus, WalkingController, WalkingParameters};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

/// A finite value: mostly of a walking size, sometimes huge or tiny, so overflow inside the
/// model is reached too.
fn finite(typical: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -typical..typical,
        1 => -1e300..1e300_f64,
        1 => -1e-300..1e-300_f64,
    ]
}

fn coordinates(typical: f64) -> impl Strategy<Value = Coordinates> {
    proptest::collection::vec(finite(typical), DOF).prop_map(|v| Coordinates::from_column_slice(&v))
}

/// Near a walking posture (the thesis's q0, joints within ±0.4 rad, rates within ±5 rad/s)
/// most of the time, so most ticks reach the QP; otherwise anywhere finite.
fn state() -> impl Strategy<Value = BipedState> {
    let q0 = controller::biped::thesis_initial_configuration(0.0508);
    // The swing knee bent further than at q0, so the swing sole is off the ground.
    let joints = (
        -0.2..0.2_f64,
        0.0..0.3_f64,
        -0.3..0.3_f64,
        -0.3..0.3_f64,
        0.1..0.8_f64,
        -0.3..0.3_f64,
    );
    let near = (joints, proptest::collection::vec(-5.0..5.0_f64, DOF)).prop_map(
        move |((sa, sk, sh, nsh, nsk, nsa), qd)| {
            let mut q = q0;
            for (i, dq) in (3..DOF).zip([sa, sk, sh, nsh, nsk, nsa]) {
                q[i] += dq;
            }
            let mut rates = Coordinates::from_column_slice(&qd);
            for rate in rates.iter_mut().take(3) {
                *rate = 0.0;
            }
            BipedState { q, qd: rates }
        },
    );
    let anywhere = (coordinates(1.5), coordinates(10.0)).prop_map(|(q, qd)| BipedState { q, qd });
    prop_oneof![3 => near, 1 => anywhere]
}

proptest! {
    // Shrunk failures are kept next to this file and replayed first on every run.
    #![proptest_config(ProptestConfig {
        cases: 2000,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "tests/tick_properties.proptest-regressions",
        ))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn every_tick_from_a_finite_state_gives_finite_torques(
        states in proptest::collection::vec((state(), coordinates(1.5)), 1..6),
        barriers in any::<bool>(),
    ) {
        let model = BipedModel::new(BipedParameters::default()).unwrap();
        let mut parameters = WalkingParameters::thesis();
        if !barriers {
            parameters.mode = controller::walking::ControlMode::ClfQp;
        }
        let mut controller = WalkingController::new(model, parameters).unwrap();
        let mut last = controller::biped::Torques::zeros();
        for (state, start) in &states {
            let start = if start[0].abs() < 0.5 { state.q + start * 0.1 } else { *start };
            let step = StepContext { step: 0, started_at: 0.0, start_configuration: start };
            let report = controller.update(state, &step);
            prop_assert!(report.torques.iter().all(|u| u.is_finite()), "{:?}", report);
            if let TickStatus::Held(_) = report.status {
                prop_assert_eq!(report.torques, last);
            }
            last = report.torques;
        }
    }
}
