//! The planar biped as URDF, the robotics ecosystem's robot description, so other tools
//! (Pinocchio, RViz) can load and check the model and real AMBER2 numbers can arrive as a
//! file: [`to_urdf`] writes [`BipedParameters`], [`from_urdf`] reads them back with the
//! robot's name and says precisely what in a file does not fit the model.
//!
//! The description is the stance foot fixed to the world as the base link, then the chain
//! stance calf, stance thigh, torso, swing thigh, swing calf, swing foot, joined by six
//! revolute joints about the lateral axis. x points forward, z up. Each link's frame sits at
//! the joint that connects it towards the base (the stance ankle for the stance foot). The
//! model's joint angles are counter-clockwise seen with x to the right and z up, which is a
//! rotation about −y: the stance chain's axes are (0, −1, 0) and the swing chain's, whose
//! angles enter with a minus sign (`docs/conventions.md`), are (0, 1, 0). Only the inertia
//! about y acts in the plane; ixx and izz are written equal to it. The sole is two boxes on
//! each foot's collision geometry, from the sole up to the ankle: one from the heel to below
//! the ankle, one from there to the toe.
//!
//! # Reading
//!
//! Every inertial value of every link is read: the mass, the centre of mass (origin xyz),
//! the inertial frame's rotation (origin rpy, which turns the tensor ixx..izz into the
//! link's frame) and the tensor. What acts in the plane goes into the model (mass, the
//! centre of mass's x and z, iyy in the link's frame). What cannot act in the plane (ixx,
//! izz, ixz) is checked (finite, moments not negative) and compared between the legs. What
//! would act on the robot but has no parameter in the model is refused when it is not zero
//! (beyond 1e-9, the tolerance for round-off in files other tools write, as for the joints'
//! axes): a centre of mass off the line between a calf's, thigh's or the torso's joints
//! (x), out of the sagittal plane (y), or a lateral axis that is not a principal axis of
//! the link's inertia (ixy, iyz). The two legs must be identical to 1e-9 (relative) in
//! every value read. A refusal names the link or joint, the attribute and, where it can be
//! found, the line.
//!
//! Floats are written by `urdf-rs` (quick-xml) with Rust's `{}`, the shortest text that
//! parses back to the same f64, and every parameter is written as a value of its own (the
//! sole's boxes are centred at half their sizes, which is exact in binary floating point),
//! so export → import gives the same parameters bit for bit and export → import → export
//! the same file.

use std::fmt::Write as _;

use controller::biped::{BipedParameters, Foot, LegLink, Torso};
use controller::nalgebra::{Matrix3, Rotation3};
use urdf_rs::{
    Axis, Collision, Geometry, Inertia, Inertial, Joint, JointLimit, JointType, Link, LinkName,
    Mass, Pose, Robot, Vec3,
};

/// Why a URDF does not describe this model, in words that name the element.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum UrdfError {
    /// Not URDF at all (with the line where the parser can tell).
    #[error("not a readable URDF: {0}")]
    Parse(String),
    /// URDF, but not a 7-link planar biped with this joint layout.
    #[error("does not match the 7-link planar biped: {0}")]
    Layout(String),
    /// A value the model cannot take, or has no parameter for: the line (where found), the
    /// link or joint, the attribute, the value and why.
    #[error("{0}")]
    Value(String),
}

/// A URDF read back: the robot's name and the model it describes.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfRobot {
    /// `<robot name>`.
    pub name: String,
    /// The model (gravity as given to [`from_urdf`]).
    pub parameters: BipedParameters,
}

/// Link names in chain order, base first.
pub const LINKS: [&str; 7] = [
    "stance_foot",
    "stance_calf",
    "stance_thigh",
    "torso",
    "swing_thigh",
    "swing_calf",
    "swing_foot",
];

/// Joint names in chain order (θ_sa … θ_nsa).
pub const JOINTS: [&str; 6] = [
    "stance_ankle",
    "stance_knee",
    "stance_hip",
    "swing_hip",
    "swing_knee",
    "swing_ankle",
];

/// Width of the sole boxes across the plane, m (it carries no information).
const SOLE_WIDTH: f64 = 0.1;

