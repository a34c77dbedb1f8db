//! The sweep's perturbations against physics and against their own definitions: a push on
//! the torso changes the robot's horizontal momentum by its impulse (Newton's second law
//! for the whole robot, with the ground's force from the plant's own wrench); perturbations
//! of size zero change nothing, bit for bit; model error reaches the plant only; after a
//! step up, the trailing foot stands on its own (lower) tile; a plant of other link lengths
//! starts with both feet on its ground.

use controller::biped::{BipedModel, BipedParameters, BipedState, Coordinates, Kinematics};
use experiments::runs::walk::{self, Perturbation, WalkSettings};
use plant::{Ground, HybridSimulator, Push, Sensing, SimulationSettings};
use testkit::controllers::JointPd;
use testkit::postures::{joint_angles, one_legged_stance};

fn model() -> BipedModel {
    BipedModel::new(BipedParameters::default()).unwrap()
}

#[test]
fn a_push_changes_the_horizontal_momentum_by_its_impulse() {
    let model = model();
    let q = one_legged_stance(&model, 0.05);
    let mut controller = JointPd::new(model, joint_angles(&q), 400.0, 40.0);
    let mut settings = SimulationSettings::for_model(&model, 0.3);
    let (start, duration, force) = (0.05, 0.1, 30.0);
    settings.push = Some(Push {
        start,
        duration,
        force,
    });
    let sim = HybridSimulator::new(model, settings).unwrap();
    let run = sim.run(
        &mut controller,
        BipedState {
            q,
            qd: Coordinates::zeros(),
        },
    );
    let samples = &run.samples;
    let h = sim.settings().clock.period();
    let mass = model.parameters().total_mass();
    // m ẋ_com by central differences of x_com between neighbouring ticks.
    let momentum = |i: usize| {
        let x = |j: usize| {
            model
                .center_of_mass(&Kinematics::at_rest(&samples[j].state.q))
                .x
        };
        mass * (x(i + 1) - x(i - 1)) / (2.0 * h)
    };
    let (first, last) = (40, 170);
    let change = momentum(last) - momentum(first);
    // ∫ (F_ground + F_push) dt by the trapezoid rule on the ticks.
    let mut ground = 0.0;
    for i in first..last {
        ground += 0.5 * h * (samples[i].wrench.horizontal + samples[i + 1].wrench.horizontal);
    }
    let impulse = force * duration;
    let balance = change - ground - impulse;
    println!(
        "Δp = {change:.5} N·s, ground {ground:.5} N·s, push {impulse:.5} N·s, residual {balance:.2e}"
    );
    assert!(
        balance.abs() < 0.02 * impulse,
        "momentum balance off by {balance}"
    );
}

#[test]
fn perturbations_of_size_zero_change_nothing() {
    let base = WalkSettings {
        steps: 2,
        cross_check: false,
        ..WalkSettings::thesis()
    };
    let nominal = walk::run(&base).unwrap();
    let zero = WalkSettings {
        perturbation: Perturbation {
            plant_model: Some(base.model),
            sensing: Sensing {
                seed: 7,
                ..Sensing::PERFECT
            },
            push: Some(Push {
                start: 0.2,
                duration: 0.1,
                force: 0.0,
            }),
            ground: Some(Ground::Step {
                step: 0,
                height: 0.0,
            }),
            ground_friction: None,
            motor_time_constant: 0.0,
        },
        ..base.clone()
    };
    let perturbed = walk::run(&zero).unwrap();
    assert_eq!(nominal.trajectory.samples, perturbed.trajectory.samples);
    assert_eq!(nominal.trajectory.outcome, perturbed.trajectory.outcome);
}

