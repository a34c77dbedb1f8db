//! `stand`: the standing controller in the plant. The robot starts at rest in the default
//! posture ([`StandingParameters::for_model`]) with both feet flat, stands for the run's
//! duration at the walking control rate through [`HybridSimulator::run_standing`]'s checks
//! (both feet's normal force, centre of pressure on the sole and friction cone on every
//! tick and sub-step; either foot lifting off or rolling is a failure), optionally pushed on
//! the torso, every QP also solved by Clarabel.
//!
//! Owns the run, what it measures (each foot's worst centre-of-pressure margin, friction
//! ratio and normal force, the posture error, the QP's work and its agreement with
//! Clarabel) and its files: `summary.json` and `standing_cop.svg` (both centres of
//! pressure against their soles).

use controller::biped::{BipedModel, BipedState, ContactWrench, Coordinates, Foot};
use controller::standing::posture::balanced_posture;
use controller::standing::{
    StandingController, StandingParameters, StandingReport, StandingStatus,
};
use plant::{HybridSimulator, Outcome, Push, Sample, SimulationSettings, Trajectory};
use qp_oracle::{self as oracle, OracleStatus};
use serde::Serialize;

use crate::error::RunError;
use crate::output::{RunFiles, pretty_json};
use crate::plot::{Panel, Series, colors, panel_grid};

/// What a standing run does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StandSettings {
    /// Simulated time, s.
    pub duration: f64,
    /// A push on the torso, if any.
    pub push: Option<Push>,
    /// The standing controller's parameters.
    pub parameters: StandingParameters,
    /// Solve every QP with Clarabel too.
    pub cross_check: bool,
}

impl StandSettings {
    /// Two seconds standing on `model` with its default parameters, no push, every QP
    /// cross-checked.
    pub fn for_model(model: &BipedModel) -> Result<Self, RunError> {
        let parameters = StandingParameters::for_model(model)?;
        Ok(Self {
            duration: 2.0,
            push: None,
            parameters,
            cross_check: true,
        })
    }

    /// A horizontal push of `impulse` N·s on the torso at 0.5 s over 0.1 s (the robustness
    /// sweep's push: 40 N for 4 N·s).
    #[must_use]
    pub fn with_push(mut self, impulse: f64) -> Self {
        self.push = Some(Push {
            start: 0.5,
            duration: 0.1,
            force: impulse / 0.1,
        });
        self
    }
}

/// One value per foot: the stance foot of the coordinates, and the held one.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct PerFoot {
    /// The stance foot's.
    pub stance: f64,
    /// The held foot's.
    pub held: f64,
}

/// The three posture outputs (hip ahead of the ankles' midpoint, hip height, torso angle).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct PostureValues {
    /// m.
    pub hip_ahead_m: f64,
    /// m.
    pub hip_height_m: f64,
    /// rad.
    pub torso_rad: f64,
}

impl PostureValues {
    /// From (hip ahead, hip height, torso).
    #[must_use]
    pub fn from_array([hip_ahead_m, hip_height_m, torso_rad]: [f64; 3]) -> Self {
        Self {
            hip_ahead_m,
            hip_height_m,
            torso_rad,
        }
    }
}

/// The QP's work and statuses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct QpCounts {
    /// Ticks whose QP was solved.
    pub solved: usize,
    /// Ticks solved only without the torque bounds.
    pub without_torque_bounds: usize,
    /// Ticks that held the last torques.
    pub held: usize,
    /// The most active-set iterations of a tick.
    pub max_iterations: u32,
}

/// qp-lite against Clarabel over the run, as the walk counts it: Clarabel at its reference
/// tolerances, at its default ones where those do not certify.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ClarabelAgreement {
    /// QPs compared (every tick whose QP qp-lite solved).
    pub compared: usize,
    /// Of those, QPs Clarabel called infeasible.
    pub status_disagreements: usize,
    /// Of those, QPs Clarabel reached no verdict on at either tolerance.
    pub no_verdict: usize,
    /// The largest ‖x − x_Clarabel‖∞ / (1 + ‖x_Clarabel‖∞).
    pub worst_x: f64,
}

/// Where a standing tick counts by its status: 0 solved, 1 solved without the torque
/// bounds, 2 held.
pub(crate) fn standing_status_index(status: StandingStatus) -> usize {
    match status {
        StandingStatus::Solved => 0,
        StandingStatus::SolvedWithoutTorqueBounds(_) => 1,
        _ => 2,
    }
}

