//! What the ground does to the feet: the contact in each support (which feet it holds and
//! with what wrench), the checks of every contact limit, and the landing's impact.
//!
//! Owns the simulator's contact decisions; the integration and the events' location are
//! [`super`]'s, the two-foot mechanics [`crate::double_support`]'s.

use controller::biped::{
    BipedState, ContactWrench, DynamicsError, Kinematics, StepContext, Torques, index,
};

use super::{
    Contact, ContactLimit, CornerStrike, HybridSimulator, ImpactEvent, ROUND_OFF, Support,
    SwingGround,
};
use crate::double_support::{
    BothFeetDynamics, BothFeetImpact, FootHold, both_feet_dynamics, both_feet_impact, corner_strike,
};
use crate::failure::FailureKind;

/// What a landing does to the trailing foot ([`HybridSimulator::trailing_after_landing`]):
/// the impact that holds it, if the ground does, and whether that hold is within the
/// contact limits (judged after the landing foot's impulse).
pub(super) struct TrailingAfterLanding {
    held: Option<(FootHold, BothFeetImpact)>,
    verdict: Result<(), FailureKind>,
}

impl HybridSimulator {
    /// F^z (x_toe − x_cop) of a flat trailing foot's wrench: positive while its centre of
    /// pressure is behind the toe, zero as the foot starts to roll onto it. Smooth in the
    /// state, unlike the centre of pressure itself.
    pub(super) fn rolling_margin(&self, both: &BothFeetDynamics) -> f64 {
        let foot = self.model.parameters().foot;
        let w = both.held;
        w.vertical * foot.toe - (w.moment - foot.ankle_height * w.horizontal)
    }

    /// The event function of double support in `hold`, crossing zero from above when the
    /// other foot's contact changes: its normal force over the floor (it lifts off), and on
    /// a flat trailing foot [`Self::rolling_margin`] (it rolls onto its toe), on a landing
    /// foot turning about a corner [`Self::flat_gap`] (it comes down flat).
    pub(super) fn hold_event(
        &self,
        x: &BipedState,
        u: &Torques,
        push: Option<f64>,
        hold: FootHold,
    ) -> Result<f64, DynamicsError> {
        let both = self.both_feet(x, u, push, hold)?;
        let pressed = both.held.vertical - self.contact_floor();
        Ok(match hold {
            FootHold::Flat => pressed.min(self.rolling_margin(&both)),
            FootHold::Heel | FootHold::Toe if self.is_landing(x) => {
                pressed.min(self.flat_gap(x, hold))
            }
            FootHold::Heel | FootHold::Toe => pressed,
        })
    }

    /// Whether the swing foot is ahead of the stance foot: a foot down there is landing, one
    /// behind is trailing.
    pub(super) fn is_landing(&self, x: &BipedState) -> bool {
        self.model
            .swing_foot_ahead(&Kinematics::at_rest(&x.q))
            .value
            > 0.0
    }

    /// How far the free corner of a foot turning about its held corner (`hold` Heel or Toe)
    /// is above the held one, m: zero when the foot is flat.
    pub(super) fn flat_gap(&self, x: &BipedState, hold: FootHold) -> f64 {
        let [heel, toe] = self.model.swing_heel_toe(&Kinematics::at_rest(&x.q));
        match hold {
            FootHold::Toe => heel.position.y - toe.position.y,
            _ => toe.position.y - heel.position.y,
        }
    }

    /// Whether, at an event of double support in `hold`, a landing foot turning about a
    /// corner has come down flat (rather than lifted off).
    pub(super) fn comes_down_flat(&self, x: &BipedState, hold: FootHold) -> bool {
        hold != FootHold::Flat && self.is_landing(x) && self.flat_gap(x, hold) <= 0.0
    }

