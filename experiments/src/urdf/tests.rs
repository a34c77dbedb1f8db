//! The URDF reader and writer against the model: round trips, and every refusal naming its
//! link and attribute.

use super::*;
use controller::biped::{BipedModel, Coordinates, Kinematics};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Every parameter, named.
fn fields(p: &BipedParameters) -> [(&'static str, f64); 16] {
    [
        ("foot.mass", p.foot.mass),
        ("foot.toe", p.foot.toe),
        ("foot.heel", p.foot.heel),
        ("foot.ankle_height", p.foot.ankle_height),
        ("foot.com_forward", p.foot.com_forward),
        ("foot.com_below_ankle", p.foot.com_below_ankle),
        ("foot.inertia", p.foot.inertia),
        ("calf.mass", p.calf.mass),
        ("calf.length", p.calf.length),
        ("calf.com_from_lower_joint", p.calf.com_from_lower_joint),
        ("calf.inertia", p.calf.inertia),
        ("thigh.mass", p.thigh.mass),
        ("thigh.length", p.thigh.length),
        ("thigh.com_from_lower_joint", p.thigh.com_from_lower_joint),
        ("thigh.inertia", p.thigh.inertia),
        ("torso.mass", p.torso.mass),
    ]
}

/// The thesis geometry's model, as `configs/thesis_geometry.toml` gives it.
fn thesis_geometry() -> BipedParameters {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/thesis_geometry.toml");
    crate::config::Config::load(&path, &crate::config::Config::default())
        .unwrap()
        .biped_parameters()
}

fn read(text: &str) -> Result<UrdfRobot, UrdfError> {
    from_urdf(text, 9.81)
}

fn refusal(text: &str) -> String {
    let e = read(text).unwrap_err().to_string();
    println!("{e}");
    e
}

#[test]
fn export_then_import_gives_every_parameter_and_the_name_back_bit_for_bit() {
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let mut models = vec![
        ("amber3_flat_foot", BipedParameters::amber3_flat_foot()),
        ("thesis-geometry", thesis_geometry()),
    ];
    // Values with every digit used: each parameter scaled by a random factor.
    for k in 0..50 {
        let mut p = BipedParameters::amber3_flat_foot();
        let mut scale = |v: &mut f64| *v *= rng.random_range(0.5..2.0);
        for v in [
            &mut p.foot.mass,
            &mut p.foot.toe,
            &mut p.foot.heel,
            &mut p.foot.ankle_height,
            &mut p.foot.com_forward,
            &mut p.foot.com_below_ankle,
            &mut p.foot.inertia,
            &mut p.calf.mass,
            &mut p.calf.length,
            &mut p.calf.com_from_lower_joint,
            &mut p.calf.inertia,
            &mut p.thigh.mass,
            &mut p.thigh.length,
            &mut p.thigh.com_from_lower_joint,
            &mut p.thigh.inertia,
            &mut p.torso.mass,
            &mut p.torso.com_above_hip,
            &mut p.torso.inertia,
        ] {
            scale(v);
        }
        models.push((if k % 2 == 0 { "random" } else { "a&b <\"c\">" }, p));
    }
    for (name, p) in models {
        let text = to_urdf(&p, name);
        let back = read(&text).unwrap();
        assert_eq!(back.name, name);
        for ((field, a), (_, b)) in fields(&p).into_iter().zip(fields(&back.parameters)) {
            assert_eq!(a.to_bits(), b.to_bits(), "{name} {field}: {a} -> {b}");
        }
        for (a, b) in [
            (p.torso.com_above_hip, back.parameters.torso.com_above_hip),
            (p.torso.inertia, back.parameters.torso.inertia),
            (p.gravity, back.parameters.gravity),
        ] {
            assert_eq!(a.to_bits(), b.to_bits(), "{name}: {a} -> {b}");
        }
        assert_eq!(back.parameters, p);
        // And the file written again is the same file.
        assert_eq!(to_urdf(&back.parameters, &back.name), text);
    }
}

#[test]
fn exported_and_reimported_the_model_has_the_same_dynamics() {
    let p = BipedParameters::amber3_flat_foot();
    let text = to_urdf(&p, "amber3_flat_foot");
    let back = read(&text).unwrap().parameters;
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
                * Isometry3::from_parts(Translation3::new(ox, oy, oz), UnitQuaternion::identity())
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
        // And the swing foot's heel and toe, the back and front bottom corners of its
        // sole boxes.
        let foot = robot.links.iter().find(|l| l.name == "swing_foot").unwrap();
        let corner = |name: &str, front: f64| {
            let c = foot
                .collision
                .iter()
                .find(|c| c.name.as_deref() == Some(name))
                .unwrap();
            let Geometry::Box { size } = c.geometry else {
                panic!()
            };
            let [cx, _, cz] = c.origin.xyz.0;
            frame
                * controller::nalgebra::Point3::new(
                    cx + front * size.0[0] / 2.0,
                    0.0,
                    cz - size.0[2] / 2.0,
                )
        };
        for (point, model_point) in [
            (corner("swing_foot_sole_toe", 1.0), s.swing_foot.toe),
            (corner("swing_foot_sole_heel", -1.0), s.swing_foot.heel),
        ] {
            assert!(
                (point.x - model_point.x).abs() < 1e-12 && (point.z - model_point.y).abs() < 1e-12
            );
        }
    }
}

