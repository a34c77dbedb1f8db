//! The AMBER2 runs as a library, each a function that takes its settings, returns its
//! results and writes its files; the command line (`host-sim`) only parses and calls.
//!
//! - [`runs`]: the walk (the main job, every QP cross-checked against Clarabel), the gait
//!   refit, the limit cycle, the robustness sweep, the host-in-the-loop run, the tuning
//!   search and the section 2.5 example;
//! - [`config`]: gaits, controller, model and simulation as TOML files;
//! - [`urdf`]: the model as URDF, written and read; [`mjcf`]: the model as MJCF, for MuJoCo;
//!   [`mujoco`]: what the MuJoCo harness asks of the project (D, H, counts, the start; the
//!   frame server over a byte stream);
//! - [`thesis`]: what the thesis gives for each parameter, and what it leaves out;
//! - [`plot`] and [`output`]: SVG figures, and files written atomically into an output
//!   directory;
//! - [`error`]: what can go wrong, by name.
//!
//! The controller and its model are the `no_std` crate `controller`; the plant that the runs
//! simulate is `plant`; Clarabel's side of the cross-check is `qp-oracle`.

pub mod config;
pub mod error;
pub mod mjcf;
pub mod mujoco;
pub mod output;
pub mod plot;
pub mod runs;
pub mod thesis;
pub mod urdf;