/// What Clarabel made of one QP qp-lite solved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Verdict {
    /// Solved: qp-lite's x differs from Clarabel's by this (relative, as `worst_x`).
    Solved(f64),
    /// Called it infeasible.
    Infeasible,
    /// Reached no verdict at either tolerance.
    NoVerdict,
}

impl ClarabelAgreement {
    /// Solves the standing QP `problem` again with Clarabel and counts it against qp-lite's
    /// solution in `report`.
    pub(crate) fn check(
        &mut self,
        problem: &controller::standing::layout::StandingQp,
        report: &StandingReport,
    ) -> Verdict {
        let mut reference = oracle::solve(problem, oracle::reference_settings());
        if reference.status == OracleStatus::Failed {
            reference = oracle::solve(problem, oracle::default_settings());
        }
        let verdict = match reference.status {
            OracleStatus::Solved => Verdict::Solved(oracle::relative_difference(
                &solution_of(report),
                &reference.x,
            )),
            OracleStatus::Infeasible => Verdict::Infeasible,
            OracleStatus::Failed => Verdict::NoVerdict,
        };
        self.count(&verdict);
        verdict
    }

    /// Counts one verdict.
    pub(crate) fn count(&mut self, verdict: &Verdict) {
        self.compared += 1;
        match *verdict {
            Verdict::Solved(d) => self.worst_x = self.worst_x.max(d),
            Verdict::Infeasible => self.status_disagreements += 1,
            Verdict::NoVerdict => self.no_verdict += 1,
        }
    }
}

/// What a standing run measured.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StandSummary {
    /// `completed`, or the failure's name.
    pub outcome: String,
    /// The failure, in words, if the robot did not stand the whole run.
    pub failure: Option<String>,
    /// Simulated time reached, s.
    pub duration_s: f64,
    /// The posture held (the set-point).
    pub posture: PostureValues,
    /// The sole, m ahead of the ankle: [−heel, toe].
    pub sole_m: [f64; 2],
    /// How far inside the sole the QP keeps each centre of pressure, m.
    pub qp_cop_margin_m: f64,
    /// The smallest distance of each foot's centre of pressure (the plant's) from its
    /// sole's nearer end over every tick, m.
    pub worst_cop_margin_m: PerFoot,
    /// The largest |F^fx|/F^fz of each foot over every tick.
    pub max_friction_ratio: PerFoot,
    /// The smallest F^fz of each foot over every tick, N.
    pub min_normal_force_n: PerFoot,
    /// The largest |y − y_d| of each output over the run.
    pub posture_error_max: PostureValues,
    /// The same over the run's second half.
    pub posture_error_second_half: PostureValues,
    /// |y − y_d| at the last tick.
    pub posture_error_end: PostureValues,
    /// The largest |u_j| applied, N·m.
    pub max_torque_nm: f64,
    /// The QP's torque bound, N·m, if any.
    pub torque_limit_nm: Option<f64>,
    /// The push, if any: start (s), duration (s), force (N).
    pub push: Option<[f64; 3]>,
    /// The QP's statuses and work.
    pub qp: QpCounts,
    /// qp-lite against Clarabel, if cross-checked.
    pub clarabel: Option<ClarabelAgreement>,
}

/// A standing run.
#[derive(Clone, Debug)]
pub struct StandRun {
    /// What it ran.
    pub settings: StandSettings,
    /// The plant's record.
    pub trajectory: Trajectory,
    /// Every tick's report.
    pub reports: Vec<StandingReport>,
    /// V_ε of each tick (NaN where the tick did not reach it).
    pub clf: Vec<f64>,
    /// What it measured.
    pub summary: StandSummary,
}

/// Distance of a wrench's centre of pressure from the nearer end of `foot`'s sole, m (NaN
/// without a normal force).
pub(crate) fn cop_margin(w: &ContactWrench, foot: &Foot) -> f64 {
    w.center_of_pressure(foot.ankle_height)
        .map_or(f64::NAN, |cop| (foot.toe - cop).min(cop + foot.heel))
}

