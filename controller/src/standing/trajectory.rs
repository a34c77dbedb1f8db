//! Minimum-jerk trajectories for the posture's set-point: what the start (rest to the gait's
//! rates) and the stop (a landing's rates to rest) move the three posture outputs along.
//!
//! Owns [`MinimumJerk`] (one output's quintic between two rates) and
//! [`posture_reference`] (three of them sampled into a [`PostureReference`]). Does not own
//! when a trajectory starts or where it ends: [`super::initiation`] and [`super::settle`]
//! choose those.

use super::posture::{POSTURE_OUTPUTS, Posture, PostureReference};

/// A quintic from (y₀, ẏ₀, 0) at t = 0 to (y_T, ẏ_T, 0) at t = T, then y_T moving on at ẏ_T:
/// the minimum-jerk trajectory between two rates (acceleration continuous at both ends). A
/// stop ends at rest (ẏ_T = 0); gait initiation starts at rest and ends at the gait's rates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MinimumJerk {
    start: f64,
    rate: f64,
    target: f64,
    end_rate: f64,
    duration: f64,
}

impl MinimumJerk {
    /// From `start` at `rate` to `target` at rest over `duration` s.
    #[must_use]
    pub fn new(start: f64, rate: f64, target: f64, duration: f64) -> Self {
        Self::between(start, rate, target, 0.0, duration)
    }

    /// From `start` at `rate` to `target` at `end_rate` over `duration` s.
    #[must_use]
    pub fn between(start: f64, rate: f64, target: f64, end_rate: f64, duration: f64) -> Self {
        Self {
            start,
            rate,
            target,
            end_rate,
            duration,
        }
    }

    /// (y, ẏ, ÿ) at `t` s from the start (before it, the start's value at its rate's
    /// quintic, t clamped to 0).
    #[must_use]
    pub fn at(&self, t: f64) -> [f64; 3] {
        let big_t = self.duration;
        if t >= big_t {
            return [
                self.target + self.end_rate * (t - big_t),
                self.end_rate,
                0.0,
            ];
        }
        let s = t.max(0.0) / big_t;
        let v = self.rate * big_t;
        let e = self.target - self.start - v;
        let w = (self.end_rate - self.rate) * big_t;
        let (c3, c4, c5) = (10.0 * e - 4.0 * w, 7.0 * w - 15.0 * e, 6.0 * e - 3.0 * w);
        let y = self.start + v * s + s * s * s * (c3 + s * (c4 + s * c5));
        let rate = (v + s * s * (3.0 * c3 + s * (4.0 * c4 + s * 5.0 * c5))) / big_t;
        let acceleration = s * (6.0 * c3 + s * (12.0 * c4 + s * 20.0 * c5)) / (big_t * big_t);
        [y, rate, acceleration]
    }
}

/// The posture reference of three minimum-jerk trajectories (hip ahead, hip height, torso)
/// at `t`.
#[must_use]
pub fn posture_reference(jerk: &[MinimumJerk; POSTURE_OUTPUTS], t: f64) -> PostureReference {
    let samples = jerk.map(|j| j.at(t));
    PostureReference {
        value: Posture {
            hip_ahead: samples[0][0],
            hip_height: samples[1][0],
            torso: samples[2][0],
        },
        rate: samples.map(|s| s[1]),
        acceleration: samples.map(|s| s[2]),
    }
}

#[cfg(test)]
mod tests {
    use super::MinimumJerk;

    /// Both ends: value, rate and zero acceleration, and the rate the derivative of the value.
    #[test]
    fn the_quintic_meets_its_ends() {
        let j = MinimumJerk::between(0.1, -0.2, 0.4, 0.3, 0.7);
        let [y0, v0, a0] = j.at(0.0);
        assert!((y0 - 0.1).abs() < 1e-15 && (v0 + 0.2).abs() < 1e-15 && a0 == 0.0);
        let [y1, v1, a1] = j.at(0.7 - 1e-12);
        assert!((y1 - 0.4).abs() < 1e-9 && (v1 - 0.3).abs() < 1e-9 && a1.abs() < 1e-8);
        for k in 1..69 {
            let t = f64::from(k) * 0.01;
            let h = 1e-6;
            let numeric = (j.at(t + h)[0] - j.at(t - h)[0]) / (2.0 * h);
            assert!((numeric - j.at(t)[1]).abs() < 1e-8, "{t}");
            let numeric = (j.at(t + h)[1] - j.at(t - h)[1]) / (2.0 * h);
            assert!((numeric - j.at(t)[2]).abs() < 1e-6, "{t}");
        }
    }
}
