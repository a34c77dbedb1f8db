//! What the thesis gives for each value of a configuration, and what it leaves out: the
//! source of `summary.json`'s `changed_from_thesis`, one row per parameter whose value is not
//! the thesis's own.
//!
//! Owns the reading of the thesis's numbers (Table 5.1, section 5, Fig. 5.4) against the
//! configuration's fields, and why each value it does not give was chosen. The values
//! themselves are the configuration's (`Config::thesis`), except μ_k, whose printed 1000 the
//! thesis rung does not use.

use serde::Serialize;

use crate::config::{Config, Provenance};

/// The thesis on one field of a configuration.
#[derive(Clone, Debug, PartialEq)]
pub enum ThesisValue {
    /// Printed in the thesis: the value as the configuration file writes it, and where.
    Given {
        /// The value.
        value: toml::Value,
        /// Where the thesis prints it, or how the printed form is read.
        note: &'static str,
    },
    /// Not in the thesis: why the project's value is what it is.
    NotGiven(&'static str),
}

/// Why the thesis's printed initial condition is not used.
const INITIAL_CONDITION: &str =
    "the printed q0 leaves this model's swing foot 4.3 mm under the ground";

/// The thesis on the field `key` (`section.key`, as [`Config::field_values`] names it).
#[must_use]
pub fn thesis_value(key: &str) -> ThesisValue {
    let (section, field) = key.split_once('.').unwrap_or((key, ""));
    let given = |note| {
        let value = Config::thesis()
            .field_values()
            .into_iter()
            .find(|(k, _)| k == key)
            .map_or(toml::Value::String("?".into()), |(_, v)| v);
        ThesisValue::Given { value, note }
    };
    match (section, field) {
        ("name", _) => ThesisValue::NotGiven("a label, recorded in every output"),
        ("gait", _) => ThesisValue::NotGiven(
            "the thesis fits its outputs to human data but does not print v_hip or α; the thesis rung uses the human fit of a public reproduction (GabrielEGC/review-sim-amber-robot)",
        ),
        ("boundaries", _) => given("Table 5.1"),
        ("barriers", "v_max") => {
            ThesisValue::NotGiven("CBF1 needs a bound; the thesis rung uses 1.5 v_hip")
        }
        ("barriers", _) => given("Table 5.1"),
        ("clf", "p1" | "p2" | "p3") => given("Table 5.1"),
        ("clf", _) => ThesisValue::NotGiven(
            "the RES-CLFs' ε and Riccati weight Q: defaults of the CLF literature (Ames et al. 2014)",
        ),
        ("controller", "mu_k") => ThesisValue::Given {
            value: toml::Value::Float(1000.0),
            note: "Table 5.1; 1000 switches the friction rows off, so every rung uses the plant's 0.8 (configs/mu_k_1000.toml has the printed value)",
        },
        ("controller", "cop_margin") => ThesisValue::Given {
            value: toml::Value::Float(0.0),
            note: "(4.29) is a strict inequality; it becomes ≤ with a stated margin",
        },
        ("controller", "min_normal_force") => ThesisValue::NotGiven(
            "the friction rows allow F^fz = 0, the stance foot lifting off: a solved QP asking less holds the tick",
        ),
        ("controller", "torque_limit") => {
            given("section 5: torque bounds are left out of the QP (0: none)")
        }
        ("controller", "actuation_delay") => given("the thesis's controller has no delay"),
        ("controller", "mode") => given("the CLF-CBF-QP (4.37)"),
        ("model", _) => ThesisValue::NotGiven(
            "AMBER2's masses, lengths and inertias are not published; AMBER3's flat-foot data (KennethChao/Amber3_FlatFeet) has its joint layout",
        ),
        ("simulation", "steps") => given("Fig. 5.4: 20 steps"),
        ("simulation", _) => ThesisValue::NotGiven(
            "a simulation setting the thesis does not state (docs/conventions.md)",
        ),
        _ => ThesisValue::NotGiven("not a value of the thesis"),
    }
}

/// A parameter whose value is not the thesis's own.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Change {
    /// The parameter, as the configuration file names it (`barriers.v_max`), or what else
    /// it is (`initial condition q0, qdot0`).
    pub name: String,
    /// The thesis's value, or "not given".
    pub thesis: String,
    /// The value used.
    pub used: String,
    /// Where the value used came from: the compiled-in refit, a file, a URDF.
    pub source: String,
    /// Why it differs.
    pub why: String,
}

