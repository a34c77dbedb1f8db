//! The `host-sim` binary as a user meets it: every bad value is a usage error (exit code 2)
//! that names the option and its allowed range, and leaves nothing on disk; a good run
//! records the parameters that made it in every file it writes.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn host_sim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_host-sim"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// A path under the system's temporary directory that does not exist yet.
fn fresh_dir(name: &str) -> PathBuf {
    let path = std::env::temp_dir().join(format!("host-sim-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&path);
    path
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Runs `args` with `--out` set to a fresh directory and checks: exit code 2, every piece
/// of `expected` in the message, and no directory created.
fn rejected(args: &[&str], expected: &[&str]) {
    let out = fresh_dir(&args.join("_").replace(['-', '.', ' '], ""));
    let out_arg = out.to_string_lossy().into_owned();
    let mut full: Vec<&str> = args.to_vec();
    if args.first() == Some(&"example") {
        full.extend(["--out", &out_arg]);
    }
    let output = host_sim(&full);
    let message = stderr(&output);
    assert_eq!(output.status.code(), Some(2), "{args:?}: {message}");
    for piece in expected {
        assert!(
            message.contains(piece),
            "{args:?}: {piece:?} not in {message}"
        );
    }
    assert!(!out.exists(), "{args:?} created {}", out.display());
}

#[test]
fn bad_values_are_usage_errors_that_name_the_option_and_its_range() {
    rejected(
        &["example", "--duration", "inf"],
        &["--duration", "(0, 3600] s"],
    );
    rejected(
        &["example", "--duration", "1e9"],
        &["--duration", "(0, 3600] s"],
    );
    rejected(
        &["example", "--duration", "-1"],
        &["--duration", "(0, 3600] s"],
    );
    rejected(
        &["example", "--rate", "1e12"],
        &["--rate", "(0, 100000] Hz"],
    );
    rejected(&["example", "--rate", "NaN"], &["--rate", "(0, 100000] Hz"]);
    rejected(
        &["example", "--duration", "3600", "--rate", "100000"],
        &["--duration 3600 at --rate 100000", "2e7 control ticks"],
    );
    rejected(&["example", "--gamma", "0"], &["--gamma", "(0, 1000000]"]);
    rejected(&["example", "--gamma", "ten"], &["--gamma", "(0, 1000000]"]);
    rejected(&["example", "--no-such-option"], &["--no-such-option"]);
    let fit_out = fresh_dir("fit_gait_speed").join("x.toml");
    let fit_out = fit_out.to_string_lossy().into_owned();
    for bad in ["0.01", "0.6", "-0.1", "NaN", "fast"] {
        rejected(
            &["fit-gait", "--out", &fit_out, "--speed", bad],
            &["--speed", "[0.05, 0.5] m/s"],
        );
    }
    assert!(
        !Path::new(&fit_out).exists(),
        "a rejected fit wrote {fit_out}"
    );
}

#[test]
fn an_existing_file_is_not_an_output_directory_and_stays_untouched() {
    let dir = fresh_dir("file-as-out");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("README.md");
    std::fs::write(&file, "keep me").unwrap();
    let output = host_sim(&["example", "--out", file.to_str().unwrap()]);
    let message = stderr(&output);
    assert_eq!(output.status.code(), Some(2), "{message}");
    assert!(message.contains("--out") && message.contains("exists and is not a directory"));
    assert!(message.contains("README.md"), "{message}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep me");
    std::fs::remove_dir_all(&dir).unwrap();
}

fn read(dir: &Path, name: &str) -> String {
    std::fs::read_to_string(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn outputs_record_their_parameters_and_say_what_was_not_checked() {
    let dir = fresh_dir("gamma10");
    let output = host_sim(&[
        "example",
        "--out",
        dir.to_str().unwrap(),
        "--duration",
        "0.2",
        "--gamma",
        "10",
        "--no-clarabel",
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let summary = read(&dir, "example_summary.txt");
    assert!(summary.contains("gamma_lower = 10"), "{summary}");
    assert!(summary.contains("duration_s = 0.2"), "{summary}");
    assert!(summary.contains("not checked (--no-clarabel)"), "{summary}");
    assert!(!summary.contains("NaN"), "{summary}");
    let csv = read(&dir, "example.csv");
    assert!(csv.starts_with("# mode = CLF-CBF-QP\n"), "{}", &csv[..80]);
    assert!(csv.contains("# gamma_upper = 10\n"));
    assert!(read(&dir, "example_outputs.svg").contains("γ = 10"));
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(!stdout.contains("NaN"), "{stdout}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Writes `text` to a fresh file and returns its path.
fn config_file(name: &str, text: &str) -> PathBuf {
    let path = fresh_dir(name).with_extension("toml");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_configuration_file_that_changes_one_value_walks_with_it_and_keeps_the_rest() {
    let file = config_file("one-value", "[clf]\nepsilon = 0.05\n");
    let dir = fresh_dir("one-value-walk");
    let output = host_sim(&[
        "walk",
        "--config",
        file.to_str().unwrap(),
        "--steps",
        "2",
        "--no-clarabel",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let summary: serde_json::Value = serde_json::from_str(&read(&dir, "summary.json")).unwrap();
    let parameters = &summary["parameters"];
    assert_eq!(parameters["clf"]["epsilon"], 0.05);
    // Everything else is the compiled default (the refit gait).
    let default = controller::walking::WalkingParameters::default();
    assert_eq!(parameters["gait"]["v_hip"], default.gait.v_hip);
    assert_eq!(
        parameters["controller"]["cop_margin"],
        default.contact.cop_margin
    );
    assert_eq!(summary["steps_completed"], 2, "{summary}");
    // The one value changed is one row of changed_from_thesis, named with its file.
    let rows = summary["changed_from_thesis"].as_array().unwrap();
    let epsilon: Vec<_> = rows.iter().filter(|r| r["name"] == "clf.epsilon").collect();
    assert_eq!(epsilon.len(), 1, "{rows:?}");
    assert_eq!(epsilon[0]["thesis"], "not given");
    assert!(
        epsilon[0]["source"].as_str().unwrap().contains("one-value"),
        "{:?}",
        epsilon[0]
    );
    std::fs::remove_dir_all(&dir).unwrap();
    std::fs::remove_file(&file).unwrap();
}

/// A walk's summary.json, passed back as `--config`, walks the same walk: its `parameters`
/// block is the configuration's own schema.
#[test]
fn a_summary_passed_back_as_the_configuration_walks_the_same_walk() {
    let first = fresh_dir("round-trip-first");
    let second = fresh_dir("round-trip-second");
    let walk = |config: Option<&Path>, out: &Path| {
        let mut args = vec!["walk", "--no-clarabel", "--out", out.to_str().unwrap()];
        let config = config.map(|c| c.to_str().unwrap().to_owned());
        if let Some(c) = &config {
            args.extend(["--config", c.as_str()]);
        }
        let file = config_file(
            "round-trip-change",
            "[simulation]\nsteps = 3\n[clf]\nepsilon = 0.04\n",
        );
        let file = file.to_str().unwrap().to_owned();
        if config.is_none() {
            args.extend(["--gait", file.as_str()]);
        }
        let output = host_sim(&args);
        assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    };
    walk(None, &first);
    walk(Some(&first.join("summary.json")), &second);
    assert_eq!(read(&first, "walk.csv"), read(&second, "walk.csv"));
    let summary = |dir: &Path| -> serde_json::Value {
        serde_json::from_str(&read(dir, "summary.json")).unwrap()
    };
    let (a, b) = (summary(&first), summary(&second));
    for field in [
        "parameters",
        "steps",
        "min_cbf_margin",
        "q0_rad",
        "duration_s",
    ] {
        assert_eq!(a[field], b[field], "{field}");
    }
    assert_eq!(b["parameters"]["simulation"]["steps"], 3);
    for dir in [&first, &second] {
        std::fs::remove_dir_all(dir).unwrap();
    }
}

#[test]
fn a_bad_configuration_file_is_a_usage_error_naming_the_field_and_its_line() {
    for (name, text, expected) in [
        (
            "unknown-key",
            "[gait]\nv_hip = 0.2\nspeed = 1\n",
            ["speed", "line 3"],
        ),
        (
            "negative-mass",
            "name = \"x\"\n[model]\ntorso_mass = -2\n",
            ["model.torso_mass", "line 3"],
        ),
        (
            "no-ground",
            "[boundaries]\n\na_u = 0.5\n",
            ["boundaries.a_u", "line 3"],
        ),
        (
            "long-delay",
            "[controller]\n\nactuation_delay = 0.5\n",
            ["controller.actuation_delay", "line 3"],
        ),
        (
            "wrong-type",
            "[clf]\nepsilon = \"small\"\n",
            ["epsilon", "line 2"],
        ),
    ] {
        let file = config_file(name, text);
        let dir = fresh_dir(&format!("{name}-walk"));
        let output = host_sim(&[
            "walk",
            "--config",
            file.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ]);
        let message = stderr(&output);
        assert_eq!(output.status.code(), Some(2), "{name}: {message}");
        for piece in expected {
            assert!(
                message.contains(piece),
                "{name}: {piece:?} not in {message}"
            );
        }
        assert!(!dir.exists(), "{name}: the run wrote {}", dir.display());
        std::fs::remove_file(&file).unwrap();
    }
    for shard in ["2/2", "1", "x/3"] {
        let output = host_sim(&["sweep", "--shard", shard, "--out", "/nonexistent/sweep"]);
        assert_eq!(output.status.code(), Some(2), "{shard}");
        assert!(
            stderr(&output).contains("i/n"),
            "{shard}: {}",
            stderr(&output)
        );
    }
    let missing = host_sim(&["walk", "--config", "/nonexistent/amber2.toml"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(stderr(&missing).contains("/nonexistent/amber2.toml"));
}

/// `hil` says what it needs before it needs it: the firmware ELF and the command that builds
/// it (in --help and, when the ELF is missing, in the error, with nothing written and no
/// QEMU started), and a configuration the firmware does not run is a usage error that names
/// the fields.
#[test]
fn hil_names_the_firmware_it_needs_and_refuses_a_configuration_it_does_not_run() {
    let help = host_sim(&["hil", "--help"]);
    let text = String::from_utf8_lossy(&help.stdout);
    assert!(help.status.success());
    assert!(
        text.contains("cd firmware && scripts/cargo build --release"),
        "{text}"
    );
    let out = fresh_dir("hil-missing-elf");
    let out_arg = out.to_string_lossy().into_owned();
    let missing = host_sim(&[
        "hil",
        "--elf",
        "/nonexistent/firmware",
        "--out",
        &out_arg,
        "--no-clarabel",
    ]);
    let message = stderr(&missing);
    assert_eq!(missing.status.code(), Some(1), "{message}");
    assert!(message.contains("/nonexistent/firmware"), "{message}");
    assert!(
        message.contains("cd firmware && scripts/cargo build --release"),
        "{message}"
    );
    assert!(!out.exists(), "a failed start wrote {}", out.display());
    let config = Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/thesis_retuned.toml");
    rejected(
        &["hil", "--config", &config.to_string_lossy()],
        &["compiled-in configuration", "barriers.gamma_vmax"],
    );
}

/// A sweep run to replay is named by its record key; anything else is a usage error that
/// says what a key looks like, and `--seed` means nothing without one.
#[test]
fn walk_sweep_run_takes_a_record_key() {
    rejected(
        &["walk", "--sweep-run", "push_4Ns|clf-cbf-qp"],
        &["--sweep-run", "condition|controller|bound|run"],
    );
    rejected(
        &["walk", "--sweep-run", "nominal|clf-qp|none|0", "--no-cbf"],
        &["--no-cbf"],
    );
    rejected(&["walk", "--seed", "3"], &["--sweep-run"]);
    let out = fresh_dir("sweep-run-replay");
    let output = host_sim(&[
        "walk",
        "--sweep-run",
        "delay_1_tick|clf-cbf-qp|none|0",
        "--steps",
        "2",
        "--no-clarabel",
        "--out",
        out.to_str().unwrap(),
    ]);
    // A fall is exit code 3, with every file written.
    assert_eq!(output.status.code(), Some(3), "{}", stderr(&output));
    assert!(
        stderr(&output).contains("did not walk"),
        "{}",
        stderr(&output)
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(
        summary["sweep_run"]["key"],
        "delay_1_tick|clf-cbf-qp|none|0"
    );
    // One tick of delay the controller is not told of: the first impact slips (README).
    assert_eq!(
        summary["failure"]["kind"], "slipping",
        "{}",
        summary["failure"]
    );
    let _ = std::fs::remove_dir_all(&out);
}

/// `model` needs something to do, and `model --query` answers each line, a bad one with an
/// error naming what is wrong and exit code 1.
#[test]
fn model_asks_for_an_export_or_queries_and_a_bad_query_says_what_is_wrong() {
    rejected(&["model"], &["--export-urdf", "--export-mjcf", "--query"]);
    let mut child = Command::new(env!("CARGO_BIN_EXE_host-sim"))
        .args(["model", "--query"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the binary runs");
    {
        use std::io::Write;
        let mut stdin = child.stdin.take().unwrap();
        stdin
            .write_all(
                b"{\"counts\": [0, 0, 0, 0, 0, 0.0015339807878856412]}\n{\"counts\": [0, 1]}\n",
            )
            .unwrap();
    }
    let output = child.wait_with_output().unwrap();
    let answers = String::from_utf8_lossy(&output.stdout);
    let lines: Vec<&str> = answers.lines().collect();
    assert_eq!(lines.len(), 2, "{answers}");
    // 2π/4096 rad is one count of the default 4096-count encoders.
    assert_eq!(lines[0], r#"{"counts":[0,0,0,0,0,1]}"#);
    assert!(
        lines[1].contains("counts: expected an array of 6 numbers"),
        "{answers}"
    );
    assert_eq!(output.status.code(), Some(1), "{}", stderr(&output));
}

/// The day's, the start's and the stop's options: a speed with no gait, a schedule beyond the
/// walk, no steps, a friction coefficient out of (0, 0.8], each refused by name, and nothing
/// written.
#[test]
fn the_days_bad_values_are_usage_errors() {
    rejected(
        &["day", "--speed-schedule", "0.11@0"],
        &["--speed-schedule", "0.11"],
    );
    rejected(&["day", "--steps", "0"], &["--steps", "1..=200"]);
    let gaits = concat!(env!("CARGO_MANIFEST_DIR"), "/../gaits");
    rejected(
        &[
            "day",
            "--speed-schedule",
            "0.10@0,0.12@60",
            "--steps",
            "20",
            "--speed-gaits",
            gaits,
        ],
        &["--speed-schedule", "step 60"],
    );
    rejected(
        &["stop", "--standing-friction", "0.9"],
        &["--standing-friction", "(0, 0.8]"],
    );
    rejected(
        &["start", "--standing-friction", "0"],
        &["--standing-friction", "(0, 0.8]"],
    );
    // The frame server's speed schedule, as the day's; its gaits and steps only with one.
    rejected(
        &["serve", "--speed-schedule", "0.11@0"],
        &["--speed-schedule", "0.11"],
    );
    rejected(
        &["serve", "--steps", "20"],
        &["--steps", "--speed-schedule"],
    );
}
