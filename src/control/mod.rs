//! Control of the arm: [`safety`], the only path from a controller to the bus, and
//! the controllers behind it ([`gravcomp`]).

pub mod gravcomp;
pub mod safety;
