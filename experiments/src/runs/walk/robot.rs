//! The figures a person looks at to see a gait: the thesis's Fig. 5.4 (phase portraits of
//! every joint over a walk that starts away from the fixed point), Fig. 5.5 (gait tiles: the
//! stick figure at even intervals along the ground during one step) and an animation of the
//! walk (an animated SVG a browser plays) with the ground, the swing foot's boundaries f_l
//! and f_u, and the centre of pressure.
//!
//! Owns the drawing of the robot from the plant's record of a walk ([`Drawing`]); knows
//! nothing of the controller or of how the walk was run.

use std::fmt::Write as _;

use controller::biped::{BipedModel, FootPoints, Kinematics, Skeleton, index};
use controller::nalgebra::Vector2;
use controller::walking::BoundaryFunctions;
use plant::Sample;

use crate::plot::{Panel, PlotError, Series, panel_grid, xml_text};

/// What the figures draw: the model, the plant's samples (one per control tick, in order)
/// and the walk's name and steps for the captions.
#[derive(Clone, Copy)]
pub struct Drawing<'a> {
    /// The robot.
    pub model: &'a BipedModel,
    /// The plant's state at every tick.
    pub samples: &'a [Sample],
    /// The configuration's name.
    pub name: &'a str,
    /// Impacts reached.
    pub steps_completed: usize,
}

/// Fig. 5.4: θ against θ̇ for each of the six joints, one curve per step, early steps pale
/// and late ones dark, so the convergence to the limit cycle shows.
pub fn phase_portraits(run: &Drawing<'_>) -> Result<String, PlotError> {
    let names = ["θ_sa", "θ_sk", "θ_sh", "θ_nsh", "θ_nsk", "θ_nsa"];
    let steps = run.steps_completed + 1;
    let mut traces: Vec<Vec<Vec<(f64, f64)>>> = vec![vec![Vec::new(); steps]; 6];
    // About 150 points a step: a step's curve is smooth at that and the SVG stays small.
    let ticks_per_step = run.samples.len() / steps.max(1);
    let stride = ticks_per_step.div_ceil(150).max(1);
    for tick in run.samples.iter().step_by(stride) {
        let step = tick.step.min(steps - 1);
        for (j, trace) in traces.iter_mut().enumerate() {
            let i = index::JOINT_START + j;
            trace[step].push((tick.state.q[i], tick.state.qd[i]));
        }
    }
    let shade = |k: usize| {
        let f = k as f64 / (steps.max(2) - 1) as f64;
        let mix = |pale: f64, dark: f64| (pale + f * (dark - pale)).round() as u8;
        plotters::style::RGBColor(mix(190.0, 20.0), mix(210.0, 60.0), mix(235.0, 140.0))
    };
    let panels: Vec<Panel> = (0..6)
        .map(|j| Panel {
            title: format!("{} (rad) against its rate (rad/s)", names[j]),
            x_label: "rad",
            y_label: "rad/s",
            series: traces[j]
                .iter()
                .enumerate()
                .filter(|(_, points)| !points.is_empty())
                .map(|(k, points)| Series::solid("", points, shade(k)))
                .collect(),
        })
        .collect();
    panel_grid(
        &format!(
            "Fig. 5.4: phase portraits over {} steps from a start away from the fixed point — {} (pale: first steps, dark: last)",
            run.steps_completed, run.name
        ),
        &panels,
        3,
    )
}

/// The stick figure in world coordinates: the stance side (foot, leg, torso) and the swing
/// leg, each foot a triangle of heel, ankle and toe.
fn segments(s: &Skeleton) -> [Vec<[Vector2<f64>; 2]>; 2] {
    let foot = |f: &FootPoints| [[f.heel, f.toe], [f.heel, f.ankle], [f.ankle, f.toe]];
    let mut stance = foot(&s.stance_foot).to_vec();
    stance.extend([
        [s.stance_foot.ankle, s.stance_knee],
        [s.stance_knee, s.hip],
        [s.hip, s.torso_com],
    ]);
    let mut swing = vec![[s.hip, s.swing_knee], [s.swing_knee, s.swing_foot.ankle]];
    swing.extend(foot(&s.swing_foot));
    [stance, swing]
}

/// World-to-picture map for an equal-aspect SVG at a fixed number of pixels per metre.
struct Frame {
    scale: f64,
    x0: f64,
    z_top: f64,
    width: f64,
    height: f64,
}

impl Frame {
    fn new(x_range: [f64; 2], z_range: [f64; 2], pixels_per_metre: f64) -> Self {
        Self {
            scale: pixels_per_metre,
            x0: x_range[0],
            z_top: z_range[1],
            width: (x_range[1] - x_range[0]) * pixels_per_metre,
            height: (z_range[1] - z_range[0]) * pixels_per_metre,
        }
    }