    /// The landing's event function, crossing zero from above when the swing foot meets the
    /// tile it lands on: the smaller of the guard h_R (the flat sole) and the lower corner's
    /// height over the scuffing depth (a pitched foot strikes that corner first, once the
    /// sole's give, the depth, is used up). For a foot that lands flat the two differ by the
    /// depth, and the landing is the guard's.
    pub(super) fn landing(&self, x: &BipedState, ground: &SwingGround) -> f64 {
        self.guard(x, ground)
            .min(self.lower_corner_over_depth(x, ground.ahead))
    }

    /// The swing foot's lower corner's height over the scuffing depth under a tile at
    /// `tile` m: zero when that corner is the depth into it.
    fn lower_corner_over_depth(&self, x: &BipedState, tile: f64) -> f64 {
        let [heel, toe] = self.model.swing_heel_toe(&Kinematics::at_rest(&x.q));
        heel.position.y.min(toe.position.y) - tile + self.settings.domain.penetration_tolerance
    }

    /// The trailing foot's event function just after a landing, crossing zero from above when
    /// its lower corner reaches the scuffing depth under the tile it lifted from: the torques
    /// in force bring it back down on that corner (a strike, then double support on it), as
    /// a landing foot's pitched corner strikes.
    pub(super) fn trailing_corner(&self, x: &BipedState, ground: &SwingGround) -> f64 {
        self.lower_corner_over_depth(x, ground.behind)
    }

    /// What the ground does to the old stance foot at a landing in `k`, given how fast the
    /// single-foot impact would send its heel and toe up (`velocities`, m/s): `None` if
    /// neither goes down faster than the lift-off tolerance (it leaves the ground);
    /// otherwise the impact that holds it too ([`both_feet_impact`]) — flat if neither
    /// corner rises faster than the tolerance and that impulse presses, on its sole, inside
    /// the cone; else on the corner driven down, whose impulse must press, inside the cone.
    pub(super) fn trailing_after_landing(
        &self,
        k: &Kinematics,
        velocities: [f64; 2],
    ) -> Result<TrailingAfterLanding, DynamicsError> {
        let tolerance = self.settings.lift_off_tolerance;
        let [heel, toe] = velocities;
        if heel.min(toe) >= -tolerance {
            return Ok(TrailingAfterLanding {
                held: None,
                verdict: Ok(()),
            });
        }
        if heel.max(toe) < tolerance {
            let flat = both_feet_impact(&self.model, k, FootHold::Flat)?;
            let w = ContactWrench::from_constraint_order(&flat.trailing);
            match self.contact_limits(&w, 0.0) {
                Ok(()) => {
                    return Ok(TrailingAfterLanding {
                        held: Some((FootHold::Flat, flat)),
                        verdict: Ok(()),
                    });
                }
                Err(ContactLimit::Slips) => {
                    let verdict = Err(FailureKind::TrailingFootSlipping {
                        horizontal: w.horizontal,
                        vertical: w.vertical,
                        friction: self.settings.friction,
                    });
                    return Ok(TrailingAfterLanding {
                        held: Some((FootHold::Flat, flat)),
                        verdict,
                    });
                }
                // Pressing off its sole, or pulled: not flat; on a corner, then.
                Err(ContactLimit::OffSole(_) | ContactLimit::Pulls) => {}
            }
        }
        let hold = if toe < heel {
            FootHold::Toe
        } else {
            FootHold::Heel
        };
        let on_corner = both_feet_impact(&self.model, k, hold)?;
        let w = ContactWrench::from_constraint_order(&on_corner.trailing);
        let verdict = if w.vertical <= 0.0 {
            Err(FailureKind::TrailingFootIntoGround {
                heel_toe_velocity: velocities,
            })
        } else {
            self.corner_limits(&w, false)
        };
        Ok(TrailingAfterLanding {
            held: Some((hold, on_corner)),
            verdict,
        })
    }

    /// Whether the swing foot's toe is lower than its heel.
    pub(super) fn toe_is_lower(&self, x: &BipedState) -> bool {
        let [heel, toe] = self.model.swing_heel_toe(&Kinematics::at_rest(&x.q));
        toe.position.y < heel.position.y
    }