/// What the reader counts as zero in a value the model has no parameter for, and as equal
/// (relative) between the legs: round-off in files written by other tools.
const TOLERANCE: f64 = 1e-9;

fn pose(x: f64, z: f64) -> Pose {
    Pose {
        xyz: Vec3([x, 0.0, z]),
        rpy: Vec3([0.0; 3]),
    }
}

/// The sole as two boxes from the sole up to the ankle's height: one from the heel to below
/// the ankle, one from there to the toe. Each is centred at half its size from the ankle's
/// vertical (and half the ankle height below it), so the reader recovers heel, toe and
/// ankle height exactly (halving is exact in binary floating point).
fn sole_boxes(name: &str, foot: &Foot) -> Vec<Collision> {
    let height = foot.ankle_height;
    [("heel", -foot.heel, foot.heel), ("toe", foot.toe, foot.toe)]
        .into_iter()
        .map(|(part, signed, length)| Collision {
            name: Some(format!("{name}_sole_{part}")),
            origin: pose(signed / 2.0, -height / 2.0),
            geometry: Geometry::Box {
                size: Vec3([length, SOLE_WIDTH, height]),
            },
        })
        .collect()
}

fn link(name: &str, mass: f64, inertia: f64, com: (f64, f64), sole: Option<&Foot>) -> Link {
    Link {
        name: name.into(),
        inertial: Inertial {
            origin: pose(com.0, com.1),
            mass: Mass { value: mass },
            inertia: Inertia {
                ixx: inertia,
                ixy: 0.0,
                ixz: 0.0,
                iyy: inertia,
                iyz: 0.0,
                izz: inertia,
            },
        },
        visual: Vec::new(),
        collision: sole.map(|foot| sole_boxes(name, foot)).unwrap_or_default(),
    }
}

/// The model as a URDF document.
#[must_use]
pub fn to_urdf(p: &BipedParameters, name: &str) -> String {
    let (foot, calf, thigh, torso) = (p.foot, p.calf, p.thigh, p.torso);
    let foot_com = (foot.com_forward, -foot.com_below_ankle);
    let links = vec![
        link(LINKS[0], foot.mass, foot.inertia, foot_com, Some(&foot)),
        link(
            LINKS[1],
            calf.mass,
            calf.inertia,
            (0.0, calf.com_from_lower_joint),
            None,
        ),
        link(
            LINKS[2],
            thigh.mass,
            thigh.inertia,
            (0.0, thigh.com_from_lower_joint),
            None,
        ),
        link(
            LINKS[3],
            torso.mass,
            torso.inertia,
            (0.0, torso.com_above_hip),
            None,
        ),
        link(
            LINKS[4],
            thigh.mass,
            thigh.inertia,
            (0.0, -(thigh.length - thigh.com_from_lower_joint)),
            None,
        ),
        link(
            LINKS[5],
            calf.mass,
            calf.inertia,
            (0.0, -(calf.length - calf.com_from_lower_joint)),
            None,
        ),
        link(LINKS[6], foot.mass, foot.inertia, foot_com, Some(&foot)),
    ];
    let offsets = [
        0.0,
        calf.length,
        thigh.length,
        0.0,
        -thigh.length,
        -calf.length,
    ];
    let joints = JOINTS
        .iter()
        .enumerate()
        .map(|(i, joint)| Joint {
            name: (*joint).into(),
            joint_type: JointType::Revolute,
            origin: pose(0.0, offsets[i]),
            parent: LinkName {
                link: LINKS[i].into(),
            },
            child: LinkName {
                link: LINKS[i + 1].into(),
            },
            axis: Axis {
                xyz: Vec3([0.0, if i < 3 { -1.0 } else { 1.0 }, 0.0]),
            },
            limit: JointLimit {
                lower: -std::f64::consts::PI,
                upper: std::f64::consts::PI,
                effort: 71.5,
                velocity: 20.0,
            },
            calibration: None,
            dynamics: None,
            mimic: None,
            safety_controller: None,
        })
        .collect();
    let robot = Robot {
        name: name.into(),
        links,
        joints,
        materials: Vec::new(),
    };
    let body = urdf_rs::write_to_string(&robot).unwrap_or_default();
    let mut out = String::new();
    let _ = writeln!(out, "<?xml version=\"1.0\"?>");
    let _ = writeln!(
        out,
        "<!-- Planar 7-link biped written by the host-sim model command (its export-urdf option): the stance foot is \
         the base link (fixed to the world), x forward, z up, joints about the lateral axis \
         (the model's counter-clockwise angles are rotations about -y), gravity {} m/s^2 along -z. \
         Only iyy acts in the plane; the sole is the union of each foot's two collision boxes. -->",
        p.gravity
    );
    out.push_str(
        body.trim_start_matches("<?xml version=\"1.0\"?>")
            .trim_start(),
    );
    out
}