    fn at(&self, p: Vector2<f64>) -> (f64, f64) {
        (
            (p.x - self.x0) * self.scale,
            (self.z_top - p.y) * self.scale,
        )
    }

    /// The SVG's opening tag, a white background and a caption line under the picture.
    fn open(&self, caption: &str) -> String {
        let (w, h) = (self.width, self.height + 40.0);
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.0} {h:.0}\">\
             <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\
             <text x=\"10\" y=\"{:.0}\" font-family=\"sans-serif\" font-size=\"15\">{}</text>",
            self.height + 28.0,
            xml_text(caption)
        )
    }

    /// One path through `points` (a polyline), or through `segments` (pen lifted between).
    fn polyline(&self, points: impl IntoIterator<Item = Vector2<f64>>) -> String {
        let mut d = String::new();
        for (i, p) in points.into_iter().enumerate() {
            let (x, y) = self.at(p);
            let _ = write!(d, "{}{x:.1},{y:.1}", if i == 0 { "M" } else { "L" });
        }
        d
    }

    fn segments(&self, segments: &[[Vector2<f64>; 2]]) -> String {
        segments
            .iter()
            .map(|&[a, b]| self.polyline([a, b]))
            .collect()
    }
}

fn skeleton_at(model: &BipedModel, q: &controller::biped::Coordinates) -> Skeleton {
    model.skeleton(&Kinematics::at_rest(q))
}

/// The stick figure as two paths: the stance side with the torso, and the swing leg.
fn figure_paths(
    frame: &Frame,
    skeleton: &Skeleton,
    stance: &str,
    swing: &str,
    width: f64,
) -> String {
    let [stance_segments, swing_segments] = segments(skeleton);
    format!(
        "<path d=\"{}\" fill=\"none\" stroke=\"{stance}\" stroke-width=\"{width}\" stroke-linecap=\"round\"/>\
         <path d=\"{}\" fill=\"none\" stroke=\"{swing}\" stroke-width=\"{width}\" stroke-linecap=\"round\"/>",
        frame.segments(&stance_segments),
        frame.segments(&swing_segments),
    )
}

/// Fig. 5.5: one step (`step`, or the last complete one) as stick figures at `tiles` even
/// intervals of time, side by side like a film strip, each on its own piece of ground with
/// its stance ankle at the piece's centre (within one step the hip moves only a step length,
/// so figures drawn where they were would lie on top of each other).
pub fn gait_tiles(
    run: &Drawing<'_>,
    step: Option<usize>,
    tiles: usize,
) -> Result<String, PlotError> {
    let completed = run.steps_completed;
    let step = step.unwrap_or(completed.saturating_sub(1));
    let ticks: Vec<_> = run.samples.iter().filter(|t| t.step == step).collect();
    if ticks.len() < 2 {
        return Err(PlotError::NoData {
            title: "gait tiles".into(),
            what: format!("step {step} has no ticks"),
        });
    }
    let tiles = tiles.max(2);
    let chosen: Vec<_> = (0..tiles)
        .map(|k| ticks[(k * (ticks.len() - 1)) / (tiles - 1)])
        .collect();
    let spacing = 0.5;
    // A swing foot reaches a step length and a foot ahead of its tile's stance ankle: room
    // for it beyond the last tile (and behind the first).
    let reach = 0.2;
    let frame = Frame::new(
        [
            -spacing / 2.0 - reach,
            spacing * (tiles as f64 - 0.5) + reach,
        ],
        [-0.05, 1.2],
        300.0,
    );
    let mut svg = frame.open(&format!(
        "Fig. 5.5: the {} step of {} in {tiles} tiles over {:.3} s (blue: stance leg and torso, red: swing leg)",
        ordinal(step + 1),
        run.name,
        chosen.last().map_or(0.0, |t| t.t) - chosen[0].t,
    ));
    for (k, tick) in chosen.iter().enumerate() {
        let mut q = tick.state.q;
        q[index::PX] = k as f64 * spacing;
        let skeleton = skeleton_at(run.model, &q);
        let ground = frame.polyline([
            Vector2::new(k as f64 * spacing - 0.22, 0.0),
            Vector2::new(k as f64 * spacing + 0.22, 0.0),
        ]);
        let _ = write!(
            svg,
            "<path d=\"{ground}\" stroke=\"#555\" stroke-width=\"2\"/>"
        );
        svg.push_str(&figure_paths(&frame, &skeleton, "#1f4e9c", "#b0413e", 3.0));
        let (x, y) = frame.at(Vector2::new(k as f64 * spacing, 0.0));
        let _ = write!(
            svg,
            "<text x=\"{x:.0}\" y=\"{:.0}\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"12\">{:.3} s</text>",
            y + 14.0,
            tick.t - chosen[0].t
        );
    }
    svg.push_str("</svg>\n");
    Ok(svg)
}

