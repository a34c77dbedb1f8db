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
    rejected(
        &["qp-check", "--problems", "0"],
        &["--problems", "1..=1000000"],
    );
    rejected(&["example", "--no-such-option"], &["--no-such-option"]);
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