/// Where values sit in the file's text, to give a refusal its line.
struct Source<'a>(&'a str);

impl Source<'_> {
    /// The line of the element `<kind name="name">` (a link or a joint), or of the element
    /// reached from it by `path` (each the first of its tag inside the one before), if found.
    fn line(&self, kind: &str, name: &str, path: &[&str]) -> Option<usize> {
        let text = self.0;
        let open = format!("<{kind}");
        let named = [format!("name=\"{name}\""), format!("name='{name}'")];
        let mut start = text.match_indices(&open).map(|(i, _)| i).find(|&i| {
            let rest = &text[i + open.len()..];
            let tag = &rest[..rest.find('>').unwrap_or(rest.len())];
            rest.starts_with(char::is_whitespace) && named.iter().any(|n| tag.contains(n))
        })?;
        let tag_end = text[start..].find('>').map_or(text.len(), |e| start + e);
        let end = if text[..tag_end].ends_with('/') {
            tag_end
        } else {
            text[start..]
                .find(&format!("</{kind}>"))
                .map_or(text.len(), |e| start + e)
        };
        for child in path {
            start += text[start..end].find(&format!("<{child}"))?;
        }
        Some(text[..start].matches('\n').count() + 1)
    }

    /// "line N: " for [`Self::line`], or nothing.
    fn at(&self, kind: &str, name: &str, path: &[&str]) -> String {
        self.line(kind, name, path)
            .map(|line| format!("line {line}: "))
            .unwrap_or_default()
    }

    /// A refusal of `value` of `attribute` (below `path` in element `kind` `name`): `why`,
    /// or that NaN or an infinity is not a value.
    fn refuse(
        &self,
        (kind, name): (&str, &str),
        path: &[&str],
        attribute: &str,
        value: f64,
        why: &str,
    ) -> UrdfError {
        let why = if value.is_nan() {
            "NaN is not a valid value"
        } else if value.is_infinite() {
            "it must be finite"
        } else {
            why
        };
        UrdfError::Value(format!(
            "{}{kind} `{name}`: {attribute} = {value}: {why}",
            self.at(kind, name, path)
        ))
    }

    /// `value` if `ok(value)` holds (never for NaN or an infinity), else [`Self::refuse`].
    fn require(
        &self,
        element: (&str, &str),
        path: &[&str],
        attribute: &str,
        value: f64,
        ok: impl Fn(f64) -> bool,
        why: &str,
    ) -> Result<f64, UrdfError> {
        if value.is_finite() && ok(value) {
            Ok(value)
        } else {
            Err(self.refuse(element, path, attribute, value, why))
        }
    }
}

/// A link's `<inertial>` as the planar model reads it, checked.
#[derive(Clone, Copy, Debug)]
struct PlanarInertial {
    mass: f64,
    /// Centre of mass in the link's frame, x (forward) and z (up), m.
    x: f64,
    z: f64,
    /// The inertia tensor in the link's frame (its rpy applied), kg·m².
    tensor: Matrix3<f64>,
}

