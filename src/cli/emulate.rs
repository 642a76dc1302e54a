//! `semdyn emulate --iface IF`: the emulated youBot segment served on a network
//! interface (a veth end), until interrupted.

use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use semdyn::bus::raw_socket::RawSocket;
use semdyn::bus::serve::{ServeStats, serve};
use semdyn::sim::esc::sii::youbot::JointFirmware;
use semdyn::sim::esc::{NoFirmware, Segment};

use super::CliError;

/// The joints' firmware generation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FirmwareChoice {
    /// Firmware 1.48: 20-byte inputs.
    #[value(name = "1.48")]
    V148,
    /// Firmware 2.00: 32-byte inputs.
    #[value(name = "2.00")]
    V200,
}

pub fn run(
    iface: &str,
    firmware: FirmwareChoice,
    seconds: Option<u64>,
    out: &mut dyn Write,
) -> Result<u8, CliError> {
    let firmware = match firmware {
        FirmwareChoice::V148 => JointFirmware::V148,
        FirmwareChoice::V200 => JointFirmware::V200,
    };
    let segment = Segment::youbot_arm(firmware, |_| Box::new(NoFirmware))
        .map_err(|e| CliError::Device(format!("the emulated arm: {e}")))?;
    let segment = Arc::new(Mutex::new(segment));
    let mut wire = RawSocket::open(iface).map_err(|e| {
        CliError::Device(format!(
            "{iface}: {e} (an AF_PACKET socket needs the interface and CAP_NET_RAW: root, setcap, or unshare -Urn)"
        ))
    })?;
    writeln!(
        out,
        "semdyn emulate: youBot arm (power board + 5 joints, firmware {firmware:?}) on {iface}"
    )?;
    out.flush()?;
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
    serve(
        &mut wire,
        &segment,
        &stop,
        Duration::from_micros(100),
        &stats,
    )
    .map_err(|e| CliError::Device(format!("{iface}: {e}")))?;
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
