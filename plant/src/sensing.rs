//! What the controller is told, as against what the plant is: encoder quantisation and
//! Gaussian noise on the joint angles and rates, and a delay of whole ticks between the
//! measurement and the torque it produces. A wrapper around any [`TorqueController`], so the
//! simulator and the controller stay as they are.
//!
//! The stance foot's pose (p_x, p_z, θ_sf) is not measured: the controller assumes it, as a
//! robot with a flat foot on the floor does, so it is passed through. The step latch q⁺ in
//! the [`StepContext`] is the plant's.

use std::collections::VecDeque;

use controller::biped::{
    BipedState, JOINTS, StepContext, TorqueController, Torques, index, relabel_torques,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

/// How the joints are measured and how late the torques arrive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sensing {
    /// Encoder counts per joint revolution (the angle is rounded to a count), if quantised.
    pub encoder_counts: Option<u32>,
    /// Standard deviation of the noise added to each joint angle, rad.
    pub angle_noise: f64,
    /// Standard deviation of the noise added to each joint rate, rad/s.
    pub rate_noise: f64,
    /// Ticks between a measurement and the application of its torques (0: the same tick).
    pub delay_ticks: usize,
    /// Seed of the noise.
    pub seed: u64,
}

impl Sensing {
    /// Exact, immediate measurement.
    pub const PERFECT: Self = Self {
        encoder_counts: None,
        angle_noise: 0.0,
        rate_noise: 0.0,
        delay_ticks: 0,
        seed: 0,
    };

    /// Whether it changes anything.
    #[must_use]
    pub fn is_perfect(&self) -> bool {
        self.encoder_counts.is_none()
            && self.angle_noise == 0.0
            && self.rate_noise == 0.0
            && self.delay_ticks == 0
    }
}

/// `inner` seen through `sensing`.
pub struct Sensed<C> {
    inner: C,
    sensing: Sensing,
    rng: ChaCha8Rng,
    angle_noise: Option<Normal<f64>>,
    rate_noise: Option<Normal<f64>>,
    /// Torques computed but not yet applied, oldest first, with the step they belong to.
    pending: VecDeque<(u32, Torques)>,
}

impl<C: TorqueController> Sensed<C> {
    /// Wraps `inner`. Noise levels that are not finite and non-negative count as none.
    pub fn new(inner: C, sensing: Sensing) -> Self {
        let normal = |sigma: f64| {
            (sigma.is_finite() && sigma > 0.0)
                .then(|| Normal::new(0.0, sigma).ok())
                .flatten()
        };
        Self {
            inner,
            rng: ChaCha8Rng::seed_from_u64(sensing.seed),
            angle_noise: normal(sensing.angle_noise),
            rate_noise: normal(sensing.rate_noise),
            sensing,
            pending: VecDeque::new(),
        }
    }

    /// The wrapped controller.
    pub fn inner(&self) -> &C {
        &self.inner
    }

    /// The wrapped controller, to take its records.
    pub fn into_inner(self) -> C {
        self.inner
    }

    fn measure(&mut self, state: &BipedState) -> BipedState {
        let mut measured = *state;
        let quantum = self
            .sensing
            .encoder_counts
            .filter(|&n| n > 0)
            .map(|n| std::f64::consts::TAU / f64::from(n));
        for i in index::JOINT_START..index::JOINT_START + JOINTS {
            if let Some(q) = quantum {
                measured.q[i] = (measured.q[i] / q).round() * q;
            }
            if let Some(noise) = &self.angle_noise {
                measured.q[i] += noise.sample(&mut self.rng);
            }
            if let Some(noise) = &self.rate_noise {
                measured.qd[i] += noise.sample(&mut self.rng);
            }
        }
        measured
    }
}