impl PlanarInertial {
    /// Reads and checks every value of `link`'s inertial element.
    fn read(source: &Source, link: &Link) -> Result<Self, UrdfError> {
        let element = ("link", link.name.as_str());
        let inertial = &link.inertial;
        let origin = ["inertial", "origin"];
        let mass = source.require(
            element,
            &["inertial", "mass"],
            "inertial/mass@value",
            inertial.mass.value,
            |m| m > 0.0,
            "a mass must be positive",
        )?;
        let [x, y, z] = inertial.origin.xyz.0;
        let finite = |attribute: &str, value: f64| {
            source.require(element, &origin, attribute, value, |_| true, "")
        };
        finite("inertial/origin@xyz x", x)?;
        finite("inertial/origin@xyz z", z)?;
        source.require(
            element,
            &origin,
            "inertial/origin@xyz y",
            y,
            |y| y.abs() <= TOLERANCE,
            "the model is planar: a centre of mass must lie in the sagittal plane of its \
             link's frame (y = 0)",
        )?;
        let [roll, pitch, yaw] = inertial.origin.rpy.0;
        for (angle, value) in [("roll", roll), ("pitch", pitch), ("yaw", yaw)] {
            finite(&format!("inertial/origin@rpy {angle}"), value)?;
        }
        let i = &inertial.inertia;
        let at_inertia = ["inertial", "inertia"];
        for (name, value) in [
            ("ixx", i.ixx),
            ("ixy", i.ixy),
            ("ixz", i.ixz),
            ("iyy", i.iyy),
            ("iyz", i.iyz),
            ("izz", i.izz),
        ] {
            source.require(
                element,
                &at_inertia,
                &format!("inertial/inertia@{name}"),
                value,
                |_| true,
                "",
            )?;
        }
        let principal = Matrix3::new(
            i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
        );
        // URDF's rpy: about x, then y, then z, all fixed axes (R = Rz Ry Rx), as nalgebra's.
        let rotation = Rotation3::from_euler_angles(roll, pitch, yaw);
        let tensor = if [roll, pitch, yaw] == [0.0; 3] {
            principal
        } else {
            rotation.matrix() * principal * rotation.matrix().transpose()
        };
        let rotated = if [roll, pitch, yaw] == [0.0; 3] {
            ""
        } else {
            " (in the link's frame, turned by inertial/origin@rpy)"
        };
        let entry = |name: &str| format!("inertial/inertia@{name}{rotated}");
        source.require(
            element,
            &at_inertia,
            &entry("iyy"),
            tensor[(1, 1)],
            |v| v > 0.0,
            "the moment of inertia about the lateral axis must be positive",
        )?;
        for (name, value) in [("ixx", tensor[(0, 0)]), ("izz", tensor[(2, 2)])] {
            source.require(
                element,
                &at_inertia,
                &entry(name),
                value,
                |v| v >= 0.0,
                "a moment of inertia cannot be negative",
            )?;
        }
        for (name, value) in [("ixy", tensor[(0, 1)]), ("iyz", tensor[(1, 2)])] {
            source.require(
                element,
                &at_inertia,
                &entry(name),
                value,
                |v| v.abs() <= TOLERANCE * tensor[(1, 1)],
                "the model is planar: the lateral axis (y) must be a principal axis of the \
                 link's inertia",
            )?;
        }
        Ok(Self { mass, x, z, tensor })
    }

    /// For a calf, thigh or torso, whose centre of mass the model puts on the line between
    /// its joints: refuses an offset off it.
    fn on_axis(&self, source: &Source, link: &Link, what: &str) -> Result<(), UrdfError> {
        source
            .require(
                ("link", &link.name),
                &["inertial", "origin"],
                "inertial/origin@xyz x",
                self.x,
                |x| x.abs() <= TOLERANCE,
                &format!(
                    "the model's {what} has its centre of mass on the line between its joints \
                 (x = 0) and no parameter for an offset off it"
                ),
            )
            .map(|_| ())
    }

