//! `semdyn emulate --iface IF`: the emulated youBot arm (five joint firmware models
//! over the store model's dynamics) served on a network interface (a veth end),
//! until interrupted.

use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use semdyn::bus::raw_socket::RawSocket;
use semdyn::sim::esc::sii::youbot::JointFirmware;
use semdyn::sim::serve::{Clock, ServeStats, Waiting, serve};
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
    /// Answer with the least latency the machine allows: the interface polled
    /// without sleeping (one core busy), on one CPU, with the process's memory
    /// locked where permitted (it says what it got).
    #[arg(long)]
    pub low_latency: bool,
    /// With `--low-latency`, the CPU to run on (default: the last one this process
    /// may use).
    #[arg(long, requires = "low_latency")]
    pub cpu: Option<usize>,
    /// With `--low-latency`, also the real-time class SCHED_FIFO at this priority
    /// (1–99) where permitted; the poll then rests 100 µs in every millisecond, or
    /// the kernel's real-time throttling would stop it for 50 ms of every second.
    #[arg(long, requires = "low_latency", value_parser = clap::value_parser!(i32).range(1..=99))]
    pub fifo: Option<i32>,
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
        cpu,
        fifo,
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
    let waiting = if low_latency {
        let cpu = cpu.or_else(semdyn::bus::realtime::last_allowed_cpu);
        let footing = semdyn::bus::realtime::low_latency(cpu, fifo);
        let said = |r: &std::io::Result<()>| match r {
            Ok(()) => "yes".to_string(),
            Err(e) => format!("not permitted ({e})"),
        };
        let pinned = match &footing.cpu {
            Some(Ok(cpu)) => format!("on CPU {cpu} only"),
            Some(Err(e)) => format!("not pinned ({e})"),
            None => "not pinned".to_string(),
        };
        // A real-time task that never blocks is throttled by the kernel (by default
        // it loses 50 ms of every second): in SCHED_FIFO the poll rests 100 µs in
        // every millisecond, under the default 95 % real-time share.
        let (waiting, how) = match &footing.fifo {
            Some(Ok(())) => (
                Waiting::Spin {
                    spin: Duration::from_micros(900),
                    rest: Duration::from_micros(100),
                },
                "SCHED_FIFO yes, busy polling with a 100 µs rest every 900 µs",
            ),
            _ => (
                Waiting::Spin {
                    spin: Duration::MAX,
                    rest: Duration::ZERO,
                },
                "busy polling",
            ),
        };
        let fifo_said = match &footing.fifo {
            Some(Err(e)) => format!("; SCHED_FIFO not permitted ({e})"),
            _ => String::new(),
        };
        writeln!(
            out,
            "low latency: memory locked {}; {pinned}; {how}{fifo_said}",
            said(&footing.locked),
        )?;
        waiting
    } else {
        Waiting::Block(Duration::from_micros(100))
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
    serve(&mut wire, &segment, &stop, waiting, clock, &stats)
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
