//! The hybrid simulator run as a user runs it: a limp robot falls the way physics says
//! (energy conserved while the stance foot is held, Newton's law for the centre of mass, a
//! named failure when contact changes), a joint-PD posture holds for 5 s with the centre of
//! pressure inside the foot, and a swing foot driven into the ground produces an impact
//! located in time to 1e-9 s, after which the relabelled robot goes on.

use controller::biped::{
    BipedModel, BipedParameters, BipedState, Coordinates, Kinematics, StepContext,
    TorqueController, Torques, index,
};
use plant::{FailureKind, HybridSimulator, Outcome, SimulationSettings};
use testkit::controllers::{JointPd, Limp};
use testkit::postures::{joint_angles, one_legged_stance};

fn model() -> BipedModel {
    BipedModel::new(BipedParameters::default()).unwrap()
}

#[test]
fn joint_pd_holds_a_standing_posture_for_5_s_with_the_cop_inside_the_foot() {
    let model = model();
    let q = one_legged_stance(&model, 0.05);
    let settings = SimulationSettings::for_model(&model, 5.0);
    let sim = HybridSimulator::new(model, settings).unwrap();
    let mut pd = JointPd::new(model, joint_angles(&q), 300.0, 30.0);
    // Start slightly off the target so the PD has something to do.
    let mut start = q;
    start[index::SH] += 0.05;
    let run = sim.run(
        &mut pd,
        BipedState {
            q: start,
            qd: Coordinates::zeros(),
        },
    );
    assert_eq!(run.outcome, Outcome::Completed, "{:?}", run.outcome);
    assert_eq!(run.samples.len(), 5000);
    let foot = model.parameters().foot;
    let cop: Vec<f64> = run
        .samples
        .iter()
        .map(|s| s.wrench.center_of_pressure(foot.ankle_height).unwrap())
        .collect();
    let (lo, hi) = cop
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &c| {
            (a.min(c), b.max(c))
        });
    println!(
        "CoP over 5 s: [{lo:+.4}, {hi:+.4}] m, sole [-{}, {}]",
        foot.heel, foot.toe
    );
    assert!(lo > -foot.heel && hi < foot.toe);
    let last = run.samples.last().unwrap();
    assert!((last.state.q[index::SH] - q[index::SH]).abs() < 1e-3);
    // Static balance at the end: CoP under the centre of mass, weight on the foot.
    let weight = model.parameters().total_mass() * model.parameters().gravity;
    assert!((last.wrench.vertical - weight).abs() < 1e-3 * weight);
    let com = model.center_of_mass(&Kinematics::at_rest(&last.state.q));
    assert!((cop.last().unwrap() - com.x).abs() < 1e-3);
}