    /// Every value read, labelled, for comparing the legs (`com` the centre of mass along
    /// the link as the model measures it).
    fn values(&self, com: f64) -> [(&'static str, f64); 7] {
        let t = &self.tensor;
        [
            ("inertial/mass@value", self.mass),
            ("inertial/origin@xyz x", self.x),
            ("centre of mass along the link (inertial/origin@xyz z)", com),
            ("inertial/inertia@iyy", t[(1, 1)]),
            ("inertial/inertia@ixx", t[(0, 0)]),
            ("inertial/inertia@izz", t[(2, 2)]),
            ("inertial/inertia@ixz", t[(0, 2)]),
        ]
    }
}

/// A foot's sole from its box collisions: the union of the boxes, whose bottoms must be at
/// one height (a flat sole), not rotated. Returns (toe, heel, ankle height).
fn sole(source: &Source, link: &Link) -> Result<(f64, f64, f64), UrdfError> {
    let element = ("link", link.name.as_str());
    let at = ["collision"];
    let boxes: Vec<(&Collision, [f64; 3])> = link
        .collision
        .iter()
        .filter_map(|c| match c.geometry {
            Geometry::Box { size } => Some((c, size.0)),
            _ => None,
        })
        .collect();
    if boxes.is_empty() {
        return Err(UrdfError::Layout(format!(
            "{}foot `{}` has no box collision (the sole)",
            source.at("link", &link.name, &[]),
            link.name
        )));
    }
    let (mut toe, mut heel, mut bottom) = (f64::NEG_INFINITY, f64::NEG_INFINITY, None);
    for (collision, size) in boxes {
        let [cx, _, cz] = collision.origin.xyz.0;
        for (axis, value) in [("x", cx), ("z", cz)] {
            source.require(
                element,
                &at,
                &format!("collision/origin@xyz {axis}"),
                value,
                |_| true,
                "",
            )?;
        }
        for angle in collision.origin.rpy.0 {
            source.require(
                element,
                &at,
                "collision/origin@rpy",
                angle,
                |a| a.abs() <= TOLERANCE,
                "a sole box must not be rotated (the sole is flat, along x)",
            )?;
        }
        for (axis, value) in [("x", size[0]), ("z", size[2])] {
            source.require(
                element,
                &at,
                &format!("collision/geometry/box@size {axis}"),
                value,
                |v| v >= 0.0,
                "a size cannot be negative",
            )?;
        }
        toe = toe.max(cx + size[0] / 2.0);
        heel = heel.max(size[0] / 2.0 - cx);
        let low = cz - size[2] / 2.0;
        match bottom {
            None => bottom = Some(low),
            Some(b) if (low - b).abs() <= TOLERANCE => {}
            Some(b) => {
                return Err(source.refuse(
                    element,
                    &at,
                    "the bottom of a sole box (collision/origin@xyz z − size z / 2)",
                    low,
                    &format!("the sole is flat: every box's bottom must be at one height ({b})"),
                ));
            }
        }
    }
    let ankle_height = -bottom.unwrap_or_default();
    source.require(
        element,
        &at,
        "the toe (the sole boxes' front)",
        toe,
        |t| t > 0.0,
        "the toe must be ahead of the ankle",
    )?;
    source.require(
        element,
        &at,
        "the heel (the sole boxes' back)",
        heel,
        |h| h >= 0.0,
        "the heel cannot be ahead of the ankle",
    )?;
    source.require(
        element,
        &at,
        "the ankle height (minus the sole boxes' bottom)",
        ankle_height,
        |a| a >= 0.0,
        "the ankle cannot be below the sole",
    )?;
    Ok((toe, heel, ankle_height))
}

/// Where a document's tags stop nesting.
enum Misnesting<'a> {
    /// The closing tag `</closing>` at line `at` closes `<opened>` from line `opened_at`
    /// (`opened` empty: no element is open).
    Closed {
        opened: &'a str,
        opened_at: usize,
        closing: &'a str,
        at: usize,
    },
    /// `<opened>` from line `opened_at` is still open at the end.
    Open { opened: &'a str, opened_at: usize },
}

/// The first element closed by another's tag, or the innermost left open at the end, by a
/// scan of the tags (comments, declarations, CDATA and quoted attribute values skipped).
/// `None` if the tags nest.
fn misnested(text: &str) -> Option<Misnesting<'_>> {
    let line = |at: usize| text[..at].matches('\n').count() + 1;
    let mut open: Vec<(&str, usize)> = Vec::new();
    let mut at = 0;
    while let Some(offset) = text[at..].find('<') {
        let start = at + offset;
        let rest = &text[start..];
        let skip = [
            ("<!--", "-->"),
            ("<![CDATA[", "]]>"),
            ("<?", "?>"),
            ("<!", ">"),
        ]
        .into_iter()
        .find(|(opening, _)| rest.starts_with(opening));
        if let Some((opening, closing)) = skip {
            at = start
                + opening.len()
                + rest[opening.len()..]
                    .find(closing)
                    .map_or(rest.len() - opening.len(), |e| e + closing.len());
            continue;
        }
        // The tag's end: the first '>' outside quotes.
        let mut quote = None;
        let end = rest
            .char_indices()
            .skip(1)
            .find_map(|(i, c)| match (quote, c) {
                (None, '"' | '\'') => {
                    quote = Some(c);
                    None
                }
                (Some(q), c) if c == q => {
                    quote = None;
                    None
                }
                (None, '>') => Some(i),
                _ => None,
            });
        let Some(end) = end else { break };
        let tag = &rest[1..end];
        let name = tag
            .trim_start_matches('/')
            .split(|c: char| c.is_whitespace() || c == '/')
            .next()
            .unwrap_or_default();
        if tag.starts_with('/') {
            match open.pop() {
                Some((opened, _)) if opened == name => {}
                other => {
                    let (opened, opened_at) = other.unwrap_or(("", line(start)));
                    return Some(Misnesting::Closed {
                        opened,
                        opened_at,
                        closing: name,
                        at: line(start),
                    });
                }
            }
        } else if !tag.ends_with('/') {
            open.push((name, line(start)));
        }
        at = start + end + 1;
    }
    open.pop()
        .map(|(opened, opened_at)| Misnesting::Open { opened, opened_at })
}

