//! Whole runs on the arm, as the CLI offers them but callable from code: bring-up,
//! the checks, the control loop behind the safety layer, and the report. The CLI
//! only parses arguments into a plan and prints what the run says.

pub mod arm;
pub mod gravcomp;
pub mod track;
