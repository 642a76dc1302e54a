//! The bus in process: one process-data cycle of [`EthercatArm`] (ethercrab on
//! semdyn's I/O loop) over the emulated segment, with the joints a bare ESC
//! (`NoFirmware`: the master, the I/O thread and the ESC emulator alone) and with the
//! whole simulated arm (`YoubotArm`: five joint firmware models and one 1 ms plant
//! step of the store model's dynamics per cycle); and bring-up from discovery to OP
//! for both firmware generations. Run: `cargo bench --bench bus_cycle`.

use std::sync::{Arc, Mutex};
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use semdyn::bus::arm::{ArmBus, JointCommand};
use semdyn::bus::ethercat::{BringUpOptions, EthercatArm};
use semdyn::bus::in_process::InProcess;
use semdyn::sim::esc::sii::youbot::JointFirmware;
use semdyn::sim::esc::{NoFirmware, Segment};
use semdyn::sim::{ArmConfig, YoubotArm};

fn options() -> BringUpOptions {
    // Timing, not judging: no cycle is an overrun here.
    BringUpOptions {
        cycle_budget: Duration::from_secs(1),
        eeprom_timeout: Duration::from_secs(1),
        ..BringUpOptions::default()
    }
}

fn bare(firmware: JointFirmware) -> Arc<Mutex<Segment>> {
    Arc::new(Mutex::new(
        Segment::youbot_arm(firmware, |_| Box::new(NoFirmware)).expect("segment"),
    ))
}

fn simulated(firmware: JointFirmware) -> Arc<Mutex<YoubotArm>> {
    let config = ArmConfig::new(firmware)
        .initialized()
        .time_per_cycle(Duration::from_millis(1));
    Arc::new(Mutex::new(YoubotArm::new(config).expect("arm")))
}

fn cycle(c: &mut Criterion) {
    let stop = [JointCommand::Stop; 5];
    let mut group = c.benchmark_group("cycle");
    let mut arm = EthercatArm::bring_up(InProcess::new(bare(JointFirmware::V200)), options())
        .expect("bring-up");
    let _ = group.bench_function("bare_segment", |b| {
        b.iter(|| arm.cycle(&stop).expect("cycle"))
    });
    let mut arm = EthercatArm::bring_up(InProcess::new(simulated(JointFirmware::V200)), options())
        .expect("bring-up");
    let _ = group.bench_function("simulated_arm", |b| {
        b.iter(|| arm.cycle(&stop).expect("cycle"))
    });
    group.finish();
}

fn bring_up(c: &mut Criterion) {
    let mut group = c.benchmark_group("bring_up");
    let _ = group.sample_size(10);
    for (name, firmware) in [
        ("fw1.48", JointFirmware::V148),
        ("fw2.00", JointFirmware::V200),
    ] {
        let _ = group.bench_function(name, |b| {
            b.iter(|| {
                EthercatArm::bring_up(InProcess::new(bare(firmware)), options())
                    .expect("bring-up")
                    .bring_up_time
            })
        });
    }
    group.finish();
}

criterion_group!(benches, cycle, bring_up);
criterion_main!(benches);
