//! The arm's bus: semdyn's own EtherCAT I/O loop over ethercrab's `PduTx`/`PduRx`
//! ([`io_loop`]), usable with a raw socket or the in-process emulated segment.
//!
//! The `ArmBus` trait and its EtherCAT implementation build on this (issue 6).

pub mod in_process;
pub mod io_loop;
#[cfg(target_os = "linux")]
pub mod raw_socket;
