//! The one fixed-rate control loop of the host: a controller sampled every 1/rate seconds
//! whose output is held (zero-order hold) while the plant is integrated to the next tick.
//! The section 2.5 run, the walking simulator and everything built on it (sweeps, the
//! host-in-the-loop run) advance time through [`run_fixed_rate`].
//!
//! Owns the clock (tick times on an exact grid, sub-steps that end exactly on each tick);
//! the plant owns its integration and events inside a sub-step; the caller's control
//! closure owns what happens at a tick (compute, check, record).

use controller::ParameterError;

/// Largest number of control ticks one run may take: bounds the memory of a recorded run
/// (a walking tick's record is a few hundred bytes), so a mistyped duration or rate is an
/// error, not an allocation failure.
pub const MAX_TICKS: f64 = 2e7;

/// How often the controller runs and how finely the plant is integrated in between.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlClock {
    /// Control ticks per second.
    pub rate: f64,
    /// Integration sub-steps per tick.
    pub substeps: usize,
}

impl ControlClock {
    /// 1 kHz with 10 sub-steps: the thesis's controller rate and a 0.1 ms RK4 step.
    pub const DEFAULT: Self = Self {
        rate: 1000.0,
        substeps: 10,
    };

    /// Checks the rate (finite, positive) and the sub-step count (at least 1).
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::require_positive("control_rate", self.rate)?;
        ParameterError::require("substeps", self.substeps as f64, self.substeps >= 1, ">= 1")
    }

    /// The number of ticks in `duration` seconds, rounded; an error if the duration is not
    /// finite and positive or the count exceeds [`MAX_TICKS`].
    pub fn ticks_in(&self, duration: f64) -> Result<usize, ParameterError> {
        ParameterError::require_positive("duration", duration)?;
        let ticks = (duration * self.rate).round();
        ParameterError::require(
            "duration",
            duration,
            (1.0..=MAX_TICKS).contains(&ticks),
            "at least one and at most 2e7 control ticks (duration × rate)",
        )?;
        Ok(ticks as usize)
    }

    /// The tick period, s.
    #[must_use]
    pub fn period(&self) -> f64 {
        1.0 / self.rate
    }
}

/// A continuous plant integrated under a held input.
pub trait Plant {
    /// What is integrated.
    type State: Copy;
    /// What the controller holds between ticks.
    type Input;
    /// Why a run stops early (a failure, a step limit).
    type Stop;

    /// Advances `state` from time `t` by up to `h` with `input` held, and says how far it
    /// went. Events inside the sub-step (an impact) are the plant's to locate and apply, and
    /// so is what they do to the held input (after an impact relabels the legs, the same
    /// motor torques sit at other indices). A plant may stop at an event and ask for the
    /// controller to be sampled there ([`Advance::resample`]); otherwise the loop holds
    /// whatever `input` the plant leaves until the next tick.
    fn advance(
        &mut self,
        t: f64,
        state: &mut Self::State,
        input: &mut Self::Input,
        h: f64,
    ) -> Result<Advance, Self::Stop>;
}

/// How far a [`Plant::advance`] went.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Advance {
    /// Time integrated, s: the whole sub-step, or up to an event.
    pub elapsed: f64,
    /// Sample the controller now, at the event, before going on.
    pub resample: bool,
}

impl Advance {
    /// The whole sub-step of length `h`, no event.
    #[must_use]
    pub fn full(h: f64) -> Self {
        Self {
            elapsed: h,
            resample: false,
        }
    }
}

/// Where a run stopped early: the time and the plant's or the controller's reason.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stopped<S> {
    /// Time, s.
    pub t: f64,
    /// Why.
    pub reason: S,
}

