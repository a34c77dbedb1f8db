//! The defects a new user found by trying every command (the W and C items of the
//! newcomer review), each as the command that showed it, run through the binary.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn host_sim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_host-sim"))
        .args(args)
        .current_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join(".."))
        .output()
        .expect("the binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let path =
        std::env::temp_dir().join(format!("host-sim-newcomer-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&path);
    let _ = std::fs::remove_file(&path);
    path
}

fn text(output: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    )
}

fn arg(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// One nominal run of the CLF-QP, unbounded: the smallest sweep.
fn tiny_sweep(out: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "sweep",
        "--runs",
        "1",
        "--conditions",
        "nominal",
        "--controllers",
        "clf-qp",
        "--unbounded-only",
        "--out",
        arg(out),
    ];
    args.extend(extra);
    host_sim(&args)
}

/// W1: the atomic writer never replaces a device (or any file that is not regular).
#[cfg(unix)]
#[test]
fn w1_a_device_is_never_replaced() {
    use std::os::unix::fs::FileTypeExt;
    let output = host_sim(&["model", "--export-urdf", "/dev/full"]);
    assert_eq!(output.status.code(), Some(2), "{}", text(&output));
    assert!(
        text(&output).contains("not a regular file"),
        "{}",
        text(&output)
    );
    let kind = std::fs::metadata("/dev/full").unwrap().file_type();
    assert!(kind.is_char_device(), "/dev/full is still a device");
}

/// W2: a sweep does not resume records made with other settings.
#[test]
fn w2_a_sweep_refuses_another_sweeps_records() {
    let out = scratch("w2");
    assert_eq!(tiny_sweep(&out, &["--steps", "1"]).status.code(), Some(0));
    let before = std::fs::read(out.join("runs.jsonl")).unwrap();
    let output = tiny_sweep(&out, &["--steps", "2"]);
    assert_eq!(output.status.code(), Some(2), "{}", text(&output));
    assert!(
        text(&output).contains("steps (1 against 2)"),
        "{}",
        text(&output)
    );
    let output = tiny_sweep(&out, &["--steps", "1", "--seed", "2"]);
    assert!(
        text(&output).contains("seed (1 against 2)"),
        "{}",
        text(&output)
    );
    assert_eq!(std::fs::read(out.join("runs.jsonl")).unwrap(), before);
    std::fs::remove_dir_all(&out).unwrap();
}

/// W3: parts of different sweeps are not merged.
#[test]
fn w3_parts_of_different_sweeps_are_not_merged() {
    let (a, b, merged) = (scratch("w3a"), scratch("w3b"), scratch("w3m"));
    assert_eq!(tiny_sweep(&a, &["--steps", "1"]).status.code(), Some(0));
    assert_eq!(
        tiny_sweep(&b, &["--steps", "1", "--seed", "9"])
            .status
            .code(),
        Some(0)
    );
    let output = host_sim(&["sweep", "merge", "--out", arg(&merged), arg(&a), arg(&b)]);
    assert_eq!(output.status.code(), Some(2), "{}", text(&output));
    assert!(
        text(&output).contains("seed (1 against 9)"),
        "{}",
        text(&output)
    );
    assert!(!merged.exists(), "nothing written");
    for dir in [&a, &b] {
        std::fs::remove_dir_all(dir).unwrap();
    }
}

/// W4: two runs cannot write into one directory at once: the second is refused while the
/// first holds the directory's lock.
#[test]
fn w4_a_directory_in_use_is_refused() {
    let out = scratch("w4");
    std::fs::create_dir_all(&out).unwrap();
    let lock = std::fs::File::create(out.join(".host-sim.lock")).unwrap();
    lock.lock().unwrap();
    let output = host_sim(&["walk", "--steps", "1", "--no-clarabel", "--out", arg(&out)]);
    assert_eq!(output.status.code(), Some(1), "{}", text(&output));
    assert!(
        text(&output).contains("another host-sim run"),
        "{}",
        text(&output)
    );
    assert!(!out.join("summary.json").exists());
    drop(lock);
    std::fs::remove_dir_all(&out).unwrap();
}

/// W5: a run directory holds only that run's files: what an earlier run wrote and this one
/// did not is gone, a file no run wrote stays.
#[test]
fn w5_an_earlier_runs_files_do_not_stay_behind() {
    let out = scratch("w5");
    let walked = host_sim(&["walk", "--steps", "1", "--no-clarabel", "--out", arg(&out)]);
    assert_eq!(walked.status.code(), Some(0), "{}", text(&walked));
    assert!(out.join("walk_gait_tiles.svg").exists());
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let fell = host_sim(&[
        "walk",
        "--gait",
        "gaits/thesis.toml",
        "--steps",
        "1",
        "--no-clarabel",
        "--out",
        arg(&out),
    ]);
    assert_eq!(fell.status.code(), Some(3), "{}", text(&fell));
    assert!(
        !out.join("walk_gait_tiles.svg").exists(),
        "the refit's tiles stayed beside the thesis run"
    );
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "mine"
    );
    std::fs::remove_dir_all(&out).unwrap();
}