/// Stands `model` as `settings` say, from the default posture at rest.
pub fn run(model: &BipedModel, settings: &StandSettings) -> Result<StandRun, RunError> {
    let start = balanced_posture(model, &controller::walking::WalkingParameters::refit().gait)?;
    let mut controller = StandingController::new(*model, settings.parameters)?;
    let mut simulation = SimulationSettings::for_model(model, settings.duration);
    simulation.push = settings.push;
    let simulator = HybridSimulator::new(*model, simulation)?;
    let mut reports = Vec::new();
    let mut clarabel = ClarabelAgreement::default();
    let initial = BipedState {
        q: start.q,
        qd: Coordinates::zeros(),
    };
    let trajectory = simulator.run_standing_controlled(initial, |_, x, _, _, _| {
        let report = controller.update(x);
        if settings.cross_check && !matches!(report.status, StandingStatus::Held(_)) {
            clarabel.check(controller.last_problem(), &report);
        }
        reports.push(report);
        report.torques
    });
    let summary = summarise(model, settings, &trajectory, &reports, clarabel);
    let clf = reports.iter().map(|r| r.clf_value).collect();
    Ok(StandRun {
        settings: *settings,
        trajectory,
        reports,
        clf,
        summary,
    })
}

/// The QP's x as qp-lite solved it, from a tick's report (`StandingReport::qp_variables`).
#[must_use]
pub fn solution_of(report: &StandingReport) -> Vec<f64> {
    report.qp_variables().to_vec()
}

fn summarise(
    model: &BipedModel,
    settings: &StandSettings,
    trajectory: &Trajectory,
    reports: &[StandingReport],
    clarabel: ClarabelAgreement,
) -> StandSummary {
    let foot = model.parameters().foot;
    let DoubleSupportExtremes {
        cop: worst_cop,
        friction,
        normal,
        max_torque,
    } = DoubleSupportExtremes::over(&trajectory.samples, &foot);
    let worst_error = |reports: &[StandingReport]| {
        let mut worst = [0.0_f64; 3];
        for report in reports {
            for (w, e) in worst.iter_mut().zip(report.posture_error) {
                *w = w.max(e.abs());
            }
        }
        PostureValues::from_array(worst)
    };
    let mut qp = QpCounts::default();
    for report in reports {
        match report.status {
            StandingStatus::Solved => qp.solved += 1,
            StandingStatus::SolvedWithoutTorqueBounds(_) => qp.without_torque_bounds += 1,
            _ => qp.held += 1,
        }
        qp.max_iterations = qp.max_iterations.max(report.qp_iterations);
    }
    let (outcome, failure) = match &trajectory.outcome {
        Outcome::Completed => ("completed".to_owned(), None),
        Outcome::Failed(f) => (f.kind.name().to_owned(), Some(f.to_string())),
    };
    let p = &settings.parameters;
    StandSummary {
        outcome,
        failure,
        duration_s: trajectory.end_time,
        posture: PostureValues::from_array(p.posture.outputs()),
        sole_m: [-foot.heel, foot.toe],
        qp_cop_margin_m: p.contact.cop_margin,
        worst_cop_margin_m: worst_cop,
        max_friction_ratio: friction,
        min_normal_force_n: normal,
        posture_error_max: worst_error(reports),
        posture_error_second_half: worst_error(reports.get(reports.len() / 2..).unwrap_or(&[])),
        posture_error_end: PostureValues::from_array(
            reports
                .last()
                .map_or([f64::NAN; 3], |r| r.posture_error.map(f64::abs)),
        ),
        max_torque_nm: max_torque,
        torque_limit_nm: p.torque_limit,
        push: settings.push.map(|p| [p.start, p.duration, p.force]),
        qp,
        clarabel: settings.cross_check.then_some(clarabel),
    }
}

impl StandRun {
    /// Writes `summary.json` and `standing_cop.svg` into `files`; returns their names.
    pub fn write(&self, model: &BipedModel, files: &mut RunFiles) -> Result<Vec<String>, RunError> {
        let margin = self.settings.parameters.contact.cop_margin;
        let cop = BothFeetCop::new(
            &self.trajectory.samples,
            &model.parameters().foot,
            self.trajectory.end_time,
            None,
            Some(margin),
        );
        let push = self.settings.push.map_or(String::new(), |p| {
            format!(", pushed {:+} N·s", p.force * p.duration)
        });
        let svg = panel_grid(
            &format!("Standing: both centres of pressure on their soles{push}"),
            &cop.panels(["stance foot", "held foot"]),
            1,
        )?;
        let out = [
            (
                "summary.json".to_owned(),
                pretty_json("the summary", &self.summary)?,
            ),
            ("standing_cop.svg".to_owned(), svg),
        ];
        Ok(files.write_texts(out)?)
    }
}