/// The exported file with `link`'s `<inertial>` element replaced by `inertial`.
fn with_inertial(text: &str, link: &str, inertial: &str) -> String {
    let start = text.find(&format!("<link name=\"{link}\">")).unwrap();
    let open = start + text[start..].find("<inertial>").unwrap();
    let close = open + text[open..].find("</inertial>").unwrap() + "</inertial>".len();
    format!("{}{inertial}{}", &text[..open], &text[close..])
}

fn inertial(xyz: &str, rpy: &str, mass: &str, tensor: [&str; 6]) -> String {
    let [ixx, ixy, ixz, iyy, iyz, izz] = tensor;
    format!(
        "<inertial><origin xyz=\"{xyz}\" rpy=\"{rpy}\"/><mass value=\"{mass}\"/>\
         <inertia ixx=\"{ixx}\" ixy=\"{ixy}\" ixz=\"{ixz}\" iyy=\"{iyy}\" iyz=\"{iyz}\" izz=\"{izz}\"/></inertial>"
    )
}

/// `text` with the first `from` at or after `<link name="link">` replaced by `to`.
fn in_link(text: &str, link: &str, from: &str, to: &str) -> String {
    let start = text.find(&format!("<link name=\"{link}\">")).unwrap();
    assert!(text[start..].contains(from), "{from} in {link}");
    format!("{}{}", &text[..start], text[start..].replacen(from, to, 1))
}

/// The line on which `needle` first appears in `text`.
fn line_of(text: &str, needle: &str) -> usize {
    text[..text.find(needle).unwrap()].matches('\n').count() + 1
}

#[test]
fn a_centre_of_mass_off_a_link_s_axis_is_refused_naming_link_and_attribute() {
    let p = BipedParameters::amber3_flat_foot();
    let text = to_urdf(&p, "x");
    let tensor = ["0.0284252", "0", "0", "0.0284252", "0", "0.0284252"];
    let calf = with_inertial(
        &text,
        "stance_calf",
        &inertial("0.01 0 0.21968", "0 0 0", "3.86506", tensor),
    );
    let e = refusal(&calf);
    let line = line_of(&calf, "<origin xyz=\"0.01 0 0.21968\"");
    assert!(
        e.starts_with(&format!(
            "line {line}: link `stance_calf`: inertial/origin@xyz x = 0.01:"
        )) && e.contains("no parameter for an offset"),
        "{e}"
    );
    let torso = with_inertial(
        &text,
        "torso",
        &inertial(
            "-0.002 0 0.2511",
            "0 0 0",
            "10.41876",
            ["0.1475426", "0", "0", "0.1475426", "0", "0.1475426"],
        ),
    );
    let e = refusal(&torso);
    assert!(
        e.contains("link `torso`: inertial/origin@xyz x = -0.002") && e.contains("torso"),
        "{e}"
    );
    // Out of the sagittal plane, and a lateral axis that is not a principal one.
    let sideways = with_inertial(
        &text,
        "swing_thigh",
        &inertial("0 0.03 -0.18672", "0 0 0", "3.86506", tensor),
    );
    let e = refusal(&sideways);
    assert!(
        e.contains("link `swing_thigh`: inertial/origin@xyz y = 0.03"),
        "{e}"
    );
    let tilted = with_inertial(
        &text,
        "stance_thigh",
        &inertial(
            "0 0 0.21968",
            "0 0 0",
            "3.86506",
            ["0.0284252", "0.001", "0", "0.0284252", "0", "0.0284252"],
        ),
    );
    let e = refusal(&tilted);
    assert!(
        e.contains("link `stance_thigh`: inertial/inertia@ixy = 0.001")
            && e.contains("principal axis"),
        "{e}"
    );
}