impl<C: TorqueController> TorqueController for Sensed<C> {
    fn torques(&mut self, t: f64, state: &BipedState, step: &StepContext) -> Torques {
        let measured = self.measure(state);
        let fresh = self.inner.torques(t, &measured, step);
        if self.sensing.delay_ticks == 0 {
            return fresh;
        }
        // Torques computed in an earlier step drive the same motors, which now sit at the
        // other leg's indices.
        for (computed_in, u) in &mut self.pending {
            if *computed_in != step.step {
                *u = relabel_torques(u);
                *computed_in = step.step;
            }
        }
        self.pending.push_back((step.step, fresh));
        if self.pending.len() > self.sensing.delay_ticks {
            self.pending.pop_front().map_or(fresh, |(_, u)| u)
        } else {
            // Nothing has arrived yet: the first torques are applied until the pipeline fills.
            self.pending.front().map_or(fresh, |&(_, u)| u)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use controller::biped::Coordinates;

    /// Returns torques that name the call (u₀ = call number, u₅ = −call number) and keeps
    /// the states it was shown.
    struct Counter {
        calls: f64,
        seen: Vec<BipedState>,
    }

    impl TorqueController for Counter {
        fn torques(&mut self, _t: f64, state: &BipedState, _step: &StepContext) -> Torques {
            self.calls += 1.0;
            self.seen.push(*state);
            let mut u = Torques::zeros();
            u[0] = self.calls;
            u[5] = -self.calls;
            u
        }
    }

    fn counter() -> Counter {
        Counter {
            calls: 0.0,
            seen: Vec::new(),
        }
    }

    fn context(step: u32) -> StepContext {
        StepContext {
            step,
            started_at: 0.0,
            start_configuration: Coordinates::zeros(),
        }
    }

    #[test]
    fn a_delay_applies_the_torques_of_that_many_ticks_before_relabelled_across_an_impact() {
        let state = BipedState {
            q: Coordinates::zeros(),
            qd: Coordinates::zeros(),
        };
        let mut sensed = Sensed::new(
            counter(),
            Sensing {
                delay_ticks: 2,
                ..Sensing::PERFECT
            },
        );
        let applied: Vec<Torques> = (0..6)
            .map(|k| sensed.torques(0.0, &state, &context(u32::from(k >= 4))))
            .collect();
        // The pipeline fills with the first torques, then lags by two calls.
        assert_eq!(applied[0][0], 1.0);
        assert_eq!(applied[1][0], 1.0);
        assert_eq!(applied[2][0], 1.0);
        assert_eq!(applied[3][0], 2.0);
        // Calls 3 and 4 were computed before the impact at call 5: their stance-ankle torque
        // now drives the swing ankle (index 5), and the other way round.
        assert_eq!((applied[4][0], applied[4][5]), (-3.0, 3.0));
        assert_eq!((applied[5][0], applied[5][5]), (-4.0, 4.0));
    }

    #[test]
    fn encoders_round_the_angles_and_the_noise_has_its_standard_deviation() {
        let mut q = Coordinates::zeros();
        for i in index::JOINT_START..index::JOINT_START + JOINTS {
            q[i] = 0.1 * i as f64 + 0.0123;
        }
        let state = BipedState {
            q,
            qd: Coordinates::zeros(),
        };
        let counts = 1024;
        let quantum = std::f64::consts::TAU / f64::from(counts);
        let mut rounded = Sensed::new(
            counter(),
            Sensing {
                encoder_counts: Some(counts),
                ..Sensing::PERFECT
            },
        );
        rounded.torques(0.0, &state, &context(0));
        let seen = rounded.inner().seen[0];
        for i in index::JOINT_START..index::JOINT_START + JOINTS {
            let counts = seen.q[i] / quantum;
            assert!((counts - counts.round()).abs() < 1e-9);
            assert!((seen.q[i] - q[i]).abs() <= 0.5 * quantum + 1e-15);
        }
        // The stance foot's pose is assumed, not measured.
        assert_eq!(seen.q.fixed_rows::<3>(0), q.fixed_rows::<3>(0));

        let sigma = 0.05;
        let mut noisy = Sensed::new(
            counter(),
            Sensing {
                rate_noise: sigma,
                seed: 3,
                ..Sensing::PERFECT
            },
        );
        for _ in 0..2000 {
            noisy.torques(0.0, &state, &context(0));
        }
        let rates: Vec<f64> = noisy
            .inner()
            .seen
            .iter()
            .flat_map(|s| {
                s.qd.iter()
                    .skip(index::JOINT_START)
                    .copied()
                    .collect::<Vec<_>>()
            })
            .collect();
        let n = rates.len() as f64;
        let mean = rates.iter().sum::<f64>() / n;
        let std = (rates.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        assert!(mean.abs() < 3.0 * sigma / n.sqrt() * 2.0, "{mean}");
        assert!((std / sigma - 1.0).abs() < 0.05, "{std}");
    }
}
