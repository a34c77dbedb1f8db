//! Host-side tools for the AMBER2 CLF-CBF-QP controller: the solver oracle (Clarabel),
//! seeded problem generators, and the command-line front end built on them.

pub mod example_run;
pub mod hil;
pub mod hybrid;
pub mod plot;
pub mod qp_check;
pub mod qp_fixtures;
pub mod qp_oracle;