#[test]
fn the_inertial_frame_s_rotation_is_read_into_the_model() {
    // Turned by a quarter turn about x, the inertial frame's z axis is the link's −y:
    // the model's inertia (about y) is the file's izz, for both calves.
    let p = BipedParameters::amber3_flat_foot();
    let mut text = to_urdf(&p, "x");
    for (link, z) in [("stance_calf", "0.21968"), ("swing_calf", "-0.18672")] {
        text = with_inertial(
            &text,
            link,
            &inertial(
                &format!("0 0 {z}"),
                "1.5707963267948966 0 0",
                "3.86506",
                ["0.05", "0", "0", "0.04", "0", "0.03"],
            ),
        );
    }
    let back = read(&text).unwrap().parameters;
    assert!(
        (back.calf.inertia - 0.03).abs() < 1e-15,
        "{}",
        back.calf.inertia
    );
    assert_eq!(back.thigh, p.thigh);
}

#[test]
fn legs_that_differ_are_refused_naming_the_pair_and_the_attribute() {
    let p = BipedParameters::amber3_flat_foot();
    let text = to_urdf(&p, "x");
    // The first link with the legs' mass is the stance calf.
    let uneven = text.replacen(&format!("\"{}\"", p.calf.mass), "\"4.5\"", 1);
    let e = refusal(&uneven);
    assert!(
        e.contains("legs must be identical")
            && e.contains(
                "`stance_calf` and `swing_calf`, inertial/mass@value: 4.5 against 3.86506"
            ),
        "{e}"
    );
    // A value that does not act in the plane still has to be the same on both legs.
    let swing = with_inertial(
        &text,
        "swing_thigh",
        &inertial(
            "0 0 -0.18672",
            "0 0 0",
            "3.86506",
            ["0.03", "0", "0", "0.0284252", "0", "0.0284252"],
        ),
    );
    let e = refusal(&swing);
    assert!(
        e.contains(
            "`stance_thigh` and `swing_thigh`, inertial/inertia@ixx: 0.0284252 against 0.03"
        ),
        "{e}"
    );
    // A foot's sole.
    let longer = in_link(
        &text,
        "swing_foot",
        &format!("\"{} ", p.foot.toe),
        "\"0.16 ",
    );
    let e = refusal(&longer);
    assert!(
        e.contains("`stance_foot` and `swing_foot`, toe: 0.1524 against"),
        "{e}"
    );
}

#[test]
fn nan_and_negative_values_are_refused_naming_the_link_and_the_attribute() {
    let p = BipedParameters::amber3_flat_foot();
    let text = to_urdf(&p, "x");
    let mass = format!("<mass value=\"{}\"/>", p.calf.mass);
    let nan = in_link(&text, "stance_calf", &mass, "<mass value=\"NaN\"/>");
    let nan = in_link(&nan, "swing_calf", &mass, "<mass value=\"NaN\"/>");
    let e = refusal(&nan);
    let line = line_of(&nan, "<mass value=\"NaN\"/>");
    assert_eq!(
        e,
        format!(
            "line {line}: link `stance_calf`: inertial/mass@value = NaN: NaN is not a valid value"
        )
    );
    let negative = text.replacen(&mass, "<mass value=\"-3.86506\"/>", 1);
    let e = refusal(&negative);
    let line = line_of(&negative, "<mass value=\"-3.86506\"/>");
    assert_eq!(
        e,
        format!(
            "line {line}: link `stance_calf`: inertial/mass@value = -3.86506: a mass must be positive"
        )
    );
    let inertia = text.replacen(&format!("iyy=\"{}\"", p.torso.inertia), "iyy=\"-0.1\"", 1);
    let e = refusal(&inertia);
    assert!(e.contains("link `torso`: inertial/inertia@iyy = -0.1: the moment of inertia about the lateral axis must be positive"), "{e}");
    // A NaN in a joint's axis used to pass every comparison.
    let axis = text.replacen("<axis xyz=\"0 -1 0\"/>", "<axis xyz=\"0 NaN 0\"/>", 1);
    let e = refusal(&axis);
    assert!(
        e.contains("joint `stance_ankle`") && e.contains("axis (0, NaN, 0)"),
        "{e}"
    );
    let short = text.replacen(
        &format!("<origin xyz=\"0 0 {}\" rpy=\"0 0 0\"/>", p.calf.length),
        "<origin xyz=\"0 0 -0.4064\" rpy=\"0 0 0\"/>",
        1,
    );
    let e = refusal(&short);
    assert!(
        e.contains(
            "joint `stance_knee`: origin@xyz z = -0.4064: the calf's length must be positive"
        ),
        "{e}"
    );
}