/// W6: a failed fit never replaces its target.
#[test]
fn w6_a_failed_fit_keeps_the_file_it_was_asked_to_write() {
    let keep = scratch("w6.toml");
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../gaits/refit.toml"),
        &keep,
    )
    .unwrap();
    let before = std::fs::read(&keep).unwrap();
    let output = host_sim(&[
        "fit-gait",
        "--out",
        arg(&keep),
        "--max-evals",
        "1",
        "--starts",
        "1",
        "--torque-path",
        "30",
    ]);
    assert_eq!(output.status.code(), Some(1), "{}", text(&output));
    assert_eq!(
        std::fs::read(&keep).unwrap(),
        before,
        "the good file is untouched"
    );
    let failed = PathBuf::from(format!("{}.failed", keep.display()));
    assert!(failed.exists(), "the failed fit is kept beside it");
    std::fs::remove_file(&keep).unwrap();
    std::fs::remove_file(&failed).unwrap();
}

/// W7: the model's source is recorded.
#[test]
fn w7_a_urdf_walk_names_its_urdf() {
    let urdf = scratch("w7.urdf");
    let out = scratch("w7");
    assert_eq!(
        host_sim(&["model", "--export-urdf", arg(&urdf)])
            .status
            .code(),
        Some(0)
    );
    let output = host_sim(&[
        "walk",
        "--urdf",
        arg(&urdf),
        "--steps",
        "1",
        "--no-clarabel",
        "--out",
        arg(&out),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["sources"]["urdf"], arg(&urdf));
    assert!(
        summary["sources"]["model"]
            .as_str()
            .unwrap()
            .contains(arg(&urdf))
    );
    std::fs::remove_dir_all(&out).unwrap();
    std::fs::remove_file(&urdf).unwrap();
}

/// W8: one row per parameter, the thesis's true value, the compiled-in refit as the source.
#[test]
fn w8_changed_from_thesis_has_one_true_row_per_parameter() {
    let out = scratch("w8");
    let output = host_sim(&["walk", "--steps", "1", "--no-clarabel", "--out", arg(&out)]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let rows = summary["changed_from_thesis"].as_array().unwrap();
    let mut names: Vec<&str> = rows.iter().map(|r| r["name"].as_str().unwrap()).collect();
    let count = names.len();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), count, "a parameter twice: {rows:?}");
    let row = |name: &str| rows.iter().find(|r| r["name"] == name).unwrap();
    assert_eq!(row("barriers.v_max")["thesis"], "not given");
    assert_eq!(row("clf.epsilon")["thesis"], "not given");
    assert_eq!(row("barriers.gamma_fl")["thesis"], "30.0 (Table 5.1)");
    for r in rows {
        let source = r["source"].as_str().unwrap();
        assert!(!source.contains("file"), "no file was given: {r}");
    }
    std::fs::remove_dir_all(&out).unwrap();
}

