//! The runs a user starts from the command line, each a library function that returns its
//! results and writes its files through [`crate::output`].

pub mod hil;
pub mod section_2_5;
pub mod tune;
pub mod walk;