#[test]
fn a_joint_naming_a_missing_link_says_which() {
    let text = to_urdf(&BipedParameters::amber3_flat_foot(), "x");
    let ghost = text.replacen(
        "<child link=\"stance_calf\"/>",
        "<child link=\"ghost\"/>",
        1,
    );
    let e = refusal(&ghost);
    let line = line_of(&ghost, "<child link=\"ghost\"/>");
    assert_eq!(
        e,
        format!(
            "does not match the 7-link planar biped: line {line}: joint `stance_ankle`: child link `ghost` does not exist"
        )
    );
}

#[test]
fn a_truncated_file_is_an_unexpected_end_of_file() {
    let text = to_urdf(&BipedParameters::amber3_flat_foot(), "x");
    // Cut inside the first joint: the joint, and the robot, are left open.
    let cut = &text[..text.find("<parent link=\"stance_foot\"/>").unwrap()];
    let e = refusal(cut);
    assert_eq!(
        e,
        format!(
            "not a readable URDF: unexpected end of file at line {}: `<joint>` opened at line {} is not closed (is the file truncated?)",
            cut.lines().count(),
            line_of(cut, "<joint name=\"stance_ankle\"")
        )
    );
    // Cut anywhere, it is the end of the file.
    for len in (1..text.len() - 2).step_by(97) {
        if let Some(cut) = text.get(..len) {
            let e = refusal(cut);
            assert!(e.contains("unexpected end of file at line"), "{len}: {e}");
        }
    }
    let e = refusal("<robot name=\"r\">\n  <link name=\"a\">\n</robot>");
    assert_eq!(
        e,
        "not a readable URDF: line 3: the closing tag `</robot>` does not match `<link>` opened at line 2"
    );
    let e = refusal("<robot name=\"r\">\n<link name=a/></robot>");
    assert!(e.starts_with("not a readable URDF: line 2, column "), "{e}");
    assert!(refusal("").contains("empty"));
}

#[test]
fn a_rotated_or_stepped_sole_is_refused() {
    let text = to_urdf(&BipedParameters::amber3_flat_foot(), "x");
    let start = text
        .find("<collision name=\"stance_foot_sole_toe\">")
        .unwrap();
    let rotated = format!(
        "{}{}",
        &text[..start],
        text[start..].replacen("rpy=\"0 0 0\"", "rpy=\"0 0.1 0\"", 1)
    );
    let e = refusal(&rotated);
    assert!(
        e.contains(
            "link `stance_foot`: collision/origin@rpy = 0.1: a sole box must not be rotated"
        ),
        "{e}"
    );
    let stepped = format!(
        "{}{}",
        &text[..start],
        text[start..].replacen("-0.0254\"", "-0.02\"", 1)
    );
    let e = refusal(&stepped);
    assert!(
        e.contains("link `stance_foot`") && e.contains("the sole is flat"),
        "{e}"
    );
}

#[test]
fn a_file_that_does_not_fit_says_what() {
    let p = BipedParameters::amber3_flat_foot();
    let text = to_urdf(&p, "x");
    let tilted = text.replacen("0 -1 0", "1 0 0", 1);
    let e = refusal(&tilted);
    assert!(e.contains("stance_ankle") && e.contains("axis"), "{e}");
    let e = refusal("<robot name=\"r\"><link name=\"a\"/></robot>");
    assert!(e.contains("1 links, expected 7"), "{e}");
}