/// Runs `ticks` control ticks from `state`. At tick k (time k/rate) `control(plant, k, t,
/// state)` returns the input to hold, or a reason to stop; the plant is then advanced to
/// the next tick in `clock.substeps` equal sub-steps, the last one ending exactly on the
/// tick so that rounding never shifts the grid. When the plant asks at an event, `control`
/// is called again there (same tick number, the event's time) and its input held for the
/// rest of the tick.
pub fn run_fixed_rate<P: Plant>(
    plant: &mut P,
    clock: &ControlClock,
    ticks: usize,
    state: &mut P::State,
    mut control: impl FnMut(&P, usize, f64, &P::State) -> Result<P::Input, P::Stop>,
) -> Result<(), Stopped<P::Stop>> {
    let dt = clock.period();
    let substeps = clock.substeps.max(1);
    let h = dt / substeps as f64;
    for tick in 0..ticks {
        let t = tick as f64 / clock.rate;
        let mut input = control(plant, tick, t, state).map_err(|reason| Stopped { t, reason })?;
        let mut elapsed = 0.0;
        for k in 0..substeps {
            let length = if k + 1 == substeps { dt - elapsed } else { h };
            let mut done = 0.0;
            while done < length {
                let now = t + elapsed + done;
                let step = plant
                    .advance(now, state, &mut input, length - done)
                    .map_err(|reason| Stopped { t: now, reason })?;
                done += step.elapsed;
                if step.resample {
                    let at = t + elapsed + done;
                    input = control(plant, tick, at, state)
                        .map_err(|reason| Stopped { t: at, reason })?;
                }
                if step.elapsed <= 0.0 && !step.resample {
                    break;
                }
            }
            elapsed += length;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ẋ = u with u = −x held per tick: the loop must hand the controller the state on the
    /// tick grid and integrate exactly dt between ticks.
    struct Integrator {
        advanced: f64,
    }

    impl Plant for Integrator {
        type State = f64;
        type Input = f64;
        type Stop = ();

        fn advance(&mut self, _t: f64, x: &mut f64, u: &mut f64, h: f64) -> Result<Advance, ()> {
            *x += *u * h;
            self.advanced += h;
            Ok(Advance::full(h))
        }
    }

    #[test]
    fn ticks_are_on_the_grid_and_sub_steps_cover_each_tick_exactly() {
        let clock = ControlClock {
            rate: 3.0,
            substeps: 7,
        };
        let mut plant = Integrator { advanced: 0.0 };
        let mut x = 1.0;
        let mut times = Vec::new();
        run_fixed_rate(&mut plant, &clock, 6, &mut x, |_, k, t, x| {
            times.push((k, t));
            Ok(-*x)
        })
        .unwrap();
        assert_eq!(times.len(), 6);
        for (k, t) in times {
            assert_eq!(t, k as f64 / 3.0);
        }
        assert!((plant.advanced - 2.0).abs() < 1e-14, "{}", plant.advanced);
        // Euler per tick with the held input: x_{k+1} = x_k (1 − dt).
        assert!((x - (1.0 - 1.0 / 3.0_f64).powi(6)).abs() < 1e-15);
    }

    #[test]
    fn a_stop_reports_its_time() {
        let clock = ControlClock::DEFAULT;
        let mut plant = Integrator { advanced: 0.0 };
        let mut x = 0.0;
        let stopped = run_fixed_rate(&mut plant, &clock, 100, &mut x, |_, k, _, _| {
            if k == 40 { Err(()) } else { Ok(1.0) }
        });
        assert_eq!(
            stopped,
            Err(Stopped {
                t: 0.04,
                reason: ()
            })
        );
    }

    #[test]
    fn impossible_clocks_and_durations_are_named() {
        let clock = ControlClock {
            rate: 1e12,
            substeps: 1,
        };
        assert_eq!(clock.ticks_in(1e9).unwrap_err().name, "duration");
        assert_eq!(
            ControlClock::DEFAULT
                .ticks_in(f64::INFINITY)
                .unwrap_err()
                .name,
            "duration"
        );
        let clock = ControlClock {
            rate: 1000.0,
            substeps: 0,
        };
        assert_eq!(clock.validate().unwrap_err().name, "substeps");
    }
}