/// A parse error as the reader tells it: a truncated file as such, a closing tag that does
/// not match with both lines, the parser's line and column where it has them.
fn parse_error(text: &str, e: &urdf_rs::UrdfError) -> UrdfError {
    let message = e.to_string();
    if message.contains("No elements found") || message.contains("not properly nested") {
        if text.trim().is_empty() {
            return UrdfError::Parse("the file is empty".into());
        }
        let last = text.lines().count();
        return UrdfError::Parse(match misnested(text) {
            Some(Misnesting::Closed {
                opened: "",
                closing,
                at,
                ..
            }) => format!("line {at}: the closing tag `</{closing}>` closes no element"),
            Some(Misnesting::Closed {
                opened,
                opened_at,
                closing,
                at,
            }) => format!(
                "line {at}: the closing tag `</{closing}>` does not match `<{opened}>` opened \
                 at line {opened_at}"
            ),
            Some(Misnesting::Open { opened, opened_at }) => format!(
                "unexpected end of file at line {last}: `<{opened}>` opened at line \
                 {opened_at} is not closed (is the file truncated?)"
            ),
            None => format!(
                "unexpected end of file at line {last}: the document ends before its root \
                 element is closed (is the file truncated?)"
            ),
        });
    }
    // RustyXML's "Parse error; Line: 3, Column: 5, Reason: …".
    let located = message
        .strip_prefix("Parse error; Line: ")
        .and_then(|rest| rest.split_once(", Column: "))
        .and_then(|(line, rest)| {
            rest.split_once(", Reason: ")
                .map(|(column, reason)| format!("line {line}, column {column}: {reason}"))
        });
    UrdfError::Parse(located.unwrap_or(message))
}

