//! The AMBER2 walking controller (thesis sections 4 and 5): human-inspired outputs, three
//! RES-CLFs, the barriers CBF1–CBF5 and the CLF-CBF-QP (4.37), solved by qp-lite once per
//! control tick.
//!
//! [`layout`] fixes where every variable and row of the QP is.

pub mod layout;

pub use layout::{
    Barrier, EQUALITIES, INEQUALITIES, VARIABLES, WalkingActiveSet, WalkingQp, WalkingSolution,
    WalkingSolver,
};
