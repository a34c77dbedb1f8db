//! `host-sim mujoco-figures`: the MuJoCo walk's figures from a run directory as
//! mujoco/walk.py writes it (here a small one built by the test), and a walk.csv that is not
//! walk.py's is a usage error naming what is wrong, with nothing written.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// walk.csv's header, as mujoco/walk.py writes it.
const HEADER: &str = "t_s,step,stance,loop_status,tick_status,supervisor,touchdown,tau_s,qpos_x_hip,qpos_z_hip,qpos_pitch,qpos_left_hip,qpos_left_knee,qpos_left_ankle,qpos_right_hip,qpos_right_knee,qpos_right_ankle,qvel_x_hip,qvel_z_hip,qvel_pitch,qvel_left_hip,qvel_left_knee,qvel_left_ankle,qvel_right_hip,qvel_right_knee,qvel_right_ankle,torque_left_hip,torque_left_knee,torque_left_ankle,torque_right_hip,torque_right_knee,torque_right_ankle,counts_left_hip,counts_left_knee,counts_left_ankle,counts_right_hip,counts_right_knee,counts_right_ankle,load_left_heel_n,load_left_toe_n,load_right_heel_n,load_right_toe_n,stance_fx_n,stance_fz_n,stance_cop_m,swing_fz_n,stance_ankle_x_m,stance_foot_angle_rad,swing_sole_z_m,qp_fx_n,qp_fz_n,qp_my_nm,rate_estimated_left_hip,rate_estimated_left_knee,rate_estimated_left_ankle,rate_estimated_right_hip,rate_estimated_right_knee,rate_estimated_right_ankle,rate_true_left_hip,rate_true_left_knee,rate_true_left_ankle,rate_true_right_hip,rate_true_right_knee,rate_true_right_ankle";

const FIGURES: [&str; 4] = [
    "mujoco_joints.svg",
    "mujoco_torques.svg",
    "mujoco_contact.svg",
    "mujoco_steps.svg",
];

fn host_sim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_host-sim"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn fresh_dir(name: &str) -> PathBuf {
    let path = std::env::temp_dir().join(format!(
        "host-sim-mujoco-figures-{}-{name}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&path);
    std::fs::create_dir_all(&path).unwrap();
    path
}

/// A run of `rows` frames at 1 ms, every column a smooth function of time (the first
/// frame's centre of pressure NaN, as walk.py writes a frame with no load), with the column
/// `drop` left out of the header and the rows.
fn write_run(dir: &Path, rows: usize, drop: Option<&str>) {
    let names: Vec<&str> = HEADER.split(',').collect();
    let keep: Vec<usize> = (0..names.len())
        .filter(|&i| Some(names[i]) != drop)
        .collect();
    let mut csv = keep.iter().map(|&i| names[i]).collect::<Vec<_>>().join(",");
    csv.push('\n');
    for k in 0..rows {
        let t = k as f64 * 1e-3;
        let fields: Vec<String> = keep
            .iter()
            .map(|&i| match names[i] {
                "t_s" => format!("{t:?}"),
                "step" => (k * 3 / rows).to_string(),
                // Steps 0 and 2 on the left leg, step 1 on the right.
                "stance" => if k * 3 / rows == 1 { "right" } else { "left" }.into(),
                "loop_status" | "supervisor" => "walking".into(),
                "tick_status" => "solved".into(),
                "touchdown" => String::new(),
                "stance_cop_m" if k == 0 => "nan".into(),
                name if name.starts_with("counts_") => (i * 10).to_string(),
                _ => format!("{:?}", (i as f64 + 1.0) * (t * (1.0 + i as f64)).sin()),
            })
            .collect();
        csv.push_str(&fields.join(","));
        csv.push('\n');
    }
    std::fs::write(dir.join("walk.csv"), csv).unwrap();
    let summary = r#"{"schema": 1, "plant": "mujoco", "mujoco_version": "3.3.7",
        "steps_requested": 3, "steps_completed": 2, "options": {"solref": [0.002, 1.0]},
        "steps": [
          {"step": 0, "double_support_s": 0.0005, "stance_foot_slip_m": 3.7e-5, "min_swing_clearance_m": 0.0064},
          {"step": 1, "double_support_s": null, "stance_foot_slip_m": 6.3e-5, "min_swing_clearance_m": 0.0054}
        ]}"#;
    std::fs::write(dir.join("summary.json"), summary).unwrap();
}

#[test]
fn a_run_directory_gets_its_four_figures_beside_its_files() {
    let dir = fresh_dir("ok");
    write_run(&dir, 300, None);
    let csv = std::fs::read(dir.join("walk.csv")).unwrap();
    let run = dir.to_string_lossy().into_owned();
    let output = host_sim(&["mujoco-figures", "--run", &run]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(0), "{stderr}");
    for name in FIGURES {
        let svg = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(svg.starts_with("<svg"), "{name}");
        assert!(
            svg.contains("MuJoCo 3.3.7, solref 0.002 1, 2 of 3 steps"),
            "{name}"
        );
        // Curves drawn, not empty axes.
        assert!(svg.matches("<polyline").count() >= 3, "{name}");
        assert!(!svg.contains("(no data)"), "{name}");
    }
    // The per-step panels are points: two clearances, two slips and one double support
    // (step 1's is null: not drawn), and each panel's legend sample.
    let steps = std::fs::read_to_string(dir.join("mujoco_steps.svg")).unwrap();
    assert_eq!(steps.matches("<circle").count(), 2 + 2 + 1 + 3);
    assert_eq!(std::fs::read(dir.join("walk.csv")).unwrap(), csv);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_walk_csv_without_a_column_is_a_usage_error_naming_it() {
    let dir = fresh_dir("missing");
    write_run(&dir, 20, Some("stance_cop_m"));
    let run = dir.to_string_lossy().into_owned();
    let output = host_sim(&["mujoco-figures", "--run", &run]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("no column \"stance_cop_m\""), "{stderr}");
    assert!(stderr.contains("walk.csv"), "{stderr}");
    for name in FIGURES {
        assert!(!dir.join(name).exists(), "{name} written");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_field_that_is_not_a_number_and_a_missing_run_are_usage_errors() {
    let dir = fresh_dir("bad-number");
    write_run(&dir, 20, None);
    let csv = std::fs::read_to_string(dir.join("walk.csv")).unwrap();
    let broken: Vec<String> = csv
        .lines()
        .enumerate()
        .map(|(n, line)| {
            if n == 5 {
                // The hip's height (the 10th field) on line 6.
                let mut fields: Vec<&str> = line.split(',').collect();
                fields[9] = "high";
                fields.join(",")
            } else {
                line.to_owned()
            }
        })
        .collect();
    std::fs::write(dir.join("walk.csv"), broken.join("\n")).unwrap();
    let run = dir.to_string_lossy().into_owned();
    let output = host_sim(&["mujoco-figures", "--run", &run]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("line 6, column \"qpos_z_hip\": \"high\" is not a number"),
        "{stderr}"
    );
    let missing = dir.join("no-such-run").to_string_lossy().into_owned();
    let output = host_sim(&["mujoco-figures", "--run", &missing]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("walk.csv"), "{stderr}");
    let _ = std::fs::remove_dir_all(&dir);
}
