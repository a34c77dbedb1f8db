//! What the ground does to the feet: the contact in each support (which feet it holds and
//! with what wrench), the checks of every contact limit, and the landing's impact.
//!
//! Owns the simulator's contact decisions; the integration and the events' location are
//! [`super`]'s, the two-foot mechanics [`crate::double_support`]'s.

use controller::biped::{
    BipedState, ContactWrench, DynamicsError, Kinematics, StepContext, Torques, index,
};

use super::{Contact, ContactLimit, HybridSimulator, ImpactEvent, ROUND_OFF, Support};
use crate::double_support::{BothFeetDynamics, TrailingHold, both_feet_dynamics, both_feet_impact};
use crate::failure::FailureKind;

impl HybridSimulator {
    /// F^z (x_toe − x_cop) of a flat trailing foot's wrench: positive while its centre of
    /// pressure is behind the toe, zero as the foot starts to roll onto it. Smooth in the
    /// state, unlike the centre of pressure itself.
    pub(super) fn rolling_margin(&self, both: &BothFeetDynamics) -> f64 {
        let foot = self.model.parameters().foot;
        let w = both.trailing;
        w.vertical * foot.toe - (w.moment - foot.ankle_height * w.horizontal)
    }

    /// The event function of double support in `hold`, crossing zero from above when the
    /// trailing foot's contact changes: on the flat foot the smaller of its normal force over
    /// the floor and [`Self::rolling_margin`]; on the toe, the normal force over the floor.
    pub(super) fn trailing_event(
        &self,
        x: &BipedState,
        u: &Torques,
        push: Option<f64>,
        hold: TrailingHold,
    ) -> Result<f64, DynamicsError> {
        let both = self.both_feet(x, u, push, hold)?;
        let pressed = both.trailing.vertical - self.contact_floor();
        Ok(match hold {
            TrailingHold::Flat => pressed.min(self.rolling_margin(&both)),
            TrailingHold::Toe => pressed,
        })
    }

    /// Below this normal force (round-off of the weight) a foot bears nothing: the stance
    /// foot's contact is lost, the trailing foot lifts off.
    pub(super) fn contact_floor(&self) -> f64 {
        let p = self.model.parameters();
        ROUND_OFF * p.total_mass() * p.gravity
    }

    /// The dynamics with both feet held.
    pub(super) fn both_feet(
        &self,
        x: &BipedState,
        u: &Torques,
        push: Option<f64>,
        hold: TrailingHold,
    ) -> Result<BothFeetDynamics, DynamicsError> {
        let k = Kinematics::new(&x.q, &x.qd);
        let external = push.map(|f| self.push_force(&k, f));
        both_feet_dynamics(&self.model, &k, u, external.as_ref(), hold)
    }

    /// The contact at `x` with `u` and `push` held, coming from `support`: double support
    /// while the ground presses the trailing foot (above [`Self::contact_floor`]), on its
    /// toe once a flat trailing foot's centre of pressure has reached the toe, single
    /// otherwise.
    pub(super) fn contact(
        &self,
        x: &BipedState,
        u: &Torques,
        push: Option<f64>,
        support: Support,
    ) -> Result<Contact, DynamicsError> {
        let mut hold = match support {
            Support::Single => None,
            Support::Double(hold) => Some(hold),
        };
        if hold == Some(TrailingHold::Flat) {
            let both = self.both_feet(x, u, push, TrailingHold::Flat)?;
            if both.trailing.vertical > self.contact_floor() && self.rolling_margin(&both) > 0.0 {
                return Ok(Contact {
                    support,
                    acceleration: both.acceleration,
                    stance: both.stance,
                    trailing: Some(both.trailing),
                });
            }
            hold = (both.trailing.vertical > self.contact_floor()).then_some(TrailingHold::Toe);
        }
        if hold == Some(TrailingHold::Toe) {
            let both = self.both_feet(x, u, push, TrailingHold::Toe)?;
            if both.trailing.vertical > self.contact_floor() {
                return Ok(Contact {
                    support: Support::Double(TrailingHold::Toe),
                    acceleration: both.acceleration,
                    stance: both.stance,
                    trailing: Some(both.trailing),
                });
            }
        }
        let single = self.dynamics(&Kinematics::new(&x.q, &x.qd), u, push)?;
        Ok(Contact {
            support: Support::Single,
            acceleration: single.acceleration,
            stance: single.wrench,
            trailing: None,
        })
    }