#[test]
fn model_error_reaches_the_plant_and_not_the_controller() {
    let base = WalkSettings {
        steps: 1,
        cross_check: false,
        ..WalkSettings::thesis()
    };
    let mut heavy = base.model;
    heavy.torso.mass *= 1.2;
    let run = walk::run(&WalkSettings {
        perturbation: Perturbation {
            plant_model: Some(heavy),
            ..Perturbation::NONE
        },
        ..base.clone()
    })
    .unwrap();
    // The controller plans with the nominal model...
    assert_eq!(run.model.parameters(), &base.model);
    // ...and the plant's energy is the heavier robot's from the first tick.
    let nominal = walk::run(&base).unwrap();
    let first = |r: &walk::WalkRun| r.trajectory.samples[0];
    assert_eq!(first(&run).state, first(&nominal).state);
    let energy = |parameters: BipedParameters, state: &BipedState| {
        let m = BipedModel::new(parameters).unwrap();
        let k = Kinematics::new(&state.q, &state.qd);
        m.kinetic_energy(&k) + m.potential_energy(&k)
    };
    let state = first(&run).state;
    assert_eq!(first(&run).energy, energy(heavy, &state));
    assert_eq!(first(&nominal).energy, energy(base.model, &state));
    assert!(first(&run).energy > first(&nominal).energy + 1.0);
}

/// A small step up (2 mm, above the plant's 1 mm scuffing tolerance) that the walk can take:
/// the landing onto the higher tile must not count the trailing foot, which still stands on
/// the lower tile and whose toe reaches past the new stance ankle after the refit's 0.12 m
/// step, as being in the higher ground. (With the tile edge of the swing lane at the stance
/// ankle, every run scuffed within a tick of that impact.)
#[test]
fn after_a_step_up_the_trailing_foot_stands_on_its_own_tile() {
    let mut settings = WalkSettings::main_job();
    settings.cross_check = false;
    settings.steps = 6;
    settings.perturbation.ground = Some(Ground::Step {
        step: 2,
        height: 0.002,
    });
    let run = walk::run(&settings).unwrap();
    let trajectory = &run.trajectory;
    assert!(
        trajectory.impacts.len() > 3,
        "the walk ended at the step up: {:?}",
        trajectory.outcome
    );
    // The landing on the higher tile is impact 2; the step after it starts with the trailing
    // toe ahead of the new stance ankle, on the lower tile.
    let landing = &trajectory.impacts[2];
    let model = BipedModel::new(settings.model).unwrap();
    let skeleton = model.skeleton(&Kinematics::at_rest(&landing.after.q));
    assert!(
        skeleton.swing_foot.toe.x > landing.after.q[controller::biped::index::PX],
        "the case this test is for: the trailing toe ahead of the stance ankle"
    );
    println!(
        "{} of {} steps; {:?}",
        trajectory.impacts.len(),
        settings.steps,
        trajectory.outcome
    );
}

/// With other link lengths the plant starts from the gait's initial condition on its own
/// model: both feet on its ground (the nominal start would put the trailing foot into it or
/// above it), while the controller keeps the nominal model.
#[test]
fn a_plant_with_other_lengths_starts_with_both_feet_on_its_ground() {
    let base = WalkSettings {
        steps: 1,
        cross_check: false,
        ..WalkSettings::main_job()
    };
    let mut longer = base.model;
    longer.calf.length *= 1.05;
    let run = walk::run(&WalkSettings {
        perturbation: Perturbation {
            plant_model: Some(longer),
            ..Perturbation::NONE
        },
        ..base.clone()
    })
    .unwrap();
    assert_eq!(run.model.parameters(), &base.model);
    let start = run.trajectory.samples[0].state;
    let plant = BipedModel::new(longer).unwrap();
    let [heel, toe] = plant.swing_sole(&Kinematics::at_rest(&start.q));
    assert!(
        heel.y.abs() < 1e-9 && toe.y.abs() < 1e-9,
        "heel {heel:?}, toe {toe:?}"
    );
    let nominal = walk::run(&base).unwrap();
    let [heel, _] = plant.swing_sole(&Kinematics::at_rest(&nominal.trajectory.samples[0].state.q));
    assert!(
        heel.y.abs() > 1e-4,
        "the nominal start on the longer plant: heel {heel:?}"
    );
}