#[test]
fn limp_robot_falls_conserving_energy_until_contact_changes() {
    let model = model();
    let q = one_legged_stance(&model, 0.05);
    let settings = SimulationSettings::for_model(&model, 3.0);
    let sim = HybridSimulator::new(model, settings).unwrap();
    let run = sim.run(
        &mut Limp,
        BipedState {
            q,
            qd: Coordinates::zeros(),
        },
    );
    let Outcome::Failed(failure) = run.outcome else {
        panic!("a limp robot cannot stand: {:?}", run.outcome);
    };
    println!("limp robot: {failure}");
    // The first change of contact: the swing foot reaching the ground (on a corner, or flat
    // at the guard), or the failure if it comes first.
    let changed = run.impacts.first().map_or(failure.t, |landing| {
        landing.strike.map_or(landing.t, |s| s.t)
    });
    println!("first contact change at {changed:.4} s");
    assert!(changed > 0.01 && changed < 3.0);
    let samples: Vec<_> = run.samples.iter().filter(|s| s.t < changed).collect();
    assert!(samples.len() > 10);
    // Until then only the stance foot's contact acts, and it does no work.
    let e0 = samples[0].energy;
    let exchanged = samples
        .iter()
        .map(|s| model.kinetic_energy(&Kinematics::new(&s.state.q, &s.state.qd)))
        .fold(0.0, f64::max);
    let drift = samples
        .iter()
        .map(|s| (s.energy - e0).abs())
        .fold(0.0, f64::max);
    println!(
        "energy drift {:.3e} J of {exchanged:.3} J exchanged ({:.3e} relative)",
        drift,
        drift / exchanged
    );
    assert!(drift / exchanged < 1e-8);
    // The hip went down, and Newton's law holds for the centre of mass:
    // M·a_com = (F^fx, F^fz − M g), a_com by central differences of the recorded COM.
    let hip_height = |q: &Coordinates| model.skeleton(&Kinematics::at_rest(q)).hip.y;
    let first_hip = hip_height(&samples[0].state.q);
    let last_hip = hip_height(&samples.last().unwrap().state.q);
    assert!(last_hip < first_hip);
    let p = model.parameters();
    let (m, g) = (p.total_mass(), p.gravity);
    let com = |k: usize| model.center_of_mass(&Kinematics::at_rest(&samples[k].state.q));
    let dt = samples[1].t - samples[0].t;
    for k in (1..samples.len() - 1).step_by(7) {
        let accel = (com(k + 1) - com(k) * 2.0 + com(k - 1)) / (dt * dt);
        let w = samples[k].wrench;
        let scale = m * g;
        assert!(
            (m * accel.x - w.horizontal).abs() < 1e-3 * scale,
            "x at {k}"
        );
        assert!(
            (m * accel.y - (w.vertical - m * g)).abs() < 1e-3 * scale,
            "z at {k}"
        );
    }
}

/// Joint PD whose target moves from `from` to `to` along a cosine blend. When a new step
/// starts it re-targets to the relabelled posture with the new swing knee bent by
/// `lift_on_new_step`, so the trailing foot leaves the ground.
struct Blend {
    pd: JointPd,
    from: [f64; 6],
    to: [f64; 6],
    duration: f64,
    lift_on_new_step: f64,
    kd_on_new_step: f64,
    step: u32,
}

impl Blend {
    /// Moves the PD target from posture `q` to `to` over 0.6 s.
    fn new(model: BipedModel, q: &Coordinates, to: [f64; 6], lift: f64, kd_after: f64) -> Self {
        Self {
            pd: JointPd::new(model, joint_angles(q), 300.0, 30.0),
            from: joint_angles(q),
            to,
            duration: 0.6,
            lift_on_new_step: lift,
            kd_on_new_step: kd_after,
            step: 0,
        }
    }
}

impl TorqueController for Blend {
    fn torques(&mut self, t: f64, state: &BipedState, step: &StepContext) -> Torques {
        if step.step != self.step {
            self.step = step.step;
            self.from = joint_angles(&step.start_configuration);
            self.to = self.from;
            self.to[4] += self.lift_on_new_step;
            self.to[5] -= self.lift_on_new_step;
            self.pd.kd = self.kd_on_new_step;
        }
        let local = t - step.started_at;
        let s = 0.5 - 0.5 * (std::f64::consts::PI * (local / self.duration).min(1.0)).cos();
        for i in 0..6 {
            self.pd.target[i] = self.from[i] + s * (self.to[i] - self.from[i]);
        }
        self.pd.torques(t, state, step)
    }
}