/// One row per field of `config` whose value is not the thesis's, each with its source
/// from `provenance`; then the initial condition, when the walk starts from the gait's own
/// (`recomputed_start`).
#[must_use]
pub fn changes(config: &Config, provenance: &Provenance, recomputed_start: bool) -> Vec<Change> {
    let mut rows = Vec::new();
    for (key, used) in config.field_values() {
        if key == "name" {
            continue;
        }
        let (thesis, why) = match thesis_value(&key) {
            ThesisValue::Given { value, .. } if value == used => continue,
            ThesisValue::Given { value, note } => {
                let why = match provenance.set_by.get(&key) {
                    Some(_) => format!("set by the file; the thesis: {note}"),
                    None => format!(
                        "chosen for this model by fit-gait (see gaits/refit.toml's header); the thesis: {note}"
                    ),
                };
                (format!("{value} ({note})"), why)
            }
            ThesisValue::NotGiven(why) => ("not given".to_owned(), why.to_owned()),
        };
        rows.push(Change {
            source: provenance.source_of(&key),
            name: key,
            thesis,
            used: used.to_string(),
            why,
        });
    }
    if recomputed_start {
        rows.push(Change {
            name: "initial condition q0, qdot0".into(),
            thesis: "q0 = (0.2707, 0.1569, -0.3525, 0.2056, 0.3370, -0.4675), qdot0 = (-0.7807, -0.1932, 0.2514, -0.2094, 0.2446, -1.3356)".into(),
            used: "recomputed by the thesis's procedure (section 5) for this gait and model".into(),
            source: "computed".into(),
            why: INITIAL_CONDITION.into(),
        });
    }
    rows
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_thesis_configuration_differs_only_where_the_thesis_is_silent_or_unusable() {
        let rows = changes(&Config::thesis(), &Provenance::compiled_in(), true);
        for row in &rows {
            let given_and_used = matches!(
                row.name.as_str(),
                "controller.mu_k" | "controller.cop_margin"
            );
            assert!(
                row.thesis == "not given" || given_and_used || row.name.starts_with("initial"),
                "{row:?}"
            );
        }
        let names: Vec<&str> = rows.iter().map(|r| r.name.as_str()).collect();
        let unique: std::collections::BTreeSet<&&str> = names.iter().collect();
        assert_eq!(
            unique.len(),
            names.len(),
            "one row per parameter: {names:?}"
        );
        assert!(names.contains(&"barriers.v_max") && names.contains(&"clf.epsilon"));
        assert!(
            !names.contains(&"barriers.gamma_vmax"),
            "Table 5.1's own value"
        );
    }

    #[test]
    fn the_refit_rows_name_their_source_and_a_file_names_itself() {
        let rows = changes(&Config::refit(), &Provenance::compiled_in(), true);
        let gamma = rows.iter().find(|r| r.name == "barriers.gamma_fl").unwrap();
        assert_eq!(gamma.thesis, "30.0 (Table 5.1)");
        assert!(gamma.source.starts_with("compiled-in refit"), "{gamma:?}");
        let mut provenance = Provenance::compiled_in();
        let file = std::path::Path::new("mine.toml");
        let mut changed = Config::refit();
        changed.controller.mu_k = 0.5;
        provenance.layer(file, &Config::refit(), &changed);
        let rows = changes(&changed, &provenance, false);
        let mu = rows.iter().find(|r| r.name == "controller.mu_k").unwrap();
        assert_eq!(mu.source, "file mine.toml");
        assert_eq!(mu.used, "0.5");
    }
}