/// Over double-support samples: each foot's worst centre-of-pressure margin, largest
/// friction ratio and least normal force, and the largest |u_j|. A foot the ground does
/// not hold at some sample shows NaN (NaN wins each comparison).
pub(crate) struct DoubleSupportExtremes {
    pub cop: PerFoot,
    pub friction: PerFoot,
    pub normal: PerFoot,
    pub max_torque: f64,
}

impl DoubleSupportExtremes {
    pub(crate) fn over<'a>(samples: impl IntoIterator<Item = &'a Sample>, foot: &Foot) -> Self {
        let mut worst = Self {
            cop: PerFoot {
                stance: f64::INFINITY,
                held: f64::INFINITY,
            },
            friction: PerFoot::default(),
            normal: PerFoot {
                stance: f64::INFINITY,
                held: f64::INFINITY,
            },
            max_torque: 0.0,
        };
        for sample in samples {
            let held = sample.held_foot_wrench.unwrap_or(ContactWrench {
                horizontal: f64::NAN,
                vertical: f64::NAN,
                moment: f64::NAN,
            });
            for (w, cop, ratio, force) in [
                (
                    &sample.wrench,
                    &mut worst.cop.stance,
                    &mut worst.friction.stance,
                    &mut worst.normal.stance,
                ),
                (
                    &held,
                    &mut worst.cop.held,
                    &mut worst.friction.held,
                    &mut worst.normal.held,
                ),
            ] {
                let margin = cop_margin(w, foot);
                *cop = if margin.is_nan() {
                    margin
                } else {
                    cop.min(margin)
                };
                *ratio = ratio.max(w.horizontal.abs() / w.vertical);
                *force = if w.vertical.is_nan() {
                    f64::NAN
                } else {
                    force.min(w.vertical)
                };
            }
            worst.max_torque = worst.max_torque.max(sample.torques.amax());
        }
        worst
    }
}

/// Both feet's centres of pressure over a double-support run against their soles (and the
/// QP's margin inside them, if given): the figure `stand`, `start` and `stop` draw.
pub(crate) struct BothFeetCop {
    stance: Vec<(f64, f64)>,
    held: Vec<(f64, f64)>,
    sole: [[(f64, f64); 2]; 2],
    margin: Option<[[(f64, f64); 2]; 2]>,
}

impl BothFeetCop {
    /// From `samples` up to `end`, s; the held foot's only where it bears more than
    /// `held_min_load`, N, if given.
    pub(crate) fn new<'a>(
        samples: impl IntoIterator<Item = &'a Sample>,
        foot: &Foot,
        end: f64,
        held_min_load: Option<f64>,
        qp_margin: Option<f64>,
    ) -> Self {
        let at = |w: Option<ContactWrench>| {
            w.and_then(|w| w.center_of_pressure(foot.ankle_height))
                .unwrap_or(f64::NAN)
        };
        let (mut stance, mut held) = (Vec::new(), Vec::new());
        for s in samples {
            let held_wrench = s
                .held_foot_wrench
                .filter(|w| held_min_load.is_none_or(|least| w.vertical > least));
            stance.push((s.t, at(Some(s.wrench))));
            held.push((s.t, at(held_wrench)));
        }
        let line = |y: f64| [(0.0, y), (end, y)];
        Self {
            stance,
            held,
            sole: [line(foot.toe), line(-foot.heel)],
            margin: qp_margin.map(|m| [line(foot.toe - m), line(-foot.heel + m)]),
        }
    }

    /// The two panels, the stance foot's first, titled `titles`.
    pub(crate) fn panels(&self, titles: [&str; 2]) -> [Panel<'_>; 2] {
        [
            self.panel(titles[0], &self.stance),
            self.panel(titles[1], &self.held),
        ]
    }

    fn panel<'a>(&'a self, title: &str, points: &'a [(f64, f64)]) -> Panel<'a> {
        let [toe, heel] = &self.sole;
        let mut series = vec![
            Series::solid("centre of pressure", points, colors::ACTUAL),
            Series::solid("sole (heel, toe)", toe, colors::BOUND),
            Series::solid("", heel, colors::BOUND),
        ];
        if let Some([toe, heel]) = &self.margin {
            series.push(Series::dashed("the QP's margin", toe, colors::DESIRED));
            series.push(Series::dashed("", heel, colors::DESIRED));
        }
        Panel {
            title: title.to_owned(),
            x_label: "t (s)",
            y_label: "centre of pressure ahead of the ankle (m)",
            series,
        }
    }
}
