//! A configuration as a file: reading TOML (or a run's `summary.json`) over a base, with
//! errors that name the field and the line, and writing the commented TOML file
//! `config --print-default` prints.

use std::fmt::Write as _;
use std::path::Path;

use super::{Config, ConfigError};

impl Config {
    /// Reads and checks `path`; fields it leaves out keep `base`'s values.
    pub fn load(path: &Path, base: &Config) -> Result<Self, ConfigError> {
        let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Read {
            path: path.to_owned(),
            source,
        })?;
        Self::parse(&text, path, base)
    }

    /// Parses `text` (read from `path`, for messages) over `base`: TOML, or JSON when the
    /// file's name ends in `.json` (a configuration's fields, or a run's `summary.json`,
    /// whose `parameters` block is one).
    pub fn parse(text: &str, path: &Path, base: &Config) -> Result<Self, ConfigError> {
        let syntax = |message: String| ConfigError::Syntax {
            path: path.to_owned(),
            message: shorten_lines(&message),
        };
        let is_json = path.extension().is_some_and(|e| e == "json");
        let overlay: toml::Table = if is_json {
            let value: serde_json::Value =
                serde_json::from_str(text).map_err(|e| syntax(e.to_string()))?;
            let value = match value.get("parameters") {
                Some(parameters) if value.get("schema").is_some() => parameters.clone(),
                _ => value,
            };
            toml::Table::try_from(value).map_err(|e| syntax(e.to_string()))?
        } else {
            toml::from_str(text).map_err(|e| syntax(integer_too_large(text, &e.to_string())))?
        };
        // The base's values, with the file's over them; parsing the file on its own first
        // gives toml's line numbers for unknown keys and wrong types.
        if is_json {
            let _strict: Config = overlay
                .clone()
                .try_into()
                .map_err(|e: toml::de::Error| syntax(e.to_string()))?;
        } else {
            let _strict: Config = toml::from_str(text).map_err(|e| syntax(e.to_string()))?;
        }
        let mut merged = toml::Table::try_from(base).map_err(|e| syntax(e.to_string()))?;
        merge(&mut merged, overlay.clone());
        let config: Config = merged
            .try_into()
            .map_err(|e: toml::de::Error| syntax(e.to_string()))?;
        config.validate().map_err(|source| {
            let sets = |name: &str| {
                let (section, key) = name.split_once('.').unwrap_or((name, ""));
                overlay
                    .get(section)
                    .and_then(toml::Value::as_table)
                    .is_some_and(|t| t.contains_key(key))
            };
            // A bound set by the compiled-in configuration and broken by a value the file
            // sets is the file's value's fault: name that one.
            let (field, conflict) = match source.name {
                "barriers.v_max" if !sets("barriers.v_max") && sets("gait.v_hip") => (
                    "gait.v_hip",
                    Some(("barriers.v_max", config.barriers.v_max)),
                ),
                name => (name, None),
            };
            let line = line_of(text, field)
                .map(|n| format!(", line {n}"))
                .unwrap_or_default();
            match conflict {
                Some((other, other_value)) => ConfigError::Conflict {
                    path: path.to_owned(),
                    line,
                    field,
                    value: config.gait.v_hip,
                    other,
                    other_value,
                },
                None => ConfigError::Invalid {
                    path: path.to_owned(),
                    line,
                    source,
                },
            }
        })?;
        Ok(config)
    }

    /// The configuration as a commented TOML file a user can edit.
    #[must_use]
    pub fn to_commented_toml(&self, header: &str) -> String {
        let mut out = String::new();
        for line in header.lines() {
            let _ = writeln!(out, "# {line}");
        }
        let body = toml::to_string(self).unwrap_or_default();
        let comment = |key: &str| -> Option<&'static str> {
            Some(match key {
                "name" => "a name recorded in every output",
                "[gait]" => {
                    "the desired outputs y_H(t, α) = e^(-α4 t)(α1 cos α2 t + α3 sin α2 t) + α5 (thesis 4.1)"
                }
                "v_hip" => "desired forward speed of the linearised hip, m/s",
                "step_time" => "nominal step duration, s",
                "[boundaries]" => {
                    "f_l = a_l x^3 + b_l x^2 + c_l x + d_l, f_u = a_u x^2 + b_u x + c_u (section 4.2.2)"
                }
                "[barriers]" => {
                    "CBF1-CBF5 (section 4.2): V_max, the γ of each, c_nsl and k_nsl of CBF5"
                }
                "[clf]" => "the three RES-CLFs: ε, Q = q_i I, relaxation weights p1-p3",
                "[controller]" => {
                    "contact rows, the least normal force (N), torque bound (0: none), actuation delay the controller is told (s), mode (clf-cbf-qp or clf-qp)"
                }
                "[model]" => "the biped (default: AMBER3's published flat-foot data)",
                "[simulation]" => {
                    "steps to walk, control rate (Hz), RK4 sub-steps per tick, the controller sampled again at each touchdown (a robot's contact interrupt), the plant's ground friction"
                }
                "[robot]" => {
                    "the robot loop (interface robot-loop) or the plant's own state (privileged): rate estimator, touchdown gate, safety supervisor, torque limits"
                }
                "[sensors]" => {
                    "the robot's sensors: encoder counts per revolution, noise, rates estimated or measured, contact load cells or switches, IMU, faults, delay to the motors"
                }
                _ => return None,
            })
        };
        for line in body.lines() {
            let key = line.split('=').next().unwrap_or("").trim();
            if let Some(text) = comment(key) {
                let _ = writeln!(out, "# {text}");
            }
            let _ = writeln!(out, "{line}");
        }
        out
    }
}