/// The model's parameters, and the robot's name, from a URDF document (gravity is not in
/// URDF: `gravity`). See the module's documentation for what is read and what refused.
pub fn from_urdf(text: &str, gravity: f64) -> Result<UrdfRobot, UrdfError> {
    let robot = urdf_rs::read_from_string(text).map_err(|e| parse_error(text, &e))?;
    let source = Source(text);
    let layout = |message: String| UrdfError::Layout(message);
    for (i, l) in robot.links.iter().enumerate() {
        if robot.links[..i].iter().any(|other| other.name == l.name) {
            return Err(layout(format!(
                "{}link `{}` is defined twice",
                source.at("link", &l.name, &[]),
                l.name
            )));
        }
    }
    for joint in &robot.joints {
        for (end, link) in [("parent", &joint.parent.link), ("child", &joint.child.link)] {
            if !robot.links.iter().any(|l| l.name == *link) {
                return Err(layout(format!(
                    "{}joint `{}`: {end} link `{link}` does not exist",
                    source.at("joint", &joint.name, &[end]),
                    joint.name
                )));
            }
        }
    }
    if robot.links.len() != 7 {
        return Err(layout(format!(
            "{} links, expected 7 (two feet, two calves, two thighs, a torso)",
            robot.links.len()
        )));
    }
    let revolute: Vec<&Joint> = robot
        .joints
        .iter()
        .filter(|j| !matches!(j.joint_type, JointType::Fixed))
        .collect();
    if revolute.len() != 6 || robot.joints.len() != 6 {
        return Err(layout(format!(
            "{} joints ({} movable), expected 6 revolute joints",
            robot.joints.len(),
            revolute.len()
        )));
    }
    // Walk the chain from the link that is no joint's child.
    let children: Vec<&str> = robot.joints.iter().map(|j| j.child.link.as_str()).collect();
    let roots: Vec<&Link> = robot
        .links
        .iter()
        .filter(|l| !children.contains(&l.name.as_str()))
        .collect();
    let [root] = roots.as_slice() else {
        return Err(layout(format!(
            "{} root links, expected one (the stance foot)",
            roots.len()
        )));
    };
    let mut chain: Vec<&Link> = vec![root];
    let mut joints: Vec<&Joint> = Vec::new();
    while chain.len() < 7 {
        let last = chain.last().map(|l| l.name.as_str()).unwrap_or_default();
        let next: Vec<&Joint> = robot
            .joints
            .iter()
            .filter(|j| j.parent.link == last)
            .collect();
        let [joint] = next.as_slice() else {
            return Err(layout(format!(
                "{}link `{last}` has {} child joints; a serial chain has one",
                source.at("link", last, &[]),
                next.len()
            )));
        };
        let Some(child) = robot.links.iter().find(|l| l.name == joint.child.link) else {
            return Err(layout(format!(
                "joint `{}`: child link `{}` does not exist",
                joint.name, joint.child.link
            )));
        };
        joints.push(joint);
        chain.push(child);
    }
    let zero = |v: f64| v.abs() <= TOLERANCE;
    for (i, joint) in joints.iter().enumerate() {
        let element = ("joint", joint.name.as_str());
        if !matches!(
            joint.joint_type,
            JointType::Revolute | JointType::Continuous
        ) {
            return Err(layout(format!(
                "{}joint `{}` is not revolute",
                source.at("joint", &joint.name, &[]),
                joint.name
            )));
        }
        let expected = if i < 3 { -1.0 } else { 1.0 };
        let [ax, ay, az] = joint.axis.xyz.0;
        if !(zero(ax) && zero(az) && zero(ay - expected)) {
            return Err(layout(format!(
                "{}joint `{}` (chain position {}) has axis ({ax}, {ay}, {az}); the model needs (0, {expected}, 0)",
                source.at("joint", &joint.name, &["axis"]),
                joint.name,
                i + 1
            )));
        }
        let [x, y, z] = joint.origin.xyz.0;
        source.require(element, &["origin"], "origin@xyz z", z, |_| true, "")?;
        if !(zero(x) && zero(y) && joint.origin.rpy.0.iter().all(|r| zero(*r))) {
            return Err(layout(format!(
                "{}joint `{}` is offset along x or y or rotated (origin xyz ({x}, {y}, {z}), rpy {:?}); the model's links are straight",
                source.at("joint", &joint.name, &["origin"]),
                joint.name,
                joint.origin.rpy.0
            )));
        }
    }
    let z = |i: usize| joints[i].origin.xyz.0[2];
    if !(zero(z(0)) && zero(z(3))) {
        return Err(layout(
            "the stance ankle sits at the foot's frame and both hips at the torso's (origin z = 0)"
                .into(),
        ));
    }
    // Lengths: the stance knee and hip joints sit above the calf's and thigh's lower joints,
    // the swing knee and ankle below the hip and knee.
    let length = |i: usize, sign: f64, what: &str| {
        source
            .require(
                ("joint", &joints[i].name),
                &["origin"],
                "origin@xyz z",
                z(i),
                |z| sign * z > 0.0,
                &format!(
                    "the {what}'s length must be positive (the joint {} the one before it)",
                    if sign > 0.0 { "above" } else { "below" }
                ),
            )
            .map(|z| sign * z)
    };
    let (calf_length, thigh_length) = (length(1, 1.0, "calf")?, length(2, 1.0, "thigh")?);
    let (swing_thigh_length, swing_calf_length) =
        (length(4, -1.0, "thigh")?, length(5, -1.0, "calf")?);

    let inertial = chain
        .iter()
        .map(|l| PlanarInertial::read(&source, l))
        .collect::<Result<Vec<_>, _>>()?;
    for (i, what) in [
        (1, "calf"),
        (2, "thigh"),
        (3, "torso"),
        (4, "thigh"),
        (5, "calf"),
    ] {
        inertial[i].on_axis(&source, chain[i], what)?;
    }
    let (stance_sole, swing_sole) = (sole(&source, chain[0])?, sole(&source, chain[6])?);

    // Both legs, value by value, stance against swing.
    let mut differences = Vec::new();
    let mut compare = |links: (usize, usize), what: &str, a: f64, b: f64| {
        if (a - b).abs() > TOLERANCE * (1.0 + a.abs().max(b.abs())) {
            differences.push(format!(
                "`{}` and `{}`, {what}: {a} against {b}",
                chain[links.0].name, chain[links.1].name
            ));
        }
    };
    let foot_com = |i: usize| -inertial[i].z;
    for ((what, a), (_, b)) in inertial[0]
        .values(foot_com(0))
        .into_iter()
        .zip(inertial[6].values(foot_com(6)))
    {
        compare((0, 6), what, a, b);
    }
    for (what, a, b) in [
        ("toe", stance_sole.0, swing_sole.0),
        ("heel", stance_sole.1, swing_sole.1),
        ("ankle height", stance_sole.2, swing_sole.2),
    ] {
        compare((0, 6), what, a, b);
    }
    // The model measures a leg link's centre of mass from its lower joint: the stance link's
    // frame is there, the swing link's is at its upper joint, the length above.
    let swing_com = |i: usize, length: f64| length + inertial[i].z;
    for ((stance, swing), (stance_length, swing_length)) in [
        ((1, 5), (calf_length, swing_calf_length)),
        ((2, 4), (thigh_length, swing_thigh_length)),
    ] {
        compare(
            (stance, swing),
            "length (joint origin@xyz z)",
            stance_length,
            swing_length,
        );
        for ((what, a), (_, b)) in inertial[stance]
            .values(inertial[stance].z)
            .into_iter()
            .zip(inertial[swing].values(swing_com(swing, swing_length)))
        {
            compare((stance, swing), what, a, b);
        }
    }
    if !differences.is_empty() {
        return Err(layout(format!(
            "the two legs must be identical (the relabelling at impact swaps them); stance against swing: {}",
            differences.join("; ")
        )));
    }
    let leg_link = |i: usize, length: f64| LegLink {
        mass: inertial[i].mass,
        length,
        com_from_lower_joint: inertial[i].z,
        inertia: inertial[i].tensor[(1, 1)],
    };
    let (toe, heel, ankle_height) = stance_sole;
    let parameters = BipedParameters {
        foot: Foot {
            mass: inertial[0].mass,
            toe,
            heel,
            ankle_height,
            com_forward: inertial[0].x,
            com_below_ankle: -inertial[0].z,
            inertia: inertial[0].tensor[(1, 1)],
        },
        calf: leg_link(1, calf_length),
        thigh: leg_link(2, thigh_length),
        torso: Torso {
            mass: inertial[3].mass,
            com_above_hip: inertial[3].z,
            inertia: inertial[3].tensor[(1, 1)],
        },
        gravity,
    };
    // Every value was checked above; what the model's own validation would still refuse
    // (gravity) is named by it.
    parameters
        .validate()
        .map_err(|e| UrdfError::Value(format!("{} = {}: {}", e.name, e.value, e.requirement)))?;
    Ok(UrdfRobot {
        name: robot.name,
        parameters,
    })
}

#[cfg(test)]
mod tests;