#[test]
fn swing_foot_driven_into_the_ground_impacts_and_the_robot_is_relabelled() {
    let model = model();
    let q = one_legged_stance(&model, 0.05);
    // Crouch on a symmetric stance leg (hip over the ankle, torso upright) and straighten
    // the swing leg just ahead of the hip with its foot flat: that ankle target is about
    // 1 cm under the ground, so the foot must strike it, 6 cm ahead of the stance foot.
    let (sa, sk) = (-0.2, 0.35);
    let (thigh, nsk) = (0.03, 0.02);
    let target = [sa, sk, -(sa + sk), -thigh, nsk, thigh - nsk];
    let mut settings = SimulationSettings::for_model(&model, 3.0);
    settings.max_steps = Some(1);
    let sim = HybridSimulator::new(model, settings).unwrap();
    let mut controller = Blend::new(model, &q, target, 0.0, 30.0);
    let run = sim.run(
        &mut controller,
        BipedState {
            q,
            qd: Coordinates::zeros(),
        },
    );
    if let Outcome::Failed(f) = run.outcome {
        panic!("{f}");
    }
    let impact = run.impacts.first().expect("one impact");
    let before = impact.before;
    let height = model.swing_height(&Kinematics::new(&before.q, &before.qd));
    let rate = height.rate(&before.qd);
    let time_error = height.value.abs() / rate.abs();
    println!(
        "impact at t = {:.9} s: h_R = {:.2e} m, dh_R/dt = {rate:.4} m/s, time error {time_error:.1e} s, KE {:.4} -> {:.4} J",
        impact.t, height.value, impact.kinetic_energy[0], impact.kinetic_energy[1]
    );
    assert!(rate < 0.0);
    assert!(time_error < 1e-9);
    assert!(impact.kinetic_energy[1] <= impact.kinetic_energy[0]);
    assert!(impact.impulse[1] > 0.0);
    // The old swing ankle is the new stance ankle, at rest.
    let old = model.skeleton(&Kinematics::at_rest(&before.q));
    assert!((impact.after.q[index::PX] - old.swing_foot.ankle.x).abs() < 1e-14);
    assert!((impact.after.q[index::PZ] - old.swing_foot.ankle.y).abs() < 1e-14);
    assert_eq!(impact.after.qd.fixed_rows::<3>(0).norm(), 0.0);
    assert_eq!(impact.after.q[index::NSA], before.q[index::SA]);
    assert_eq!(impact.after.q[index::SA], before.q[index::NSA]);
    assert_eq!(run.end_time, impact.t);

    // Without a step limit the simulation goes on in the new labelling: ticks after the
    // impact belong to step 1 (whatever the posture controller, which knows nothing of
    // walking, makes of the relabelled robot).
    let settings = SimulationSettings::for_model(&model, impact.t + 0.1);
    let sim = HybridSimulator::new(model, settings).unwrap();
    // Light damping after the landing: it leaves the joints moving at ~0.6 rad/s, and a
    // stiff damper on the new stance ankle would tip the foot (CoP ≈ τ_ankle / F^fz).
    let mut controller = Blend::new(model, &q, target, 0.3, 3.0);
    let run_on = sim.run(
        &mut controller,
        BipedState {
            q,
            qd: Coordinates::zeros(),
        },
    );
    println!("continued run: {:?}", run_on.outcome);
    let after: Vec<_> = run_on.samples.iter().filter(|s| s.t > impact.t).collect();
    assert!(after.len() >= 20, "{} ticks after the impact", after.len());
    if let Outcome::Failed(f) = run_on.outcome {
        assert_eq!(f.step, 1, "{f}");
    }
    assert!(after.iter().all(|s| s.step == 1));
    assert_eq!(run_on.impacts.len(), 1);
    assert!((run_on.impacts[0].t - impact.t).abs() < 1e-12);
}

#[test]
fn failures_are_named_with_their_numbers() {
    let model = model();
    // Holding a posture whose centre of mass is ahead of the toe: the foot tips at once.
    // (A limp robot never tips: with no ankle torque the foot carries only its own weight.)
    let q = one_legged_stance(&model, 0.2);
    let settings = SimulationSettings::for_model(&model, 1.0);
    let sim = HybridSimulator::new(model, settings).unwrap();
    let mut pd = JointPd::new(model, joint_angles(&q), 300.0, 30.0);
    let run = sim.run(
        &mut pd,
        BipedState {
            q,
            qd: Coordinates::zeros(),
        },
    );
    match run.outcome {
        Outcome::Failed(f) => {
            println!("{f}");
            assert!(matches!(f.kind, FailureKind::Tipping { .. }), "{f}");
            assert_eq!(f.t, 0.0);
        }
        Outcome::Completed => panic!("should tip"),
    }
    let bad = SimulationSettings {
        friction: -1.0,
        ..SimulationSettings::for_model(&model, 1.0)
    };
    assert_eq!(
        HybridSimulator::new(model, bad).err().map(|e| e.name),
        Some("friction")
    );
}