/// A message's lines cut to 200 characters, so a huge one-line file does not come back as a
/// huge error.
fn shorten_lines(message: &str) -> String {
    message
        .lines()
        .map(|line| match line.char_indices().nth(200) {
            Some((cut, _)) => format!("{}…", &line[..cut]),
            None => line.to_owned(),
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// toml refuses an integer beyond 64 bits before any field sees it ("as i128"): say which
/// field and that it is out of range, instead of toml's "invalid type".
fn integer_too_large(text: &str, message: &str) -> String {
    if !message.contains("as i128") {
        return message.to_owned();
    }
    let line = message
        .split("at line ")
        .nth(1)
        .and_then(|rest| rest.split(',').next())
        .and_then(|n| n.trim().parse::<usize>().ok());
    let key = line
        .and_then(|n| text.lines().nth(n.saturating_sub(1)))
        .and_then(|l| l.split('=').next())
        .map(str::trim);
    match (line, key) {
        (Some(n), Some(key)) => format!(
            "line {n}: `{key}` is an integer beyond 64 bits: out of its range (see `host-sim config --print-default` for the field's value)"
        ),
        _ => message.to_owned(),
    }
}

/// Deep-merges `overlay` into `base`: tables merge key by key, anything else replaces.
fn merge(base: &mut toml::Table, overlay: toml::Table) {
    for (key, value) in overlay {
        match (base.get_mut(&key), value) {
            (Some(toml::Value::Table(inner)), toml::Value::Table(over)) => merge(inner, over),
            (_, value) => {
                base.insert(key, value);
            }
        }
    }
}

/// The controller's field names as the file spells them.
pub(super) fn file_name(name: &'static str) -> &'static str {
    match name {
        "gait.v_hip" => "gait.v_hip",
        "gait.step_time" => "gait.step_time",
        "gait.stance_knee" => "gait.alpha_sk",
        "gait.swing_knee" => "gait.alpha_nsk",
        "gait.swing_slope" => "gait.alpha_nsl",
        "gait.torso" => "gait.alpha_tor",
        "gait.swing_foot" => "gait.alpha_nsf",
        "boundary.lower" => "boundaries.a_l",
        "boundary.upper" => "boundaries.a_u",
        "barriers.v_max" => "barriers.v_max",
        "barriers.gamma" => "barriers.gamma_vmax",
        "barriers.c_nsl" => "barriers.c_nsl",
        "barriers.k_nsl" => "barriers.k_nsl",
        "epsilon" => "clf.epsilon",
        "clf.state_weight" => "clf.q",
        "clf.relaxation_weight" => "clf.p1",
        "contact.friction" => "controller.mu_k",
        "contact.cop_margin" => "controller.cop_margin",
        "contact.min_normal_force" => "controller.min_normal_force",
        "torque_limit" => "controller.torque_limit",
        "actuation_delay" => "controller.actuation_delay",
        "stale_rows.horizon" => "controller.stale_horizon",
        "stale_rows.min_normal_force" => "controller.stale_min_normal_force",
        "stale_rows.friction" => "controller.stale_friction",
        "stale_rows.impact_friction" => "controller.stale_impact_friction",
        other => other,
    }
}

/// The model's field names as the file spells them.
pub(super) fn model_name(name: &'static str) -> &'static str {
    match name {
        "foot.mass" => "model.foot_mass",
        "foot.inertia" => "model.foot_inertia",
        "foot.toe" => "model.foot_toe",
        "foot.heel" => "model.foot_heel",
        "foot.ankle_height" => "model.foot_ankle_height",
        "foot.com_forward" => "model.foot_com_forward",
        "foot.com_below_ankle" => "model.foot_com_below_ankle",
        "calf.mass" => "model.calf_mass",
        "calf.length" => "model.calf_length",
        "calf.inertia" => "model.calf_inertia",
        "calf.com_from_lower_joint" => "model.calf_com",
        "thigh.mass" => "model.thigh_mass",
        "thigh.length" => "model.thigh_length",
        "thigh.inertia" => "model.thigh_inertia",
        "thigh.com_from_lower_joint" => "model.thigh_com",
        "torso.mass" => "model.torso_mass",
        "torso.inertia" => "model.torso_inertia",
        "torso.com_above_hip" => "model.torso_com",
        "gravity" => "model.gravity",
        other => other,
    }
}

/// The robot loop's field names as the file spells them.
pub(super) fn robot_name(name: &'static str) -> &'static str {
    match name {
        "rate" => "simulation.control_rate",
        "sensors.counts_per_revolution" => "sensors.encoder_counts",
        "sensors.contact.threshold" => "sensors.contact_threshold",
        "sensors.contact.hysteresis" => "sensors.contact_hysteresis",
        "estimator.angle_noise" => "sensors.angle_noise",
        "estimator.acceleration_noise" => "robot.acceleration_noise",
        "estimator.model_acceleration_noise" => "robot.model_acceleration_noise",
        "estimator.model_error_drift" => "robot.model_error_drift",
        "touchdown.phase_gate" => "robot.phase_gate",
        "touchdown.landing_tolerance" => "robot.landing_tolerance",
        "touchdown.carry_pitch" => "robot.carry_pitch",
        "estimator.delayed_prediction" => "robot.delayed_prediction",
        "supervisor.pitch_limit" => "robot.pitch_limit",
        "supervisor.min_hip_height" => "robot.min_hip_height",
        "supervisor.hold_time" => "robot.hold_time",
        "supervisor.watchdog_time" => "robot.watchdog_time",
        "supervisor.damping" => "robot.damping",
        "supervisor.ramp_time" => "robot.ramp_time",
        "limits.max_torque" => "robot.max_torque",
        "limits.max_rate" => "robot.max_torque_rate",
        other => other,
    }
}

/// The 1-based line on which `section.key` is set in `text`, if it is.
fn line_of(text: &str, name: &str) -> Option<usize> {
    let (section, key) = name.split_once('.')?;
    let mut in_section = false;
    for (number, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.starts_with('[') {
            in_section = line.trim_matches(['[', ']', ' ']) == section;
        } else if in_section && line.split('=').next().map(str::trim) == Some(key) {
            return Some(number + 1);
        }
    }
    None
}
