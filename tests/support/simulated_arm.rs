//! The simulated youBot arm (one virtual millisecond per process-data cycle) behind
//! ethercrab on the in-process wire, brought to OP: the stack the bus and control
//! tests run on.

use std::sync::{Arc, Mutex};
use std::time::Duration;

use semdyn::bus::ethercat::{BringUpOptions, EthercatArm};
use semdyn::sim::in_process::InProcess;
use semdyn::sim::{ArmConfig, YoubotArm};

/// The arm over the in-process wire, and the simulation behind it (to inject faults
/// and read the emulator's own records).
pub type Stack = (EthercatArm<InProcess<YoubotArm>>, Arc<Mutex<YoubotArm>>);

/// In process there is no wire to wait for: limits generous enough that a loaded
/// machine running tests side by side does not time out a cycle or a PDU.
pub fn generous() -> BringUpOptions {
    BringUpOptions {
        cycle_budget: Duration::from_secs(1),
        pdu_timeout: Duration::from_secs(2),
        eeprom_timeout: Duration::from_secs(2),
        ..BringUpOptions::default()
    }
}

/// `config` with 1 ms of virtual time per cycle, brought up with `options`.
pub fn bring_up(config: ArmConfig, options: BringUpOptions) -> Stack {
    let sim = Arc::new(Mutex::new(
        YoubotArm::new(config.time_per_cycle(Duration::from_millis(1))).expect("the arm"),
    ));
    let arm = EthercatArm::bring_up(InProcess::new(Arc::clone(&sim)), options).expect("bring-up");
    (arm, sim)
}
