//! Control of the arm: [`safety`], the only path from a controller to the bus.

pub mod safety;
