//! The runs a user starts from the command line, each a library function that returns its
//! results and writes its files through [`crate::output`].

pub mod day;
pub mod estimators;
pub mod fit_gait;
pub mod hil;
pub mod poincare;
pub mod section_2_5;
pub mod stand;
pub mod start;
pub mod stop;
pub mod sweep;
pub mod tune;
pub mod walk;
