//! The bus through the kernel: the emulated youBot arm (joint firmware models over
//! the plant, on the wall clock) served on one end of a veth pair
//! (`semdyn::sim::serve`), [`EthercatArm`] (ethercrab on semdyn's I/O loop over an
//! `AF_PACKET` [`RawSocket`]) on the other, in a user + network namespace of their
//! own (`unshare -Urn`: no root needed, nothing of the machine's network touched).
//! Bring-up to OP, TMCL, then 2000 cycles at 1 kHz moving joint 4 in position mode
//! to its target; the bring-up time and the round trips (p50, p99, max) are printed,
//! not asserted.
//!
//! Where the machine forbids user namespaces the test says why and passes without
//! running (docs/ethercat.md §"Raw sockets, privileges and veth").

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use semdyn::bus::ethercat::{BringUpOptions, EthercatArm};
use semdyn::bus::raw_socket::RawSocket;
use semdyn::bus::{ArmBus, BusError, JointCommand};
use semdyn::sim::esc::sii::youbot::JointFirmware;
use semdyn::sim::serve::{Clock, ServeStats, Waiting, serve};
use semdyn::sim::{ArmConfig, YoubotArm};

const INNER: &str = "SEMDYN_VETH_INNER";
const TEST: &str = "a_thousand_hertz_through_a_veth_pair";

#[path = "support/veth.rs"]
mod veth;

#[test]
fn a_thousand_hertz_through_a_veth_pair() {
    if !veth::inside(TEST, INNER) {
        return;
    }
    // The device end: the emulated arm.
    let segment = Arc::new(Mutex::new(
        YoubotArm::new(ArmConfig::new(JointFirmware::V2_00).initialized()).expect("the arm"),
    ));
    let stop = Arc::new(AtomicBool::new(false));
    let stats = Arc::new(ServeStats::default());
    let (halt, seg, st) = (Arc::clone(&stop), Arc::clone(&segment), Arc::clone(&stats));
    let mut dev = RawSocket::open("ecs0").expect("AF_PACKET on ecs0");
    let device = std::thread::spawn(move || {
        serve(
            &mut dev,
            &seg,
            &halt,
            Waiting::Block(Duration::from_micros(100)),
            Clock::Wall,
            &st,
        )
        .expect("serving")
    });

    // The master end.
    let wire = RawSocket::open("ecm0").expect("AF_PACKET on ecm0");
    let options = BringUpOptions {
        pdu_timeout: Duration::from_millis(100),
        eeprom_timeout: Duration::from_secs(2),
        // The emulator shares this (maybe 2-core) machine: the master parks instead
        // of spinning, so the emulator's thread gets the CPU, and a few missed 1 ms
        // updates of the emulated joints are not taken for frozen inputs.
        spin: Duration::ZERO,
        stale_cycles_moving: 10,
        cycle_budget: Duration::from_secs(1),
        ..BringUpOptions::default()
    };
    let mut arm = EthercatArm::bring_up(wire, options).expect("bring-up through the kernel");
    let version = arm.firmware_version(4).expect("TMCL through the kernel");
    assert_eq!(version.version(), "2.00");
    let mut hold = [JointCommand::Stop; 5];
    let mut s = arm.cycle(&hold).expect("first cycle");
    for _ in 0..2 {
        s = arm.cycle(&hold).expect("cycle");
    }
    // Joint 4 to 0.3 rad off the stop, the others held where they are.
    for (h, j) in hold.iter_mut().zip(&s.joints) {
        *h = JointCommand::Position(j.position);
    }
    let target = 0.3;
    hold[3] = JointCommand::Position(target);
    let mut rtt: Vec<f64> = Vec::with_capacity(2000);
    let mut late = 0u32;
    let start = Instant::now();
    for k in 0..2000u32 {
        // 1 kHz: each cycle starts on its millisecond.
        let due = start + Duration::from_millis(u64::from(k));
        if let Some(wait) = due.checked_duration_since(Instant::now()) {
            std::thread::sleep(wait);
        }
        match arm.cycle(&hold) {
            Ok(state) => {
                s = state;
                rtt.push(s.round_trip.as_secs_f64() * 1e6);
            }
            // A loaded machine (the emulator shares it) can hold a reply past the
            // PDU timeout now and then: counted, at most 1 % of the cycles; the
            // next cycle must work.
            Err(BusError::Ethercat(ethercrab::error::Error::Timeout(_))) => late += 1,
            Err(e) => panic!("cycle {k}: {e}"),
        }
    }
    assert!(late <= 20, "{late} of 2000 cycles timed out");
    assert!(
        (s.joints[3].position - target).abs() < 0.01,
        "joint 4 at {} rad, target {target}",
        s.joints[3].position
    );
    let (bring_up, rejected) = (
        arm.bring_up_time,
        arm.io_stats().rejected.load(Ordering::Relaxed),
    );
    arm.close().expect("close");
    stop.store(true, Ordering::Relaxed);
    device.join().expect("device thread");
    rtt.sort_by(f64::total_cmp);
    let q = |p: f64| rtt[((rtt.len() - 1) as f64 * p) as usize];
    println!(
        "veth: bring-up to OP {:?}; {} cycles at 1 kHz ({late} timed out), round trip p50 {:.1} µs, p99 {:.1} µs, max {:.1} µs; frames answered {}, rejected replies {}",
        bring_up,
        rtt.len(),
        q(0.5),
        q(0.99),
        rtt[rtt.len() - 1],
        stats.answered.load(Ordering::Relaxed),
        rejected
    );
    assert_eq!(rtt.len() + late as usize, 2000);
}
