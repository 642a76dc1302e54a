//! `semdyn probe`: a first contact with an arm — the bus brought no further than
//! SAFE-OP (nothing can move), every device's name, identity and state, each
//! joint's layout and firmware version, and whether it is the arm expected.

use std::io::Write;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use semdyn::bus::ethercat::BringUpOptions;
use semdyn::bus::probe::{Probe, probe};
use semdyn::bus::{ArmIdentity, BusError};
use semdyn::sim::esc::sii::youbot::JointFirmware;
use semdyn::sim::in_process::InProcess;
use semdyn::sim::{ArmConfig, YoubotArm};

use super::CliError;
use super::gravcomp::BusChoice;
use super::identity::IdentityArgs;

/// `semdyn probe`'s options.
#[derive(Clone, Debug, clap::Args)]
pub struct Options {
    /// The bus.
    #[arg(long, value_enum, default_value_t = BusChoice::Emulated)]
    pub bus: BusChoice,
    /// The interface for `--bus ethercat`.
    #[arg(long)]
    pub iface: Option<String>,
    /// The emulated arm's joint firmware (`--bus emulated`).
    #[arg(long, value_enum, default_value_t = JointFirmware::V2_00)]
    pub firmware: JointFirmware,
    /// The identity expected.
    #[command(flatten)]
    pub identity: IdentityArgs,
    /// Write the identity found to this file, for `--identity` (only when the
    /// segment is a youBot arm by names and its joints agree).
    #[arg(long)]
    pub write_identity: Option<PathBuf>,
    /// Print JSON instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// Runs `semdyn probe`. Exit 0 when the segment is the arm expected, 1 when it is
/// not (or the identity cannot be written), 2 when it cannot be probed.
///
/// # Errors
/// Only writing to `out`.
pub fn run(opt: &Options, out: &mut dyn Write) -> Result<u8, CliError> {
    let expected = match opt.identity.expected() {
        Ok(e) => e,
        Err(e) => {
            writeln!(out, "semdyn probe: {e}")?;
            return Ok(2);
        }
    };
    let options = BringUpOptions {
        eeprom_timeout: std::time::Duration::from_secs(2),
        ..BringUpOptions::default()
    };
    let probed: Result<Probe, String> = match (opt.bus, &opt.iface) {
        (BusChoice::Emulated, _) => YoubotArm::new(ArmConfig::new(opt.firmware))
            .map_err(|e| format!("the emulated arm: {e}"))
            .and_then(|arm| {
                probe(InProcess::new(Arc::new(Mutex::new(arm))), options).map_err(|e| e.to_string())
            }),
        (BusChoice::Ethercat, None) => Err("--bus ethercat needs --iface IF".to_string()),
        (BusChoice::Ethercat, Some(iface)) => ethercat(iface, options),
    };
    let found = match probed {
        Ok(p) => p,
        Err(e) => {
            writeln!(out, "semdyn probe: {e}")?;
            return Ok(2);
        }
    };
    let verdict = found.check(expected);
    if opt.json {
        writeln!(out, "{}", json(&found, &verdict))?;
    } else {
        table(&found, &verdict, expected, out)?;
    }
    if let Some(path) = &opt.write_identity {
        match found.identity() {
            Some(id) => {
                std::fs::write(path, id.to_toml())?;
                if !opt.json {
                    writeln!(out, "wrote the identity found to {}", path.display())?;
                }
            }
            None => {
                writeln!(
                    out,
                    "semdyn probe: no identity written: the segment is not a youBot arm whose joints agree"
                )?;
                return Ok(1);
            }
        }
    }
    Ok(u8::from(verdict.is_err()))
}

#[cfg(target_os = "linux")]
fn ethercat(iface: &str, options: BringUpOptions) -> Result<Probe, String> {
    let wire = semdyn::bus::raw_socket::RawSocket::open(iface).map_err(|e| {
        format!("interface {iface}: {e} (an AF_PACKET socket needs CAP_NET_RAW: root, setcap, or unshare -Urn)")
    })?;
    probe(wire, options).map_err(|e| e.to_string())
}

#[cfg(not(target_os = "linux"))]
fn ethercat(_: &str, _: BringUpOptions) -> Result<Probe, String> {
    Err("EtherCAT on an interface needs Linux (AF_PACKET)".to_string())
}

fn table(
    p: &Probe,
    verdict: &Result<(), BusError>,
    expected: Option<ArmIdentity>,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    writeln!(
        out,
        "{:<3} {:<12} {:<10} {:>8} {:>8} {:>8}  {:<8} {:>6}  {:<8} firmware",
        "#", "name", "vendor", "product", "revision", "serial", "state", "in/out", "then"
    )?;
    for (d, after) in p.devices.iter().zip(&p.final_states) {
        let f = &d.found;
        let firmware = match &d.firmware {
            None => String::new(),
            Some(Ok(v)) => v.clone(),
            Some(Err(e)) => format!("unread: {e}"),
        };
        writeln!(
            out,
            "{:<3} {:<12} {:#010x} {:>8} {:>8} {:>8}  {:<8} {:>6}  {:<8} {firmware}",
            d.position,
            f.name,
            f.vendor,
            f.product,
            f.revision,
            f.serial,
            d.state.to_string(),
            format!("{}/{}", d.sizes.0, d.sizes.1),
            after.to_string(),
        )?;
    }
    let layouts: Vec<String> = p
        .layouts()
        .iter()
        .map(|l| match l {
            Ok(f) => format!("{f:?}"),
            Err(e) => e.to_string(),
        })
        .collect();
    writeln!(out, "joint layouts: {}", layouts.join(", "))?;
    writeln!(
        out,
        "discovery to SAFE-OP: {:?}; no output was applied",
        p.time
    )?;
    let against = match expected {
        None => "by names only".to_string(),
        Some(id) if id == ArmIdentity::emulated() => {
            "against the emulated arm's placeholder identity".to_string()
        }
        Some(_) => "against the identity file".to_string(),
    };
    match verdict {
        Ok(()) => writeln!(out, "verdict: the arm expected ({against})")?,
        Err(e) => writeln!(out, "verdict: not the arm expected ({against}): {e}")?,
    }
    Ok(())
}

fn json(p: &Probe, verdict: &Result<(), BusError>) -> serde_json::Value {
    serde_json::json!({
        "devices": p.devices.iter().zip(&p.final_states).map(|(d, after)| serde_json::json!({
            "position": d.position,
            "name": d.found.name,
            "vendor": d.found.vendor,
            "product": d.found.product,
            "revision": d.found.revision,
            "serial": d.found.serial,
            "address": d.address,
            "state": d.state.to_string(),
            "inputs": d.sizes.0,
            "outputs": d.sizes.1,
            "final_state": after.to_string(),
            "firmware": match &d.firmware {
                None => serde_json::Value::Null,
                Some(Ok(v)) => serde_json::json!(v),
                Some(Err(e)) => serde_json::json!({ "error": e }),
            },
        })).collect::<Vec<_>>(),
        "identity": p.identity().map(|id| id.to_toml()),
        "verdict": match verdict {
            Ok(()) => serde_json::json!("expected"),
            Err(e) => serde_json::json!({ "not_expected": e.to_string() }),
        },
    })
}