/// 1st, 2nd, 3rd, 4th, …, 11th, 12th, 13th, …, 21st.
fn ordinal(n: usize) -> String {
    let suffix = match (n % 10, n % 100) {
        (_, 11..=13) => "th",
        (1, _) => "st",
        (2, _) => "nd",
        (3, _) => "rd",
        _ => "th",
    };
    format!("{n}{suffix}")
}

/// An animated SVG of the walk at `fps` frames per second (SMIL: each frame a group shown
/// for its interval, looping), with the ground, f_l and f_u drawn from each step's stance
/// ankle, and the centre of pressure as a red mark on the ground.
pub fn animation(
    run: &Drawing<'_>,
    boundaries: &BoundaryFunctions,
    fps: f64,
) -> Result<String, PlotError> {
    let ticks = run.samples;
    let (Some(first), Some(last)) = (ticks.first(), ticks.last()) else {
        // A walk that stopped before its first tick has nothing to animate: say so.
        let frame = Frame::new([-0.5, 0.5], [-0.05, 1.2], 400.0);
        let mut svg = frame.open(&format!(
            "{}: no tick was simulated (the walk stopped at its start; see summary.json)",
            run.name
        ));
        svg.push_str("</svg>\n");
        return Ok(svg);
    };
    let duration = last.t - first.t;
    let frames = ((duration * fps).floor() as usize).max(1);
    let total = frames as f64 / fps;
    let foot = run.model.parameters().foot;
    let (mut lo, mut hi) = (0.0_f64, 0.0_f64);
    for t in ticks {
        lo = lo.min(t.state.q[index::PX] - 0.4);
        hi = hi.max(t.state.q[index::PX] + 0.5);
    }
    let frame = Frame::new([lo, hi], [-0.05, 1.2], 400.0);
    let mut svg = frame.open(&format!(
        "{} — {} steps in {duration:.2} s, played in real time; dashed: f_l (grey) and f_u (red) from the stance ankle; red dot: centre of pressure",
        run.name, run.steps_completed,
    ));
    let ground = frame.polyline([Vector2::new(lo, 0.0), Vector2::new(hi, 0.0)]);
    let _ = write!(
        svg,
        "<path d=\"{ground}\" stroke=\"#555\" stroke-width=\"2\"/>"
    );
    let shown = |start: f64, end: f64| {
        format!(
            "<g visibility=\"hidden\"><animate attributeName=\"visibility\" values=\"hidden;visible;hidden\" keyTimes=\"0;{:.6};{:.6}\" dur=\"{total:.3}s\" calcMode=\"discrete\" repeatCount=\"indefinite\"/>",
            (start / total).clamp(0.0, 1.0),
            (end / total).clamp(0.0, 1.0),
        )
    };
    // The boundaries move only at an impact: one group per step, shown while it lasts.
    let mut step_start = 0;
    while step_start < ticks.len() {
        let step = ticks[step_start].step;
        let step_end = ticks[step_start..]
            .iter()
            .position(|t| t.step != step)
            .map_or(ticks.len(), |n| step_start + n);
        let px = ticks[step_start].state.q[index::PX];
        let curve = |f: &dyn Fn(f64) -> f64| {
            frame.polyline((0..=40).map(|i| {
                let x = -0.45 + 0.8 * f64::from(i) / 40.0;
                Vector2::new(px + x, f(x).max(-0.04))
            }))
        };
        svg.push_str(&shown(
            ticks[step_start].t - first.t,
            ticks.get(step_end).map_or(total, |t| t.t - first.t),
        ));
        let _ = write!(
            svg,
            "<path d=\"{}\" fill=\"none\" stroke=\"#888\" stroke-dasharray=\"5,4\"/><path d=\"{}\" fill=\"none\" stroke=\"#d62728\" stroke-dasharray=\"5,4\"/></g>",
            curve(&|x| boundaries.lower(x)[0]),
            curve(&|x| boundaries.upper(x)[0]),
        );
        step_start = step_end;
    }
    let mut k = 0;
    for f in 0..frames {
        let t = first.t + f as f64 / fps;
        while k + 1 < ticks.len() && ticks[k + 1].t <= t {
            k += 1;
        }
        let tick = &ticks[k];
        let skeleton = skeleton_at(run.model, &tick.state.q);
        svg.push_str(&shown(f as f64 / fps, (f + 1) as f64 / fps));
        svg.push_str(&figure_paths(&frame, &skeleton, "#1f4e9c", "#b0413e", 4.0));
        if let Some(cop) = tick.wrench.center_of_pressure(foot.ankle_height) {
            let (x, y) = frame.at(Vector2::new(tick.state.q[index::PX] + cop, 0.0));
            let _ = write!(
                svg,
                "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"5\" fill=\"#d62728\"/>"
            );
        }
        svg.push_str("</g>");
    }
    svg.push_str("</svg>\n");
    Ok(svg)
}
