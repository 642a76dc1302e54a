//! The soak: 10⁷ cycles (2.8 hours of arm time) of tracking on the in-process
//! emulated arm, a random fault about every 10⁵ cycles, each followed by the
//! recovery of the fault matrix (`support/fault_rig.rs`). Checks: no panic, every
//! fault that stops the arm in the matrix's tracking row stops it here (no missed
//! trip), no command beyond the limits, every recovery works, the process's memory
//! flat. Writes `reports/soak.md` with every fault.
//!
//! Minutes in release, so it is not in the plain test run:
//! `cargo test --release --test soak -- --ignored` (`.ci/run` runs it);
//! `SEMDYN_SOAK_CYCLES` shortens it.

#[path = "support/fault_rig.rs"]
mod fault_rig;

use std::time::{Duration, Instant};

use fault_rig::{Phase, Rig};
use semdyn::bus::master::storages_made;
use semdyn::sim::{ArmFault, JointFault};

/// The faults the matrix's tracking row shows absorbed: they need not trip.
const ABSORBED: [ArmFault; 1] = [ArmFault::DuplicatedFrame];

/// A fault event of the soak.
struct Event {
    at: u64,
    /// `None`: the arm stopped with no fault injected (a stall of the machine
    /// longer than the PDU timeout).
    fault: Option<ArmFault>,
    cycles_to_safe: Option<u64>,
    told: String,
    recovery: Result<String, String>,
}

fn now_ms(rig: &Rig) -> u64 {
    rig.sim
        .lock()
        .expect("the emulator")
        .segment()
        .now()
        .as_millis() as u64
}

/// The resident set of this process \[kB\] (Linux `/proc/self/status`).
fn rss_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// xorshift64*: the soak's faults and their times, the same every run.
struct Random(u64);

impl Random {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
}

/// What an operator does about a fault the session cannot clear on its own,
/// before the recovery: a device whose inputs froze is reset (its faults cleared),
/// an encoder that jumped is re-referenced (the jump undone, as a calibration
/// would).
fn repair(rig: &Rig, fault: ArmFault) {
    let mut arm = rig.sim.lock().expect("the emulator");
    match fault {
        ArmFault::FrozenInputs => arm.segment_mut().clear_faults(),
        ArmFault::EncoderJump => arm
            .inject_joint(
                fault_rig::FAULT_JOINT,
                JointFault::EncoderJump(-semdyn::sim::arm_fault::ENCODER_JUMP_TICKS),
            )
            .expect("joint 3's module"),
        _ => {}
    }
}

/// The recovery ends its session (the bus closed): the next segment's bus.
fn up_again(rig: &Rig) -> fault_rig::Bus {
    use semdyn::bus::ArmBus;
    let mut b = rig.bring_up().expect("bring-up after the recovery");
    let _ = b.recover().expect("recover after the bring-up");
    b
}

