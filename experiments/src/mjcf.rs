//! The planar biped as MJCF, MuJoCo's model format, so that MuJoCo can be a second,
//! independent plant for the robot loop (`mujoco/` drives it): [`to_mjcf`] writes
//! [`BipedParameters`] (the configuration's model, or a URDF's read by `--urdf`) with the
//! ground's friction and MuJoCo's default contact.
//!
//! Owns the MJCF's layout and the map between MuJoCo's coordinates and the motors. Does not
//! own the map between MuJoCo's coordinates and the controller's (the stance foot is the
//! controller's base and changes at each step; `mujoco/biped.py` maps and the model test
//! checks the map) or the contact parameters of the conditions (the harness sets those).
//!
//! # Layout
//!
//! MuJoCo needs one fixed tree, so the torso is its root: `root_x` and `root_z` (slides along
//! x and z: the hip's position in the world) and `root_pitch` (a hinge about −y: the torso's
//! absolute angle φ_tor, counter-clockwise seen with x to the right and z up, as
//! `docs/conventions.md` measures every angle). Each leg hangs from the hip: thigh, calf,
//! foot, joined by hinges about +y, so that each joint's angle is the parent's absolute angle
//! minus the child's. That is exactly the controller's joint angle for either leg in either
//! role (θ_sh = φ_tor − φ_st, θ_nsh = φ_tor − φ_nst, and so on down the chain), so MuJoCo's
//! six joint angles are the motors' angles, in the motors' order (left hip, knee, ankle,
//! right hip, knee, ankle: `controller::robot::Motor::ALL`), and the six actuators (torque
//! motors, gear 1, no limits) are the motors in that order.
//!
//! Each body's frame sits at its upper joint; the foot's at the ankle, with x forward along
//! the sole. Inertias are given explicitly (`inertiafromgeom="false"`: the geometry carries
//! no mass), the lateral moment is the model's and the other two are written equal to it
//! (only the lateral one acts in the plane). No joint has armature, damping, stiffness or a
//! limit, so MuJoCo's mass matrix and bias forces are the model's.
//!
//! Only the soles touch anything: each foot's sole is a box from the heel to the toe, its
//! underside one ankle height below the ankle, colliding with the floor plane and nothing
//! else (the legs pass each other in the plane). A touch sensor at each heel and toe (a site
//! box around that end of the sole's underside) reads the normal load there, the load cells
//! the robot loop reads. Friction is the configuration's ground's (MuJoCo takes the larger of
//! the two geoms'); the contact's solref and solimp are MuJoCo's defaults, written out.

use std::fmt::Write as _;

use controller::biped::BipedParameters;

/// The joints in MuJoCo's qpos order: the root's three, then the motors' six.
pub const JOINTS: [&str; 9] = [
    "root_x",
    "root_z",
    "root_pitch",
    "left_hip",
    "left_knee",
    "left_ankle",
    "right_hip",
    "right_knee",
    "right_ankle",
];

/// The touch sensors in `sensordata` order: left heel, left toe, right heel, right toe (the
/// order of `SensorFrame::contact`).
pub const TOUCH_SENSORS: [&str; 4] = ["left_heel", "left_toe", "right_heel", "right_toe"];

/// MuJoCo's default contact: solref (time constant s, damping ratio) and solimp.
pub const DEFAULT_SOLREF: [f64; 2] = [0.02, 1.0];
/// MuJoCo's default solimp (d₀, d_width, width m).
pub const DEFAULT_SOLIMP: [f64; 3] = [0.9, 0.95, 0.001];

/// The integration step written into the model, s: a twentieth of MuJoCo's default 2 ms, ten
/// to a control period, as our plant's RK4 takes. A landing on MuJoCo's default contact lasts
/// about 2.5 ms, 25 of these steps; at 0.5 ms the first step's touchdown time moves by 2 ms
/// (`docs/mujoco.md` has the study). The harness may set another.
pub const TIMESTEP: f64 = 0.0001;

/// Half the sole's width across the plane, m (it carries no information: the contacts at
/// ±this balance each other, and nothing rolls).
const SOLE_HALF_WIDTH: f64 = 0.04;
/// Half the touch sites' size along and normal to the sole, m: they catch the contacts at
/// the sole's end corners (MuJoCo puts a contact's point midway through the penetration).
const TOUCH_HALF_SIZE: f64 = 0.01;

