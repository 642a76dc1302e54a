//! `semdyn emulate --iface IF`: the emulated youBot arm (five joint firmware models
//! over the store model's dynamics) served on a network interface (a veth end),
//! until interrupted.

use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use semdyn::bus::raw_socket::RawSocket;
use semdyn::sim::esc::sii::youbot::JointFirmware;
use semdyn::sim::serve::{Clock, ServeStats, serve};
use semdyn::sim::{ArmConfig, YoubotArm};
use semdyn::youbot::RawAngles;
use semdyn::youbot::angles::CandleOffsets;

use super::CliError;

/// The pose the emulated arm starts in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum StartPose {
    /// Folded at the stops (raw angles 0), as after calibration at power-off.
    Folded,
    /// Straight up (the quick-reference candle offsets).
    Candle,
}

/// What moves the emulated arm's time.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ClockChoice {
    /// The wall clock, as the real arm (a silent master trips the timeouts).
    Wall,
    /// One millisecond per process-data frame: deterministic, whatever the speed.
    Frames,
}

/// How the emulated arm is served (`semdyn emulate`).
#[derive(Clone, Debug, clap::Args)]
pub struct Options {
    /// The interface.
    #[arg(long)]
    pub iface: String,
    /// The joints' firmware generation.
    #[arg(long, value_enum, default_value_t = JointFirmware::V2_00)]
    pub firmware: JointFirmware,
    /// Stop after this many seconds (default: run until killed).
    #[arg(long)]
    pub seconds: Option<u64>,
    /// The pose the arm starts in.
    #[arg(long, value_enum, default_value_t = StartPose::Folded)]
    pub pose: StartPose,
    /// Start with every joint's commutation initialised (as after a previous
    /// session), instead of as after power-on.
    #[arg(long)]
    pub commutated: bool,
    /// What moves the arm's time: the wall clock, or 1 ms per process-data frame.
    #[arg(long, value_enum, default_value_t = ClockChoice::Wall)]
    pub clock: ClockChoice,
    /// The arm a tracking check faces (`semdyn track`'s default emulated arm: rotor
    /// inertia, a 0.5 ms current loop, encoder noise; docs/tracking.md) instead of
    /// the ideal one.
    #[arg(long)]
    pub realistic: bool,
    /// Answer with the least latency the machine allows: the real-time scheduling
    /// class (SCHED_FIFO) with the process's memory locked, each where permitted (it
    /// says which); without SCHED_FIFO, polling the interface without ever sleeping
    /// (one core busy).
    #[arg(long)]
    pub low_latency: bool,
}

pub fn run(opt: &Options, out: &mut dyn Write) -> Result<u8, CliError> {
    let Options {
        ref iface,
        firmware,
        seconds,
        pose,
        commutated,
        clock,
        realistic,
        low_latency,
    } = *opt;
    let iface = iface.as_str();
    let mut config = ArmConfig::new(firmware).pose(match pose {
        StartPose::Folded => RawAngles::folded(),
        StartPose::Candle => RawAngles::candle(&CandleOffsets::quick_reference()),
    });
    if commutated {
        config = config.initialized();
    }
    if realistic {
        semdyn::session::arm::PlantOptions::realistic().apply(&mut config);
    }
    let clock = match clock {
        ClockChoice::Wall => Clock::Wall,
        ClockChoice::Frames => {
            config = config.time_per_cycle(Duration::from_millis(1));
            Clock::Frames
        }
    };
    let segment = YoubotArm::new(config).map_err(|e| CliError::device("the emulated arm", e))?;
    let segment = Arc::new(Mutex::new(segment));
    let mut wire = RawSocket::open(iface).map_err(|e| {
        CliError::device(iface.to_string(), e).with_hint(
            "an AF_PACKET socket needs the interface and CAP_NET_RAW: root, setcap, or unshare -Urn",
        )
    })?;
    writeln!(
        out,
        "semdyn emulate: youBot arm (power board + 5 joints, firmware {firmware:?}, {pose:?}, {clock:?} clock{}) on {iface}",
        if realistic { ", realistic plant" } else { "" }
    )?;
    out.flush()?;
    let idle = if low_latency {
        let footing = semdyn::bus::realtime::low_latency(80);
        let said = |r: &std::io::Result<()>| match r {
            Ok(()) => "yes".to_string(),
            Err(e) => format!("not permitted ({e})"),
        };
        // A real-time task that never sleeps is throttled by the kernel (by default
        // it loses 50 ms of every second): in SCHED_FIFO the wait blocks and the
        // scheduler wakes it first; without, the wait is a busy poll.
        let (idle, how) = match footing.fifo {
            Ok(()) => (Duration::from_micros(100), "woken from ppoll"),
            Err(_) => (Duration::ZERO, "busy polling"),
        };
        writeln!(
            out,
            "low latency: SCHED_FIFO {}; memory locked {}; {how}",
            said(&footing.fifo),
            said(&footing.locked)
        )?;
        idle
    } else {
        Duration::from_micros(100)
    };
    let stop = Arc::new(AtomicBool::new(false));
    if let Some(s) = seconds {
        let halt = Arc::clone(&stop);
        let _ = std::thread::spawn(move || {
            std::thread::sleep(Duration::from_secs(s));
            halt.store(true, Ordering::Relaxed);
        });
    }
    let stats = ServeStats::default();
    let start = Instant::now();
    serve(&mut wire, &segment, &stop, idle, clock, &stats)
        .map_err(|e| CliError::device(iface.to_string(), e))?;
    writeln!(
        out,
        "served {} frames in {:.1} s ({} malformed, {} dropped)",
        stats.answered.load(Ordering::Relaxed),
        start.elapsed().as_secs_f64(),
        stats.malformed.load(Ordering::Relaxed),
        stats.dropped.load(Ordering::Relaxed)
    )?;
    Ok(0)
}