/// W9: a name with markup is escaped in every SVG, and one with a control character is
/// refused.
#[test]
fn w9_names_cannot_break_the_files() {
    let file = scratch("w9.toml");
    let out = scratch("w9");
    std::fs::write(&file, "name = \"A<b>&c\"\n").unwrap();
    let output = host_sim(&[
        "walk",
        "--config",
        arg(&file),
        "--steps",
        "1",
        "--no-clarabel",
        "--out",
        arg(&out),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output));
    for svg in [
        "walk_animation.svg",
        "walk_gait_tiles.svg",
        "walk_outputs.svg",
    ] {
        let body = std::fs::read_to_string(out.join(svg)).unwrap();
        assert!(!body.contains("A<b>"), "{svg} has the raw name");
        assert!(
            body.contains("A&lt;b&gt;&amp;c"),
            "{svg} lacks the escaped name"
        );
    }
    std::fs::write(&file, "name = \"evil\\nt,step,injected\"\n").unwrap();
    let output = host_sim(&["walk", "--config", arg(&file), "--out", arg(&out)]);
    assert_eq!(output.status.code(), Some(2), "{}", text(&output));
    assert!(text(&output).contains("`name`"), "{}", text(&output));
    std::fs::remove_dir_all(&out).unwrap();
    std::fs::remove_file(&file).unwrap();
}

/// W10: a condition listed twice runs once.
#[test]
fn w10_a_condition_listed_twice_runs_once() {
    let out = scratch("w10");
    let output = host_sim(&[
        "sweep",
        "--runs",
        "1",
        "--steps",
        "1",
        "--conditions",
        "nominal,nominal",
        "--controllers",
        "clf-qp,clf-qp",
        "--unbounded-only",
        "--out",
        arg(&out),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output));
    let records = std::fs::read_to_string(out.join("runs.jsonl")).unwrap();
    assert_eq!(records.lines().count(), 1, "{records}");
    std::fs::remove_dir_all(&out).unwrap();
}

/// C1: a one-tick example is a run like any other (its figures have one point).
#[test]
fn c1_a_one_tick_example_writes_its_figures() {
    let out = scratch("c1");
    let output = host_sim(&[
        "example",
        "--no-clarabel",
        "--duration",
        "1e-3",
        "--out",
        arg(&out),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output));
    assert!(out.join("example_outputs.svg").exists());
    std::fs::remove_dir_all(&out).unwrap();
}

/// C2: a walk that fails on its first tick is a fall (exit code 3) with every file written.
#[test]
fn c2_a_walk_that_fails_at_once_writes_every_file() {
    let file = scratch("c2.toml");
    let out = scratch("c2");
    std::fs::write(&file, "[model]\ntorso_mass = 1e300\n").unwrap();
    let output = host_sim(&[
        "walk",
        "--config",
        arg(&file),
        "--steps",
        "1",
        "--no-clarabel",
        "--out",
        arg(&out),
    ]);
    assert_eq!(output.status.code(), Some(3), "{}", text(&output));
    assert!(
        text(&output).contains("inertia matrix"),
        "{}",
        text(&output)
    );
    for name in [
        "summary.json",
        "walk.csv",
        "walk_outputs.svg",
        "walk_animation.svg",
    ] {
        assert!(out.join(name).exists(), "{name}");
    }
    std::fs::remove_dir_all(&out).unwrap();
    std::fs::remove_file(&file).unwrap();
}

/// C3: merging a directory that does not exist is a usage error that writes nothing.
#[test]
fn c3_merging_nothing_is_a_usage_error() {
    let out = scratch("c3");
    let missing = scratch("c3-missing");
    let output = host_sim(&["sweep", "merge", "--out", arg(&out), arg(&missing)]);
    assert_eq!(output.status.code(), Some(2), "{}", text(&output));
    assert!(
        text(&output).contains("not a sweep directory"),
        "{}",
        text(&output)
    );
    assert!(!out.exists());
}