/// The model as an MJCF document, with the ground's friction coefficient `friction`.
#[must_use]
pub fn to_mjcf(p: &BipedParameters, name: &str, friction: f64) -> String {
    let (foot, calf, thigh, torso) = (p.foot, p.calf, p.thigh, p.torso);
    let mut s = String::new();
    let mut line = |indent: usize, text: &str| {
        let _ = writeln!(s, "{:indent$}{text}", "", indent = 2 * indent);
    };
    let inertial = |x: f64, z: f64, mass: f64, inertia: f64| {
        format!(
            r#"<inertial pos="{x} 0 {z}" mass="{mass}" diaginertia="{inertia} {inertia} {inertia}"/>"#
        )
    };
    let [solref_t, solref_d] = DEFAULT_SOLREF;
    let [d0, dw, width] = DEFAULT_SOLIMP;
    line(
        0,
        &format!(
            "<!-- {name}: written by `host-sim model --export-mjcf` (experiments/src/mjcf.rs); \
             the layout is documented there. -->"
        ),
    );
    line(0, &format!(r#"<mujoco model="{name}">"#));
    line(
        1,
        r#"<compiler angle="radian" inertiafromgeom="false" autolimits="false"/>"#,
    );
    line(
        1,
        &format!(
            r#"<option timestep="{TIMESTEP}" gravity="0 0 {}"/>"#,
            -p.gravity
        ),
    );
    line(1, "<default>");
    line(
        2,
        r#"<joint armature="0" damping="0" stiffness="0" frictionloss="0" limited="false"/>"#,
    );
    line(
        2,
        &format!(
            r#"<geom contype="0" conaffinity="0" condim="3" friction="{friction} 0.005 0.0001" solref="{solref_t} {solref_d}" solimp="{d0} {dw} {width}" rgba="0.6 0.6 0.7 1"/>"#
        ),
    );
    line(
        2,
        r#"<motor gear="1" ctrllimited="false" forcelimited="false"/>"#,
    );
    line(1, "</default>");
    line(1, "<worldbody>");
    line(
        2,
        r#"<geom name="floor" type="plane" size="0 0 1" conaffinity="1" rgba="0.8 0.8 0.8 1"/>"#,
    );
    line(2, r#"<body name="torso">"#);
    line(3, r#"<joint name="root_x" type="slide" axis="1 0 0"/>"#);
    line(3, r#"<joint name="root_z" type="slide" axis="0 0 1"/>"#);
    line(
        3,
        r#"<joint name="root_pitch" type="hinge" axis="0 -1 0"/>"#,
    );
    line(
        3,
        &inertial(0.0, torso.com_above_hip, torso.mass, torso.inertia),
    );
    line(
        3,
        &format!(
            r#"<geom type="capsule" fromto="0 0 0 0 0 {}" size="0.03"/>"#,
            2.0 * torso.com_above_hip
        ),
    );
    line(3, r#"<site name="imu" pos="0 0 0"/>"#);
    for leg in ["left", "right"] {
        // Thigh and calf alike: the body (hanging from the parent's lower joint), its hinge,
        // its inertia and a capsule down its length; the foot hangs from the calf.
        let segments = [("thigh", "hip", &thigh), ("calf", "knee", &calf)];
        let mut parent_length = None;
        for (depth, (body, joint, link)) in (3..).zip(segments) {
            let pos = parent_length.map_or(String::new(), |l: f64| format!(r#" pos="0 0 {}""#, -l));
            line(depth, &format!(r#"<body name="{leg}_{body}"{pos}>"#));
            line(
                depth + 1,
                &format!(r#"<joint name="{leg}_{joint}" type="hinge" axis="0 1 0"/>"#),
            );
            line(
                depth + 1,
                &inertial(
                    0.0,
                    -(link.length - link.com_from_lower_joint),
                    link.mass,
                    link.inertia,
                ),
            );
            line(
                depth + 1,
                &format!(
                    r#"<geom type="capsule" fromto="0 0 0 0 0 {}" size="0.02"/>"#,
                    -link.length
                ),
            );
            parent_length = Some(link.length);
        }
        line(
            5,
            &format!(r#"<body name="{leg}_foot" pos="0 0 {}">"#, -calf.length),
        );
        line(
            6,
            &format!(r#"<joint name="{leg}_ankle" type="hinge" axis="0 1 0"/>"#),
        );
        line(
            6,
            &inertial(
                foot.com_forward,
                -foot.com_below_ankle,
                foot.mass,
                foot.inertia,
            ),
        );
        line(
            6,
            &format!(
                r#"<geom name="{leg}_sole" type="box" pos="{} 0 {}" size="{} {SOLE_HALF_WIDTH} {}" contype="1"/>"#,
                (foot.toe - foot.heel) / 2.0,
                -foot.ankle_height / 2.0,
                (foot.toe + foot.heel) / 2.0,
                foot.ankle_height / 2.0,
            ),
        );
        for (end, x) in [("heel", -foot.heel), ("toe", foot.toe)] {
            line(
                6,
                &format!(
                    r#"<site name="{leg}_{end}" type="box" pos="{x} 0 {}" size="{TOUCH_HALF_SIZE} {} {TOUCH_HALF_SIZE}"/>"#,
                    -foot.ankle_height,
                    SOLE_HALF_WIDTH + TOUCH_HALF_SIZE,
                ),
            );
        }
        line(5, "</body>");
        line(4, "</body>");
        line(3, "</body>");
    }
    line(2, "</body>");
    line(1, "</worldbody>");
    line(1, "<actuator>");
    for joint in &JOINTS[3..] {
        line(2, &format!(r#"<motor name="{joint}" joint="{joint}"/>"#));
    }
    line(1, "</actuator>");
    line(1, "<sensor>");
    for site in TOUCH_SENSORS {
        line(2, &format!(r#"<touch name="{site}" site="{site}"/>"#));
    }
    line(1, "</sensor>");
    line(0, "</mujoco>");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn attribute<'a>(text: &'a str, element: &str, name: &str, attribute: &str) -> &'a str {
        let start = text
            .find(&format!(r#"<{element} name="{name}""#))
            .unwrap_or_else(|| panic!("no {element} {name}"));
        let rest = &text[start..];
        let rest = &rest[..rest.find('>').unwrap()];
        let key = format!(r#" {attribute}=""#);
        let at = rest
            .find(&key)
            .unwrap_or_else(|| panic!("{name} has no {attribute}"));
        let value = &rest[at + key.len()..];
        &value[..value.find('"').unwrap()]
    }

    #[test]
    fn the_sole_spans_the_heel_to_the_toe_and_the_masses_are_the_models() {
        let p = BipedParameters::amber3_flat_foot();
        let text = to_mjcf(&p, "amber", 0.8);
        // The foot's sole: its box spans the heel to the toe, its underside at the sole.
        let pos: Vec<f64> = attribute(&text, "geom", "left_sole", "pos")
            .split(' ')
            .map(|v| v.parse().unwrap())
            .collect();
        let size: Vec<f64> = attribute(&text, "geom", "left_sole", "size")
            .split(' ')
            .map(|v| v.parse().unwrap())
            .collect();
        // The box's centre and half-sizes are halves of sums: exact to round-off only.
        let close = |a: f64, b: f64| assert!((a - b).abs() < 1e-15, "{a} vs {b}");
        close(pos[0] - size[0], -p.foot.heel);
        close(pos[0] + size[0], p.foot.toe);
        close(pos[2] - size[2], -p.foot.ankle_height);
        let calf_pos = attribute(&text, "body", "right_calf", "pos");
        assert_eq!(calf_pos, format!("0 0 {}", -p.thigh.length));
        // Every mass: four leg links, two feet, the torso.
        let masses: f64 = text
            .match_indices(r#"mass=""#)
            .map(|(at, key)| {
                let v = &text[at + key.len()..];
                v[..v.find('"').unwrap()].parse::<f64>().unwrap()
            })
            .sum();
        assert!((masses - p.total_mass()).abs() < 1e-12, "{masses}");
    }

    #[test]
    fn the_joints_actuators_and_sensors_are_in_the_documented_order() {
        let text = to_mjcf(&BipedParameters::amber3_flat_foot(), "amber", 0.8);
        let order = |prefix: &str, names: &[&str]| {
            let at: Vec<usize> = names
                .iter()
                .map(|n| text.find(&format!(r#"<{prefix} name="{n}""#)).unwrap())
                .collect();
            assert!(at.windows(2).all(|w| w[0] < w[1]), "{prefix}: {at:?}");
        };
        order("joint", &JOINTS);
        order("motor", &JOINTS[3..]);
        order("touch", &TOUCH_SENSORS);
        let motors = controller::robot::Motor::ALL.map(controller::robot::Motor::name);
        assert_eq!(
            motors,
            JOINTS[3..],
            "the actuators are the motors, in their order"
        );
        assert!(text.contains(r#"friction="0.8 "#));
        assert!(text.contains(r#"gravity="0 0 -9.81""#));
    }
}
