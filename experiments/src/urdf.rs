//! The planar biped as URDF, the robotics ecosystem's robot description, so other tools
//! (Pinocchio, RViz) can load and check the model and real AMBER2 numbers can arrive as a
//! file: [`to_urdf`] writes [`BipedParameters`], [`from_urdf`] reads them back and says
//! precisely what in a file does not fit the model.
//!
//! The description is the stance foot fixed to the world as the base link, then the chain
//! stance calf, stance thigh, torso, swing thigh, swing calf, swing foot, joined by six
//! revolute joints about the lateral axis. x points forward, z up. Each link's frame sits at
//! the joint that connects it towards the base (the stance ankle for the stance foot). The
//! model's joint angles are counter-clockwise seen with x to the right and z up, which is a
//! rotation about −y: the stance chain's axes are (0, −1, 0) and the swing chain's, whose
//! angles enter with a minus sign (`docs/conventions.md`), are (0, 1, 0). Only the inertia
//! about y acts in the plane; ixx and izz are written equal to it. The sole is a box on each
//! foot's collision geometry, from heel to toe, with its bottom face at the sole.

use std::fmt::Write as _;

use controller::biped::{BipedParameters, Foot, LegLink, Torso};
use urdf_rs::{
    Axis, Collision, Geometry, Inertia, Inertial, Joint, JointLimit, JointType, Link, LinkName,
    Mass, Pose, Robot, Vec3,
};

/// Why a URDF does not describe this model, in words that name the element.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum UrdfError {
    /// Not URDF at all.
    #[error("not a readable URDF: {0}")]
    Parse(String),
    /// URDF, but not a 7-link planar biped with this joint layout.
    #[error("does not match the 7-link planar biped: {0}")]
    Layout(String),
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

/// Thickness of the sole box, m (only its bottom face carries information).
const SOLE_THICKNESS: f64 = 0.01;

fn pose(x: f64, z: f64) -> Pose {
    Pose {
        xyz: Vec3([x, 0.0, z]),
        rpy: Vec3([0.0; 3]),
    }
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
        collision: sole
            .map(|foot| Collision {
                name: Some(format!("{name}_sole")),
                origin: pose(
                    (foot.toe - foot.heel) / 2.0,
                    -foot.ankle_height + SOLE_THICKNESS / 2.0,
                ),
                geometry: Geometry::Box {
                    size: Vec3([foot.heel + foot.toe, 0.1, SOLE_THICKNESS]),
                },
            })
            .into_iter()
            .collect(),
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
         Only iyy acts in the plane. -->",
        p.gravity
    );
    out.push_str(
        body.trim_start_matches("<?xml version=\"1.0\"?>")
            .trim_start(),
    );
    out
}

