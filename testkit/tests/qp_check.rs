//! The `qp-check` binary: a bad value is a usage error naming its range; a short sequence
//! agrees with Clarabel.

use std::process::Command;

fn qp_check(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_qp-check"))
        .args(args)
        .output()
        .expect("the binary runs")
}

#[test]
fn a_count_out_of_range_is_a_usage_error() {
    let output = qp_check(&["--problems", "0"]);
    let message = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{message}");
    assert!(
        message.contains("--problems") && message.contains("1..=1000000"),
        "{message}"
    );
}

#[test]
fn a_short_sequence_agrees_with_clarabel() {
    let output = qp_check(&["--problems", "20", "--seed", "7"]);
    let text = String::from_utf8_lossy(&output.stdout);
    assert_eq!(output.status.code(), Some(0), "{text}");
    assert!(text.contains("qp-lite not solved:            0"), "{text}");
}