    /// At a landing ([`Self::landing`]), the corner the swing foot struck first: `Some(true)`
    /// the toe, `Some(false)` the heel, `None` if it came down flat (the guard's).
    pub(super) fn struck_corner(&self, x: &BipedState, ground: &SwingGround) -> Option<bool> {
        (self.lower_corner_over_depth(x, ground.ahead) < self.guard(x, ground))
            .then_some(self.toe_is_lower(x))
    }

    /// The swing foot striking on its toe (`toe`) or heel in state `x` at `t`
    /// ([`corner_strike`]), landing (ahead of the stance foot) or trailing (just after a
    /// landing, behind it): the state after and the strike, once its impulse is checked (a
    /// landing foot ahead of the stance foot; pressing; inside the friction cone).
    pub(super) fn corner_strike(
        &self,
        x: &BipedState,
        toe: bool,
        t: f64,
        landing: bool,
    ) -> Result<(BipedState, CornerStrike), FailureKind> {
        let k = Kinematics::new(&x.q, &x.qd);
        let ahead = self.model.swing_foot_ahead(&k);
        if landing && ahead.value <= 0.0 {
            let skeleton = self.model.skeleton(&k);
            return Err(FailureKind::Scuffing {
                heel_height: skeleton.swing_foot.heel.y,
                toe_height: skeleton.swing_foot.toe.y,
                swing_foot_ahead: ahead.value,
            });
        }
        let (qd, impulse) = corner_strike(&self.model, &k, toe)?;
        if impulse.vertical <= 0.0 {
            return Err(FailureKind::ImpactPulls {
                vertical_impulse: impulse.vertical,
            });
        }
        if impulse.horizontal.abs() > self.settings.friction * impulse.vertical * (1.0 + ROUND_OFF)
        {
            let friction = self.settings.friction;
            return Err(if landing {
                FailureKind::ImpactSlips {
                    horizontal_impulse: impulse.horizontal,
                    vertical_impulse: impulse.vertical,
                    friction,
                }
            } else {
                FailureKind::TrailingFootSlipping {
                    horizontal: impulse.horizontal,
                    vertical: impulse.vertical,
                    friction,
                }
            });
        }
        let mut after = BipedState { q: x.q, qd };
        for i in [index::PX, index::PZ, index::SF] {
            after.qd[i] = 0.0;
        }
        let strike = CornerStrike {
            t,
            toe,
            impulse: [impulse.horizontal, impulse.vertical, impulse.moment],
            pitch: self.model.swing_foot(&k).pose.z,
        };
        Ok((after, strike))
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
        hold: FootHold,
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
        if hold == Some(FootHold::Flat) {
            let both = self.both_feet(x, u, push, FootHold::Flat)?;
            if both.held.vertical > self.contact_floor() && self.rolling_margin(&both) > 0.0 {
                return Ok(Contact {
                    support,
                    acceleration: both.acceleration,
                    stance: both.stance,
                    held: Some(both.held),
                });
            }
            hold = (both.held.vertical > self.contact_floor()).then_some(FootHold::Toe);
        }
        if let Some(corner @ (FootHold::Heel | FootHold::Toe)) = hold {
            let both = self.both_feet(x, u, push, corner)?;
            if both.held.vertical > self.contact_floor() {
                return Ok(Contact {
                    support: Support::Double(corner),
                    acceleration: both.acceleration,
                    stance: both.stance,
                    held: Some(both.held),
                });
            }
        }
        let single = self.dynamics(&Kinematics::new(&x.q, &x.qd), u, push)?;
        Ok(Contact {
            support: Support::Single,
            acceleration: single.acceleration,
            stance: single.wrench,
            held: None,
        })
    }

    /// A corner's force (a trailing toe, a landing heel or toe): inside the friction cone
    /// (it presses: it is double support only while it does).
    pub(super) fn corner_limits(
        &self,
        w: &ContactWrench,
        landing: bool,
    ) -> Result<(), FailureKind> {
        if w.horizontal.abs() > self.settings.friction * w.vertical * (1.0 + ROUND_OFF) {
            let (horizontal, vertical, friction) =
                (w.horizontal, w.vertical, self.settings.friction);
            return Err(if landing {
                FailureKind::LandingCornerSlipping {
                    horizontal,
                    vertical,
                    friction,
                }
            } else {
                FailureKind::TrailingFootSlipping {
                    horizontal,
                    vertical,
                    friction,
                }
            });
        }
        Ok(())
    }