/// The model's parameters from a URDF document (gravity is not in URDF: `gravity`).
pub fn from_urdf(text: &str, gravity: f64) -> Result<BipedParameters, UrdfError> {
    let robot = urdf_rs::read_from_string(text).map_err(|e| UrdfError::Parse(e.to_string()))?;
    let layout = |message: String| UrdfError::Layout(message);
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
                "link `{last}` has {} child joints; a serial chain has one",
                next.len()
            )));
        };
        let Some(child) = robot.links.iter().find(|l| l.name == joint.child.link) else {
            return Err(layout(format!(
                "joint `{}` names a missing child link",
                joint.name
            )));
        };
        joints.push(joint);
        chain.push(child);
    }
    for (i, joint) in joints.iter().enumerate() {
        if !matches!(
            joint.joint_type,
            JointType::Revolute | JointType::Continuous
        ) {
            return Err(layout(format!("joint `{}` is not revolute", joint.name)));
        }
        let expected = if i < 3 { -1.0 } else { 1.0 };
        let [ax, ay, az] = joint.axis.xyz.0;
        if ax.abs() > 1e-9 || az.abs() > 1e-9 || (ay - expected).abs() > 1e-9 {
            return Err(layout(format!(
                "joint `{}` (chain position {}) has axis ({ax}, {ay}, {az}); the model needs (0, {expected}, 0)",
                joint.name,
                i + 1
            )));
        }
        let [x, y, _] = joint.origin.xyz.0;
        if x.abs() > 1e-9 || y.abs() > 1e-9 || joint.origin.rpy.0.iter().any(|r| r.abs() > 1e-9) {
            return Err(layout(format!(
                "joint `{}` is offset along x or y or rotated; the model's links are straight",
                joint.name
            )));
        }
    }
    let z = |i: usize| joints[i].origin.xyz.0[2];
    let com = |i: usize| {
        let [x, _, z] = chain[i].inertial.origin.xyz.0;
        (x, z)
    };
    let mass = |i: usize| chain[i].inertial.mass.value;
    let inertia = |i: usize| chain[i].inertial.inertia.iyy;
    let foot = |i: usize| -> Result<Foot, UrdfError> {
        let sole = chain[i]
            .collision
            .iter()
            .find_map(|c| match c.geometry {
                Geometry::Box { size } => Some((c.origin.xyz.0, size.0)),
                _ => None,
            })
            .ok_or_else(|| {
                layout(format!(
                    "foot `{}` has no box collision (the sole)",
                    chain[i].name
                ))
            })?;
        let ([cx, _, cz], [sx, _, sz]) = sole;
        let (fx, fz) = com(i);
        Ok(Foot {
            mass: mass(i),
            toe: cx + sx / 2.0,
            heel: sx / 2.0 - cx,
            ankle_height: -(cz - sz / 2.0),
            com_forward: fx,
            com_below_ankle: -fz,
            inertia: inertia(i),
        })
    };
    let (stance_foot, swing_foot) = (foot(0)?, foot(6)?);
    let calf = LegLink {
        mass: mass(1),
        length: z(1),
        com_from_lower_joint: com(1).1,
        inertia: inertia(1),
    };
    let thigh = LegLink {
        mass: mass(2),
        length: z(2),
        com_from_lower_joint: com(2).1,
        inertia: inertia(2),
    };
    let swing_thigh = LegLink {
        mass: mass(4),
        length: -z(4),
        com_from_lower_joint: -z(4) + com(4).1,
        inertia: inertia(4),
    };
    let swing_calf = LegLink {
        mass: mass(5),
        length: -z(5),
        com_from_lower_joint: -z(5) + com(5).1,
        inertia: inertia(5),
    };
    let same = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()));
    let mut differences = Vec::new();
    let mut compare = |what: &str, a: f64, b: f64| {
        if !same(a, b) {
            differences.push(format!("{what}: {a} against {b}"));
        }
    };
    compare("foot mass", stance_foot.mass, swing_foot.mass);
    compare("foot inertia", stance_foot.inertia, swing_foot.inertia);
    compare("toe", stance_foot.toe, swing_foot.toe);
    compare("heel", stance_foot.heel, swing_foot.heel);
    compare(
        "ankle height",
        stance_foot.ankle_height,
        swing_foot.ankle_height,
    );
    compare(
        "foot com x",
        stance_foot.com_forward,
        swing_foot.com_forward,
    );
    compare(
        "foot com z",
        stance_foot.com_below_ankle,
        swing_foot.com_below_ankle,
    );
    for (name, a, b) in [("calf", calf, swing_calf), ("thigh", thigh, swing_thigh)] {
        compare(&format!("{name} mass"), a.mass, b.mass);
        compare(&format!("{name} length"), a.length, b.length);
        compare(
            &format!("{name} centre of mass"),
            a.com_from_lower_joint,
            b.com_from_lower_joint,
        );
        compare(&format!("{name} inertia"), a.inertia, b.inertia);
    }
    if z(0).abs() > 1e-9 || z(3).abs() > 1e-9 {
        differences
            .push("the stance ankle sits at the foot's frame and both hips at the torso's".into());
    }
    if !differences.is_empty() {
        return Err(layout(format!(
            "the two legs must be identical (the relabelling at impact swaps them); stance against swing: {}",
            differences.join("; ")
        )));
    }
    Ok(BipedParameters {
        foot: stance_foot,
        calf,
        thigh,
        torso: Torso {
            mass: mass(3),
            com_above_hip: com(3).1,
            inertia: inertia(3),
        },
        gravity,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use controller::biped::{BipedModel, Coordinates, Kinematics};

    #[test]
    fn exported_and_reimported_the_model_has_the_same_dynamics() {
        let p = BipedParameters::amber3_flat_foot();
        let text = to_urdf(&p, "amber3_flat_foot");
        let back = from_urdf(&text, p.gravity).unwrap();
        let (a, b) = (BipedModel::new(p).unwrap(), BipedModel::new(back).unwrap());
        for k in 0..20 {
            let x = f64::from(k);
            let q = Coordinates::from_fn(|i, _| 0.3 * ((i as f64 + 1.0) * (x + 0.7)).sin());
            let qd = Coordinates::from_fn(|i, _| 1.1 * ((i as f64 + 2.0) * (x + 0.3)).cos());
            let (ka, kb) = (Kinematics::new(&q, &qd), Kinematics::new(&q, &qd));
            let (ea, eb) = (a.equations_of_motion(&ka), b.equations_of_motion(&kb));
            assert!((ea.mass_matrix - eb.mass_matrix).amax() < 1e-12);
            assert!((ea.bias_forces - eb.bias_forces).amax() < 1e-10);
        }
    }

    /// A generic URDF forward kinematics (frame = parent frame · origin · rotation about the
    /// joint's axis), written from the URDF specification and sharing nothing with the
    /// model, puts every joint where the model does: the axes and signs are right for other
    /// tools too.
    #[test]
    fn a_generic_urdf_forward_kinematics_agrees_with_the_model() {
        use controller::nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
        let p = BipedParameters::amber3_flat_foot();
        let robot = urdf_rs::read_from_string(&to_urdf(&p, "x")).unwrap();
        let model = BipedModel::new(p).unwrap();
        for k in 0..10 {
            let x = f64::from(k);
            let mut q = Coordinates::zeros();
            for i in 3..9 {
                q[i] = 0.6 * ((i as f64) * (x + 0.4)).sin();
            }
            // Walk the chain by joint order; the base (stance foot) is the world frame.
            let mut frame = Isometry3::identity();
            let mut joint_positions = Vec::new();
            for (i, name) in JOINTS.iter().enumerate() {
                let joint = robot.joints.iter().find(|j| j.name == *name).unwrap();
                let [ox, oy, oz] = joint.origin.xyz.0;
                let axis = Vector3::from(joint.axis.xyz.0);
                frame = frame
                    * Isometry3::from_parts(
                        Translation3::new(ox, oy, oz),
                        UnitQuaternion::identity(),
                    )
                    * Isometry3::from_parts(
                        Translation3::identity(),
                        UnitQuaternion::from_scaled_axis(axis * q[3 + i]),
                    );
                joint_positions.push(frame.translation.vector);
            }
            // The swing ankle's frame origin is the last joint; the model's points:
            let s = model.skeleton(&Kinematics::at_rest(&q));
            let at = |v: Vector3<f64>, x: f64, z: f64| {
                (v.x - x).abs() < 1e-12 && v.y.abs() < 1e-15 && (v.z - z).abs() < 1e-12
            };
            assert!(at(joint_positions[1], s.stance_knee.x, s.stance_knee.y));
            assert!(at(joint_positions[2], s.hip.x, s.hip.y));
            assert!(at(joint_positions[4], s.swing_knee.x, s.swing_knee.y));
            assert!(at(
                joint_positions[5],
                s.swing_foot.ankle.x,
                s.swing_foot.ankle.y
            ));
            // And the swing foot's toe, from the sole box of its collision geometry.
            let foot = robot.links.iter().find(|l| l.name == "swing_foot").unwrap();
            let c = &foot.collision[0];
            let Geometry::Box { size } = c.geometry else {
                panic!()
            };
            let [cx, _, cz] = c.origin.xyz.0;
            let toe = frame
                * controller::nalgebra::Point3::new(
                    cx + size.0[0] / 2.0,
                    0.0,
                    cz - size.0[2] / 2.0,
                );
            assert!(
                (toe.x - s.swing_foot.toe.x).abs() < 1e-12
                    && (toe.z - s.swing_foot.toe.y).abs() < 1e-12
            );
        }
    }

    #[test]
    fn a_file_that_does_not_fit_says_what() {
        let p = BipedParameters::amber3_flat_foot();
        let text = to_urdf(&p, "x");
        let tilted = text.replacen("0 -1 0", "1 0 0", 1);
        let e = from_urdf(&tilted, 9.81).unwrap_err().to_string();
        assert!(e.contains("stance_ankle") && e.contains("axis"), "{e}");
        // The first link with the legs' mass is the stance calf.
        let uneven = text.replacen(&format!("{}", p.calf.mass), "4.5", 1);
        let e = from_urdf(&uneven, 9.81).unwrap_err().to_string();
        assert!(
            e.contains("legs must be identical") && e.contains("calf mass: 4.5"),
            "{e}"
        );
        let e = from_urdf("<robot name=\"r\"><link name=\"a\"/></robot>", 9.81)
            .unwrap_err()
            .to_string();
        assert!(e.contains("1 links, expected 7"), "{e}");
    }
}