    /// A trailing toe's force: inside the friction cone (it presses: it is double support
    /// only while it does).
    pub(super) fn toe_limits(&self, w: &ContactWrench) -> Result<(), FailureKind> {
        if w.horizontal.abs() > self.settings.friction * w.vertical * (1.0 + ROUND_OFF) {
            return Err(FailureKind::TrailingFootSlipping {
                horizontal: w.horizontal,
                vertical: w.vertical,
                friction: self.settings.friction,
            });
        }
        Ok(())
    }

    /// Checks the physical validity of the state `x` with torques `u` (and the push acting)
    /// during `step`: the contact ([`Self::check_contact`]), then the posture. Called at
    /// every tick's start with the new torques and at every sub-step's end with the held
    /// ones; returns the contact.
    pub(super) fn check(
        &self,
        x: &BipedState,
        u: &Torques,
        push: Option<f64>,
        step: u32,
        support: Support,
    ) -> Result<Contact, FailureKind> {
        let contact = self.check_contact(x, u, push, support)?;
        self.check_posture(x, step)?;
        Ok(contact)
    }

    /// The contact limits in state `x` with torques `u` and the push acting, in `support`
    /// ([`Self::contact`]): on the stance foot a normal force above round-off of the weight,
    /// the centre of pressure on the sole and the force inside the friction cone
    /// ([`Self::contact_limits`]); on a trailing foot the ground still presses, its centre
    /// of pressure on its sole and its force inside the cone. The one contact check, at
    /// ticks, sub-step ends and the guard; returns the contact.
    pub(super) fn check_contact(
        &self,
        x: &BipedState,
        u: &Torques,
        push: Option<f64>,
        support: Support,
    ) -> Result<Contact, FailureKind> {
        let contact = self.contact(x, u, push, support)?;
        if let (Support::Double(TrailingHold::Toe), Some(w)) = (contact.support, contact.trailing) {
            self.toe_limits(&w)?;
        } else if let Some(w) = contact.trailing {
            self.contact_limits(&w, 0.0).map_err(|limit| match limit {
                // Not reached: the contact is double support only while the ground presses.
                ContactLimit::Pulls => FailureKind::PullingContact {
                    vertical: w.vertical,
                },
                ContactLimit::OffSole(center_of_pressure) => FailureKind::TrailingFootTipping {
                    center_of_pressure,
                    sole: self.sole(),
                },
                ContactLimit::Slips => FailureKind::TrailingFootSlipping {
                    horizontal: w.horizontal,
                    vertical: w.vertical,
                    friction: self.settings.friction,
                },
            })?;
        }
        let w = contact.stance;
        // A normal force at round-off of the weight is contact lost, not a centre of
        // pressure: the ratio (F^my − a F^fx)/F^fz of two round-off values means nothing.
        self.contact_limits(&w, self.contact_floor())
            .map_err(|limit| match limit {
                ContactLimit::Pulls => FailureKind::PullingContact {
                    vertical: w.vertical,
                },
                ContactLimit::OffSole(center_of_pressure) => FailureKind::Tipping {
                    center_of_pressure,
                    sole: self.sole(),
                },
                ContactLimit::Slips => FailureKind::Slipping {
                    horizontal: w.horizontal,
                    vertical: w.vertical,
                    friction: self.settings.friction,
                },
            })?;
        Ok(contact)
    }

    /// The sole's extent behind (negative) and ahead of the ankle, m.
    pub(super) fn sole(&self) -> [f64; 2] {
        let foot = self.model.parameters().foot;
        [-foot.heel, foot.toe]
    }

    /// The limits of a flat foot's contact, for a force and an impulse alike (both act at
    /// the ankle as (x, z, moment)): the normal component above `floor`, the centre of
    /// pressure ([`ContactWrench::center_of_pressure`]) on the sole, the tangential
    /// component inside the friction cone, in that order; ties within [`ROUND_OFF`].
    pub(super) fn contact_limits(
        &self,
        reaction: &ContactWrench,
        floor: f64,
    ) -> Result<(), ContactLimit> {
        let foot = self.model.parameters().foot;
        if reaction.vertical <= floor {
            return Err(ContactLimit::Pulls);
        }
        let sole = self.sole();
        let slack = ROUND_OFF * (foot.heel + foot.toe);
        if let Some(cop) = reaction
            .center_of_pressure(foot.ankle_height)
            .filter(|cop| *cop < sole[0] - slack || *cop > sole[1] + slack)
        {
            return Err(ContactLimit::OffSole(cop));
        }
        if reaction.horizontal.abs()
            > self.settings.friction * reaction.vertical * (1.0 + ROUND_OFF)
        {
            return Err(ContactLimit::Slips);
        }
        Ok(())
    }

