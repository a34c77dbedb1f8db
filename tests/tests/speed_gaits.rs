//! The shipped speed gaits (`gaits/speed-*.toml`, written by `scripts/fit-speed-gaits`,
//! docs/speed_gaits.md): each loads, names itself after its file, and its perfect-tracking
//! step, solved afresh as the fit's final check solves it (the thesis's initial-condition
//! procedure, the guard search, 1,000 samples), has the mean forward speed (step length /
//! step duration) its header asks, within the fit's band, and the one its header reports,
//! and meets every limit of the default fit (`fit-gait`'s defaults; a gait fitted with a
//! tighter limit, such as 0.18 m/s's 3 cm heel margin, meets the default too). One step per
//! gait: no walks here (the script walks them; the page quotes those walks).

use std::path::{Path, PathBuf};

use controller::biped::BipedModel;
use experiments::config::Config;
use experiments::runs::fit_gait::FitGaitSettings;
use experiments::runs::fit_gait::constraints::{Limits, evaluate_gait};
use experiments::runs::fit_gait::motion::Motion;

fn gaits_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../gaits")
}

/// Every `gaits/speed-*.toml`, in order of name.
fn speed_gaits() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(gaits_dir())
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.extension().is_some_and(|e| e == "toml")
                && p.file_stem()
                    .is_some_and(|s| s.to_string_lossy().starts_with("speed-"))
        })
        .collect();
    files.sort();
    files
}

/// The number right after `key` on the header line that starts with `line`.
fn header_number(text: &str, line: &str, key: &str) -> f64 {
    let l = text
        .lines()
        .find(|l| l.starts_with(line))
        .unwrap_or_else(|| panic!("no header line {line:?}"));
    let rest = &l[l
        .rfind(key)
        .unwrap_or_else(|| panic!("no {key:?} in {l:?}"))
        + key.len()..];
    let number: String = rest
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_digit() || *c == '.')
        .collect();
    number
        .parse()
        .unwrap_or_else(|_| panic!("{key:?} in {l:?}"))
}

#[test]
fn the_range_issue_21_asks_for_is_shipped() {
    let names: Vec<String> = speed_gaits()
        .iter()
        .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    for v in ["0.08", "0.10", "0.12", "0.14", "0.16", "0.18"] {
        assert!(
            names.contains(&format!("speed-{v}")),
            "gaits/speed-{v}.toml missing; found {names:?}"
        );
    }
}

#[test]
fn every_speed_gait_steps_at_the_speed_its_header_claims() {
    for path in speed_gaits() {
        let text = std::fs::read_to_string(&path).unwrap();
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        let asked = header_number(&text, "# Speed asked:", "Speed asked:");
        let in_name: f64 = stem.trim_start_matches("speed-").parse().unwrap();
        assert_eq!(asked, in_name, "{stem}: the header asks {asked} m/s");
        assert!(
            text.contains(&format!("--speed {asked} ")),
            "{stem}: the command line"
        );
        let reported = header_number(&text, "# Result:", "speed");
        let config = Config::load(&path, &Config::default()).unwrap();
        assert_eq!(config.name, stem);
        let motion = Motion::new(BipedModel::new(config.biped_parameters()).unwrap()).unwrap();
        let gait = config.walking_parameters().unwrap().gait;
        let limits = Limits {
            samples: 1000,
            speed: Some(asked),
            ..FitGaitSettings::new(config.clone()).limits
        };
        let e = evaluate_gait(&motion, &gait, &limits);
        assert!(
            e.constraints.feasible(),
            "{stem}:\n{}",
            e.constraints.describe()
        );
        let step = e.step.unwrap();
        let speed = step.length / step.duration;
        assert!(
            (speed - asked).abs() <= limits.speed_tol,
            "{stem}: the step walks {speed} m/s, asked {asked} ± {}",
            limits.speed_tol
        );
        assert_eq!(
            format!("{speed:.4}"),
            format!("{reported:.4}"),
            "{stem}: the header reports {reported} m/s"
        );
    }
}