    /// Checks the physical validity of the state `x` with torques `u` (and the push acting)
    /// during the step of `context`: the contact ([`Self::check_contact`]), then the posture. Called at
    /// every tick's start with the new torques and at every sub-step's end with the held
    /// ones; returns the contact.
    pub(super) fn check(
        &self,
        x: &BipedState,
        u: &Torques,
        push: Option<f64>,
        context: &StepContext,
        support: Support,
    ) -> Result<Contact, FailureKind> {
        let contact = self.check_contact(x, u, push, support)?;
        self.check_posture(x, context, contact.support)?;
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
        if let (Support::Double(FootHold::Heel | FootHold::Toe), Some(w)) =
            (contact.support, contact.held)
        {
            self.corner_limits(&w, self.is_landing(x))?;
        } else if let Some(w) = contact.held {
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

    /// A landing must be ahead of the stance foot: a swing foot that meets the ground
    /// behind it has scuffed (every landing, the stopping one too).
    fn landing_ahead(&self, k: &Kinematics) -> Result<(), FailureKind> {
        let ahead = self.model.swing_foot_ahead(k);
        if ahead.value <= 0.0 {
            let skeleton = self.model.skeleton(k);
            return Err(FailureKind::Scuffing {
                heel_height: skeleton.swing_foot.heel.y,
                toe_height: skeleton.swing_foot.toe.y,
                swing_foot_ahead: ahead.value,
            });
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
        self.landing_ahead(&k)?;
        let height = self.model.swing_height(&k);
        let single = self.model.impact(&k)?;
        // The old stance foot is the new swing foot, on the ground: does the impact lift it?
        let after_kinematics = Kinematics::new(&single.q, &single.qd);
        let single_trailing = self
            .model
            .swing_heel_toe(&after_kinematics)
            .map(|point| point.velocity(&single.qd).y);
        let trailing = self.trailing_after_landing(&k, single_trailing)?;
        let (q, qd, landing, velocity_after, trailing_impulse, trailing_hold) = match trailing.held
        {
            None => (
                single.q,
                single.qd,
                single.impulse,
                single.velocity_after,
                None,
                None,
            ),
            Some((hold, both)) => (
                both.q,
                both.qd,
                both.landing,
                both.velocity_after,
                Some(both.trailing),
                Some(hold),
            ),
        };
        let trailing_velocity = if trailing_hold.is_some() {
            [0.0; 2]
        } else {
            single_trailing
        };
        self.landing_limits(&ContactWrench::from_constraint_order(&landing))?;
        // The landing foot's impulse first, then what the ground does to the trailing foot.
        trailing.verdict?;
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
            trailing_hold,
            trailing_load: None,
            lift_off: trailing_hold.is_none().then_some(t),
            strike: None,
        })
    }

    /// The landing foot's impulse (Λx, Λz, Λφ) at its ankle: a positive normal component,
    /// its centre of pressure on the sole, inside the friction cone.
    fn landing_limits(&self, impulse: &ContactWrench) -> Result<(), FailureKind> {
        self.contact_limits(impulse, 0.0)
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
            })
    }

    /// The stopping landing ([`SimulationSettings::stop_at_landing`](super::SimulationSettings::stop_at_landing)):
    /// the swing foot in state `x` lands flat at `t` and the old stance foot is held flat
    /// too, the plastic impact with six constraints ([`both_feet_impact`] with
    /// [`FootHold::Flat`]), then the relabelling. Both feet are at rest after it. The checks:
    /// the swing foot ahead of the stance foot; the landing foot's impulse as at every
    /// landing (pressing, its centre of pressure on the sole, inside the cone); and the old
    /// stance foot's impulse Λ with the load F it carries into the landing (`load`, the
    /// ground's wrench on it just before, at its ankle) over the impact's duration t_impact
    /// ([`SimulationSettings::impact_duration`](super::SimulationSettings::impact_duration)):
    /// the ground's whole impulse on that foot over the impact, Λ + F·t_impact, pressing
    /// (Λ_z + F_z·t_impact < 0 means the load cannot cover the deficit and that foot would
    /// lift: [`FailureKind::StopTrailingFootLifts`]), its centre of pressure on its sole
    /// ([`FailureKind::TrailingFootTipping`]) and inside the cone
    /// ([`FailureKind::TrailingFootSlipping`]). A plastic impact is the limit of a contact
    /// whose impulse comes in a short time; over that time the foot's regular load keeps
    /// acting, which the limit t_impact → 0 drops (and then any pull lifts the foot). A zero
    /// impulse and load (a landing at rest on an unloaded foot) presses nothing and passes.
    pub fn stop_impact(
        &self,
        x: &BipedState,
        t: f64,
        context: &StepContext,
        load: &ContactWrench,
    ) -> Result<ImpactEvent, FailureKind> {
        let k = Kinematics::new(&x.q, &x.qd);
        self.landing_ahead(&k)?;
        let both = both_feet_impact(&self.model, &k, FootHold::Flat)?;
        self.landing_limits(&ContactWrench::from_constraint_order(&both.landing))?;
        let impulse = ContactWrench::from_constraint_order(&both.trailing);
        let duration = self.settings.impact_duration;
        // The ground's impulse on the old stance foot over the impact: the plastic impact's
        // and its load's over the impact's duration.
        let trailing = ContactWrench {
            horizontal: impulse.horizontal + load.horizontal * duration,
            vertical: impulse.vertical + load.vertical * duration,
            moment: impulse.moment + load.moment * duration,
        };
        if trailing.vertical < 0.0 {
            // What the landing alone would do to that foot, for the record.
            let single = self.model.impact(&k)?;
            let heel_toe_velocity = self
                .model
                .swing_heel_toe(&Kinematics::new(&single.q, &single.qd))
                .map(|point| point.velocity(&single.qd).y);
            return Err(FailureKind::StopTrailingFootLifts {
                vertical_impulse: impulse.vertical,
                load_impulse: load.vertical * duration,
                heel_toe_velocity,
            });
        }
        if trailing.vertical > 0.0 || trailing.horizontal != 0.0 {
            self.contact_limits(&trailing, 0.0)
                .map_err(|limit| match limit {
                    ContactLimit::OffSole(center_of_pressure) => FailureKind::TrailingFootTipping {
                        center_of_pressure,
                        sole: self.sole(),
                    },
                    ContactLimit::Pulls | ContactLimit::Slips => {
                        FailureKind::TrailingFootSlipping {
                            horizontal: trailing.horizontal,
                            vertical: trailing.vertical,
                            friction: self.settings.friction,
                        }
                    }
                })?;
        }
        let mut after = BipedState {
            q: both.q,
            qd: both.qd,
        };
        for i in [index::PX, index::PZ, index::SF] {
            after.qd[i] = 0.0;
        }
        let height = self.model.swing_height(&k);
        Ok(ImpactEvent {
            t,
            step: context.step as usize,
            before: *x,
            after,
            impulse: [both.landing.x, both.landing.y, both.landing.z],
            height_rate: height.rate(&x.qd),
            kinetic_energy: [
                self.model.kinetic_energy(&k),
                self.model
                    .kinetic_energy(&Kinematics::new(&x.q, &both.velocity_after)),
            ],
            trailing_foot_velocity: [0.0; 2],
            trailing_impulse: Some([both.trailing.x, both.trailing.y, both.trailing.z]),
            trailing_hold: Some(FootHold::Flat),
            trailing_load: Some([load.horizontal, load.vertical, load.moment]),
            lift_off: None,
            strike: None,
        })
    }
}