    /// What the simulator does at the guard: the plastic impact of the swing foot in state
    /// `x` at time `t`, its checks and the relabelling. The trailing foot leaves the ground
    /// at the impact if the single-foot impact sends it up; if it would send it into the
    /// ground, the ground stops it too ([`both_feet_impact`]) and both feet stay down. The
    /// checks: the swing foot ahead of the stance foot; the impulse (Λx, Λz, Λφ) on the
    /// landing foot at its ankle with a positive normal component, its centre of pressure
    /// (Λφ − a Λx)/Λz on the new stance sole and inside the friction cone; the trailing
    /// foot's impulse, if it has one, pressing, on its sole and inside the cone.
    pub fn impact(
        &self,
        x: &BipedState,
        t: f64,
        context: &StepContext,
    ) -> Result<ImpactEvent, FailureKind> {
        let k = Kinematics::new(&x.q, &x.qd);
        let ahead = self.model.swing_foot_ahead(&k);
        let height = self.model.swing_height(&k);
        if ahead.value <= 0.0 {
            let skeleton = self.model.skeleton(&k);
            return Err(FailureKind::Scuffing {
                heel_height: skeleton.swing_foot.heel.y,
                toe_height: skeleton.swing_foot.toe.y,
                swing_foot_ahead: ahead.value,
            });
        }
        let single = self.model.impact(&k)?;
        // The old stance foot is the new swing foot, on the ground: does the impact lift it?
        let after_kinematics = Kinematics::new(&single.q, &single.qd);
        let single_trailing = self
            .model
            .swing_heel_toe(&after_kinematics)
            .map(|point| point.velocity(&single.qd).y);
        let lifts = single_trailing
            .iter()
            .all(|v| *v >= -self.settings.lift_off_tolerance);
        let (q, qd, landing, velocity_after, trailing_impulse, trailing_velocity) = if lifts {
            (
                single.q,
                single.qd,
                single.impulse,
                single.velocity_after,
                None,
                single_trailing,
            )
        } else {
            let both = both_feet_impact(&self.model, &k)?;
            (
                both.q,
                both.qd,
                both.landing,
                both.velocity_after,
                Some(both.trailing),
                [0.0; 2],
            )
        };
        let impulse = ContactWrench::from_constraint_order(&landing);
        self.contact_limits(&impulse, 0.0)
            .map_err(|limit| match limit {
                ContactLimit::Pulls => FailureKind::ImpactPulls {
                    vertical_impulse: impulse.vertical,
                },
                ContactLimit::OffSole(center_of_pressure) => FailureKind::ImpactOffSole {
                    center_of_pressure,
                    sole: self.sole(),
                },
                ContactLimit::Slips => FailureKind::ImpactSlips {
                    horizontal_impulse: impulse.horizontal,
                    vertical_impulse: impulse.vertical,
                    friction: self.settings.friction,
                },
            })?;
        if let Some(trailing) = &trailing_impulse {
            let reaction = ContactWrench::from_constraint_order(trailing);
            self.contact_limits(&reaction, 0.0)
                .map_err(|limit| match limit {
                    // Sent down by the single-foot impact and pulled back by the two-foot one:
                    // neither holds.
                    ContactLimit::Pulls => FailureKind::TrailingFootIntoGround {
                        heel_toe_velocity: single_trailing,
                    },
                    ContactLimit::OffSole(center_of_pressure) => FailureKind::TrailingFootTipping {
                        center_of_pressure,
                        sole: self.sole(),
                    },
                    ContactLimit::Slips => FailureKind::TrailingFootSlipping {
                        horizontal: reaction.horizontal,
                        vertical: reaction.vertical,
                        friction: self.settings.friction,
                    },
                })?;
        }
        let mut after = BipedState { q, qd };
        // The new stance foot is at rest by construction (to rounding); hold it exactly.
        for i in [index::PX, index::PZ, index::SF] {
            after.qd[i] = 0.0;
        }
        Ok(ImpactEvent {
            t,
            step: context.step as usize,
            before: *x,
            after,
            impulse: [landing.x, landing.y, landing.z],
            height_rate: height.rate(&x.qd),
            kinetic_energy: [
                self.model.kinetic_energy(&k),
                self.model
                    .kinetic_energy(&Kinematics::new(&x.q, &velocity_after)),
            ],
            trailing_foot_velocity: trailing_velocity,
            trailing_impulse: trailing_impulse.map(|v| [v.x, v.y, v.z]),
            lift_off: trailing_impulse.is_none().then_some(t),
        })
    }
}
