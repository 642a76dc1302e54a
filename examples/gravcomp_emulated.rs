//! Gravity compensation on the emulated youBot arm: the store model verified, the
//! arm brought up over the in-process EtherCAT emulator, two seconds of virtual time
//! holding a leaning pose through the safety layer, then the report.
//!
//! Run with `cargo run --example gravcomp_emulated` (needs `control` and `sim`).

use std::sync::atomic::AtomicBool;

use semdyn::prelude::*;
use semdyn::session::arm::{Arm, EmulatedArm, Event};
use semdyn::session::gravcomp::{Plan, run};
use semdyn::youbot::RawAngles;
use semdyn::youbot::angles::CandleOffsets;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // The controller takes only a verified model.
    let store = semdyn::youbot::reference::store_model()?;
    let controller = verify(store, &VerifyOptions::default().states(200), |_| ())?;

    // Start leaning: J2 half a radian from the candle (raw angles).
    let offsets = CandleOffsets::quick_reference();
    let mut pose = *RawAngles::candle(&offsets).as_array();
    pose[1] += 0.5;
    let arm = Arm::Emulated(EmulatedArm::at(RawAngles::try_new(pose)?));
    let plan = Plan::new(controller, 2000, arm);

    let outcome = run(&plan, &AtomicBool::new(false), |event| {
        if let Event::InOp { after } = event {
            println!("the emulated arm is in OP after {after:?}");
        }
    })?;
    print!(
        "{}",
        outcome.to_markdown("Gravity compensation: emulated arm, leaning", "")
    );
    match &outcome.report.fault {
        None => println!("held for {} cycles", outcome.report.cycles),
        Some(fault) => println!("stopped: {fault}"),
    }
    Ok(())
}