#[test]
#[ignore = "minutes in release: cargo test --release --test soak -- --ignored"]
fn ten_million_cycles_with_a_fault_every_hundred_thousand() {
    let total: u64 = std::env::var("SEMDYN_SOAK_CYCLES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10_000_000);
    let started = Instant::now();
    let rig = Rig::new(fault_rig::sim(Phase::Tracking));
    let mut bus = Some(rig.bring_up().expect("bring-up"));
    let mut random = Random(0x5EED_50AC);
    let mut events: Vec<Event> = Vec::new();
    let mut memory: Vec<(u64, u64)> = Vec::new();
    let mut next_sample = 0;
    while now_ms(&rig) < total {
        let at = now_ms(&rig);
        if at >= next_sample {
            if let Some(kb) = rss_kb() {
                memory.push((at, kb));
            }
            next_sample += total / 20;
        }
        // 50 000 to 150 000 cycles of tracking, then a fault.
        let run = 50_000 + random.below(100_000) as usize;
        let fault = ArmFault::ALL[random.below(ArmFault::ALL.len() as u64) as usize];
        let mut since = None;
        let b = bus.take().expect("a bus between segments");
        let (b, trip) = fault_rig::tracking(b, run + 1000, |k| {
            if k == run {
                since = Some(fault_rig::inject(&rig.sim, fault));
            }
        });
        let Some(since) = since else {
            // Stopped before the fault: nothing injected, but a trip all the same.
            let told = trip.unwrap_or_default();
            let recovery = fault_rig::recover(Phase::Tracking, &rig, Some(b));
            events.push(Event {
                at: now_ms(&rig),
                fault: None,
                cycles_to_safe: None,
                told,
                recovery,
            });
            bus = Some(up_again(&rig));
            continue;
        };
        match trip {
            None => {
                assert!(
                    ABSORBED.contains(&fault),
                    "cycle {at}: {} did not stop the arm (a missed trip)",
                    fault.name()
                );
                events.push(Event {
                    at: since.as_millis() as u64,
                    fault: Some(fault),
                    cycles_to_safe: None,
                    told: String::new(),
                    recovery: Ok("not needed".into()),
                });
                bus = Some(b);
            }
            Some(told) => {
                let cycles_to_safe = fault_rig::cycles_to_safe(&rig.sim, since);
                repair(&rig, fault);
                let recovery = fault_rig::recover(Phase::Tracking, &rig, Some(b));
                events.push(Event {
                    at: since.as_millis() as u64,
                    fault: Some(fault),
                    cycles_to_safe,
                    told,
                    recovery,
                });
                bus = Some(up_again(&rig));
            }
        }
    }
    if let Some(b) = bus {
        let _ = semdyn::bus::ArmBus::close(b);
    }
    if let Some(kb) = rss_kb() {
        memory.push((now_ms(&rig), kb));
    }
    let wall = started.elapsed();
    let unsafe_commands = fault_rig::unsafe_commands(&rig.sim);
    let report = markdown(total, wall, &events, &memory, unsafe_commands);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("reports/soak.md");
    if total >= 10_000_000 {
        std::fs::write(&path, &report).expect("reports/soak.md");
    }
    println!("{report}");
    assert_eq!(unsafe_commands, 0, "commands beyond the limits");
    let stuck: Vec<&Event> = events
        .iter()
        .filter(|e| {
            e.recovery.is_err()
                || e.fault
                    .is_some_and(|f| !ABSORBED.contains(&f) && e.cycles_to_safe.is_none())
        })
        .collect();
    assert!(
        stuck.is_empty(),
        "{}",
        stuck
            .iter()
            .map(|e| format!("cycle {}: {}: {:?}", e.at, name(e.fault), e.recovery))
            .collect::<Vec<_>>()
            .join("\n")
    );
    // Memory flat: every bring-up takes a frame storage an earlier one gave back
    // (two when a new arm comes up before the old one is dropped), and from the
    // first tenth on the resident set grows by less than 512 kB (the allocator's
    // own noise; a storage is about 18 kB).
    assert!(
        storages_made() <= 2,
        "{} frame storages made: bring-ups do not reuse them",
        storages_made()
    );
    if let (Some(&(_, early)), Some(&(_, last))) = (memory.get(2), memory.last()) {
        assert!(
            last < early + 512,
            "memory grew from {early} kB to {last} kB"
        );
    }
    if total >= 10_000_000 {
        assert!(
            wall < Duration::from_secs(600),
            "the soak took {wall:?}, the budget is 10 min"
        );
    }
}

fn markdown(
    total: u64,
    wall: Duration,
    events: &[Event],
    memory: &[(u64, u64)],
    unsafe_commands: u64,
) -> String {
    let mut s = format!(
        "# Soak\n\n{total} cycles of tracking (joints 4 and 5, a 2 s sine of 0.2 rad, the \
         alternate scheme with the thesis's gains, the realistic plant) on the in-process \
         emulated arm, {} faults at random (one every 50 000 to 150 000 cycles), each \
         followed by the fault matrix's recovery (`docs/faults.md`). Generated by \
         `cargo test --release --test soak -- --ignored` in {:.0} s of wall time.\n\n\
         - commands beyond the limits: {unsafe_commands}\n\
         - faults that stopped the arm: {} (every one recovered: {})\n\
         - faults absorbed: {}\n\
         - stops with no fault injected (a stall of the machine past the PDU timeout): {}\n\
         - the process's resident memory: {}\n\
         - ethercrab frame storages made (each bring-up takes the one the last gave back): {}\n\n",
        events.len(),
        wall.as_secs_f64(),
        events.iter().filter(|e| e.cycles_to_safe.is_some()).count(),
        events.iter().all(|e| e.recovery.is_ok()),
        events
            .iter()
            .filter(|e| e.fault.is_some() && e.cycles_to_safe.is_none())
            .count(),
        events.iter().filter(|e| e.fault.is_none()).count(),
        memory
            .iter()
            .map(|(at, kb)| format!("{:.1} MB at cycle {at}", *kb as f64 / 1024.0))
            .collect::<Vec<_>>()
            .join(", "),
        storages_made(),
    );
    s.push_str(
        "## By fault\n\n| fault | times | cycles to safe (max) | recovered |\n|---|---|---|---|\n",
    );
    for f in ArmFault::ALL {
        let mine: Vec<&Event> = events.iter().filter(|e| e.fault == Some(f)).collect();
        let worst = mine.iter().filter_map(|e| e.cycles_to_safe).max();
        s.push_str(&format!(
            "| {} | {} | {} | {}/{} |\n",
            f.name(),
            mine.len(),
            worst.map_or("—".to_string(), |w| w.to_string()),
            mine.iter().filter(|e| e.recovery.is_ok()).count(),
            mine.len()
        ));
    }
    s.push_str("\n## Every fault\n\n| cycle | fault | cycles to safe | told | recovery |\n|---|---|---|---|---|\n");
    for e in events {
        let cell = |t: &str| t.replace('|', "\\|");
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} |\n",
            e.at,
            name(e.fault),
            e.cycles_to_safe.map_or("—".to_string(), |c| c.to_string()),
            cell(if e.told.is_empty() {
                "(absorbed)"
            } else {
                &e.told
            }),
            cell(&match &e.recovery {
                Ok(r) => r.clone(),
                Err(r) => format!("**failed**: {r}"),
            }),
        ));
    }
    s
}

fn name(fault: Option<ArmFault>) -> &'static str {
    fault.map_or("(none injected)", ArmFault::name)
}
